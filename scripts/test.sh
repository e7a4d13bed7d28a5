#!/usr/bin/env bash
# Quick-start command 2: runs every test suite (installs what is missing first).
#   native GoogleTest (Release), the same under ASan+UBSan, the core + wasm module compiled with
#   em++, then the npm package built and its Vitest suite run.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each stage prints its wall time, and the end lists them all (CI's budget is 45 minutes).
timings=()
stage_name=""
stage() {
  if [[ -n "$stage_name" ]]; then timings+=("$(printf '%5d s  %s' $((SECONDS - stage_start)) "$stage_name")"); fi
  stage_name="$1"; stage_start=$SECONDS
  [[ -n "$1" ]] && echo "== $1"
  return 0
}

stage "setup (installs what is missing)"
scripts/setup.sh
export NODE_PATH=/usr/share/nodejs  # emcc's JS optimizer needs acorn (../shared/TOOLCHAIN.md)

stage "native build + tests"
scripts/build-native.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"

stage "sanitizer build (clang++, ASan + UBSan, also the libFuzzer targets) + tests"
# The same build holds the libFuzzer targets (fuzzed at the end), so the library compiles once.
cmake -S . -B build-sanitize -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug -DLIESHAPE_SANITIZE=ON \
  -DLIESHAPE_BUILD_FUZZ=ON -DLIESHAPE_BUILD_BENCH=OFF >/dev/null
cmake --build build-sanitize -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)"

stage "core + wasm module compiled with Emscripten (-> dist/wasm)"
emcmake cmake -S . -B build-wasm -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-wasm -j"$(nproc)"

stage "TypeScript package + typecheck + Vitest (tests/js; compares wasm with build/bin/lieshape)"
npm run --silent build:ts
npm run --silent typecheck  # the package, its tests, the benchmarks' JS and the demo (web/)
npx vitest run

stage "web demo (Vite build) + end-to-end tests in Chromium (tests/e2e; screenshots in artifacts/e2e)"
LIESHAPE_SKIP_PKG_BUILD=1 scripts/build-web.sh
npm run --silent test:e2e

stage "fuzzing (libFuzzer)"
LIESHAPE_FUZZ_BUILD=build-sanitize scripts/fuzz.sh  # libFuzzer: every parser + DP/SRVT on parsed curves, FUZZ_SECONDS each (default 20)
stage ""
printf '%s\n' "${timings[@]}"
echo "all test suites passed in $SECONDS s"
