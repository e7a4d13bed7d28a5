#!/usr/bin/env bash
# Builds the libFuzzer targets in fuzz/ (clang++, -fsanitize=fuzzer,address,undefined) and runs
# each one: every parser (ASF, AMC, manifest, curve CSV, BVH when present) and the SRVT/DP/
# log-signature entry points fed parsed curves (fuzz_align).
#   scripts/fuzz.sh          short runs for CI: FUZZ_SECONDS per target (default 20)
#   scripts/fuzz.sh --long   at least FUZZ_RUNS executions per target (default 1000000), no time
#                            limit; run it niced on a quiet machine, it prints the counts
# Seeds: fuzz/synthetic_corpus/<target>/ (hand-written, never CMU files) and fuzz/synthetic_regression/
# <target>/ (every input that ever failed; CTest replays these in every build, fuzz/replay.cmake).
# New inputs go to build-fuzz/corpus_*; a crash leaves its input in build-fuzz/ and fails the
# script -- copy it to fuzz/synthetic_regression/<target>/ when you fix the bug.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=short
[[ "${1:-}" == "--long" ]] && mode=long
seconds="${FUZZ_SECONDS:-20}"
runs="${FUZZ_RUNS:-1000000}"
# LIESHAPE_FUZZ_BUILD=DIR: a build folder already configured with clang++ and
# -DLIESHAPE_BUILD_FUZZ=ON (scripts/test.sh passes its sanitizer build, which then needs no second
# compile of the library); default: build-fuzz, configured here (optimised, fuzz targets only).
build="${LIESHAPE_FUZZ_BUILD:-build-fuzz}"
if [[ -z "${LIESHAPE_FUZZ_BUILD:-}" ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DLIESHAPE_BUILD_FUZZ=ON -DLIESHAPE_BUILD_TESTS=OFF -DLIESHAPE_BUILD_BENCH=OFF \
    -DLIESHAPE_BUILD_CLI=OFF >/dev/null
elif ! grep -q "^LIESHAPE_BUILD_FUZZ:BOOL=ON" "$build/CMakeCache.txt" 2>/dev/null; then
  echo "fuzz.sh: LIESHAPE_FUZZ_BUILD=$build is not a build configured with -DLIESHAPE_BUILD_FUZZ=ON" >&2
  exit 1
fi
targets=()
for src in fuzz/fuzz_*.cpp; do
  name="$(basename "$src" .cpp)"
  targets+=("${name#fuzz_}")
done
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"
for target in "${targets[@]}"; do
  corpus="$build/corpus_$target"
  mkdir -p "$corpus"
  seeds=()
  for d in "fuzz/synthetic_corpus/$target" "fuzz/synthetic_regression/$target"; do [[ -d "$d" ]] && seeds+=("$d"); done
  dict=()
  [[ -f "fuzz/$target.dict" ]] && dict=(-dict="fuzz/$target.dict")
  if [[ "$mode" == long ]]; then
    limit=(-runs="$runs")
    echo "== fuzz_$target for $runs executions"
  else
    limit=(-max_total_time="$seconds")
    echo "== fuzz_$target for ${seconds}s"
  fi
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$build/fuzz/fuzz_$target" "${limit[@]}" -max_len=16384 -timeout=10 \
    -rss_limit_mb=2048 "${dict[@]}" -artifact_prefix="$build/" -print_final_stats=1 \
    "$corpus" "${seeds[@]}" 2>&1 | tee "$build/fuzz_$target.log" | grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|==[0-9]+==ERROR|SUMMARY)" || true
  if grep -qE "==[0-9]+==ERROR|SUMMARY: |deadly signal|Test unit written" "$build/fuzz_$target.log"; then
    echo "fuzz_$target found a problem; see $build/fuzz_$target.log" >&2
    exit 1
  fi
done
