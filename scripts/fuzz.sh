#!/usr/bin/env bash
# Builds the libFuzzer targets in fuzz/ (clang++, -fsanitize=fuzzer,address,undefined) and runs
# each for a bounded time: FUZZ_SECONDS per target (default 30). Seeds: fuzz/synthetic_corpus/
# (hand-written, never CMU files); new inputs go to build-fuzz/corpus_*; a crash leaves its input
# in build-fuzz/ and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-30}"
build=build-fuzz
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DLIESHAPE_BUILD_FUZZ=ON -DLIESHAPE_BUILD_TESTS=OFF -DLIESHAPE_BUILD_BENCH=OFF \
  -DLIESHAPE_BUILD_CLI=OFF >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_asf fuzz_amc
for target in asf amc; do
  corpus="$build/corpus_$target"
  mkdir -p "$corpus"
  echo "== fuzz_$target for ${seconds}s"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/fuzz/fuzz_$target" -max_total_time="$seconds" -max_len=16384 -timeout=10 \
    -rss_limit_mb=2048 -dict="fuzz/$target.dict" -artifact_prefix="$build/" -print_final_stats=1 \
    "$corpus" "fuzz/synthetic_corpus/$target"
done
