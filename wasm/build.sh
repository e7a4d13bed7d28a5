#!/usr/bin/env bash
# Builds the wasm module with Emscripten (emcmake) into $LIESHAPE_WASM_BUILD_DIR (default build-wasm)
# and copies lieshape.mjs/.wasm into dist/wasm/ (see wasm/CMakeLists.txt). Used by `npm run build:wasm`.
#   LIESHAPE_WASM_SIMD=OFF         no -msimd128 (on by default; compare builds with bench/wasm_vs_native.mjs --alt-wasm)
#   LIESHAPE_WASM_EXCEPTIONS=js    Emscripten JS exceptions instead of native wasm exceptions
set -euo pipefail
cd "$(dirname "$0")/.."
export NODE_PATH=/usr/share/nodejs  # emcc's JS optimizer needs acorn (../shared/TOOLCHAIN.md)
build_dir="${LIESHAPE_WASM_BUILD_DIR:-build-wasm}"
emcmake cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release \
  -DLIESHAPE_WASM_SIMD="${LIESHAPE_WASM_SIMD:-ON}" -DLIESHAPE_WASM_EXCEPTIONS="${LIESHAPE_WASM_EXCEPTIONS:-wasm}" >/dev/null
cmake --build "$build_dir" --target lieshape_wasm -j"${LIESHAPE_JOBS:-$(nproc)}"
