#!/usr/bin/env bash
# Quick-start command 2: runs every test suite (installs what is missing first).
#   native GoogleTest (Release), the same under ASan+UBSan, the core + wasm module compiled with
#   em++, then the npm package built and its Vitest suite run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export NODE_PATH=/usr/share/nodejs  # emcc's JS optimizer needs acorn (../shared/TOOLCHAIN.md)

echo "== native build + tests"
scripts/build-native.sh
ctest --test-dir build --output-on-failure -j"$(nproc)"

echo "== sanitizer build (ASan + UBSan) + tests"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DLIESHAPE_SANITIZE=ON -DLIESHAPE_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)"

echo "== core + wasm module compiled with Emscripten (-> dist/wasm)"
emcmake cmake -S . -B build-wasm -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-wasm -j"$(nproc)"

echo "== TypeScript package + Vitest (tests/js; compares wasm with build/bin/lieshape)"
npm run --silent build:ts
npx vitest run

echo "== web demo (Vite build) + end-to-end tests in Chromium (tests/e2e; screenshots in artifacts/e2e)"
LIESHAPE_SKIP_PKG_BUILD=1 scripts/build-web.sh
npm run --silent test:e2e
scripts/fuzz.sh  # libFuzzer: every parser + DP/SRVT on parsed curves, FUZZ_SECONDS each (default 20)
echo "all test suites passed"
