# The WebAssembly module: embind bindings over the core, one bind_*.cpp per concept (every *.cpp
# here is globbed, so a new concept needs no edit here) -> ES module lieshape.mjs + lieshape.wasm.
# Built only under emcmake (root CMakeLists.txt). Loading is done by the TypeScript package (js/),
# which hands the module a compiled WebAssembly.Module, so the .mjs never fetches or reads files
# itself; that avoids the Node-ESM quirks of Emscripten 3.1.6 (../shared/TOOLCHAIN.md).
# -msimd128 (WebAssembly SIMD: Chrome 91+, Firefox 89+, Safari 16.4+, Node 16.4+) measured on this
# machine: W1 (DP) 8% and W2 (log-signature) 33% less CPU time, same results (bench/wasm_vs_native.mjs).
# -fno-slp-vectorize goes with it: Emscripten 3.1.6's clang 14 SLP vectorizer miscompiles Eigen's
# 3x3 matrix times 3-vector under -msimd128 at -O2/-O3 (v = W * v over a std::vector of offsets
# gave (0, 0, 0) instead of (0, 10, 0): BVH files in other world axes were read with wrong bone
# offsets while native builds were right; tests/js/bvh-three.test.ts). The loop vectorizer,
# which the DP's inner loops use, is not affected.
option(LIESHAPE_WASM_SIMD "Compile the wasm module (and the core) with -msimd128" ON)
# Exception model. "wasm" (-fwasm-exceptions, native WebAssembly exception handling: zero cost
# until a throw; Chrome 95+, Firefox 100+, Safari 15.2+, Node 17+) or "js" (-fexceptions,
# Emscripten's JS-based model: every call that may throw goes through a JS invoke_* wrapper).
# -fwasm-exceptions overrides the root's -fexceptions for emcc (it wins when both are given).
set(LIESHAPE_WASM_EXCEPTIONS "wasm" CACHE STRING "Exception model of the wasm build: wasm or js")
set_property(CACHE LIESHAPE_WASM_EXCEPTIONS PROPERTY STRINGS wasm js)
set(LIESHAPE_WASM_DIST_DIR "${CMAKE_SOURCE_DIR}/dist/wasm" CACHE PATH
    "Where the built lieshape.mjs/.wasm are copied for the npm package")

file(GLOB wasm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(lieshape_wasm ${wasm_sources})
set_target_properties(lieshape_wasm PROPERTIES OUTPUT_NAME lieshape SUFFIX ".mjs"
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(lieshape_wasm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(lieshape_wasm PRIVATE LIESHAPE_VERSION="${PROJECT_VERSION}")
target_link_libraries(lieshape_wasm PRIVATE lieshape)
target_compile_options(lieshape_wasm PRIVATE -O3 -Wall -Wextra)
if(LIESHAPE_WASM_EXCEPTIONS STREQUAL "wasm")
  target_compile_options(lieshape PRIVATE -fwasm-exceptions)
  target_compile_options(lieshape_wasm PRIVATE -fwasm-exceptions)
  target_link_options(lieshape_wasm PRIVATE -fwasm-exceptions)
elseif(NOT LIESHAPE_WASM_EXCEPTIONS STREQUAL "js")
  message(FATAL_ERROR "LIESHAPE_WASM_EXCEPTIONS must be wasm or js, not '${LIESHAPE_WASM_EXCEPTIONS}'")
endif()
if(LIESHAPE_WASM_SIMD)
  target_compile_options(lieshape PRIVATE -msimd128 -fno-slp-vectorize)
  target_compile_options(lieshape_wasm PRIVATE -msimd128 -fno-slp-vectorize)
  target_link_options(lieshape_wasm PRIVATE -msimd128)
endif()
target_link_options(lieshape_wasm PRIVATE
  -O3
  -lembind
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createLieshapeModule
  -sENVIRONMENT=web,worker
  -sALLOW_MEMORY_GROWTH=1
  -sINITIAL_MEMORY=16MB
  -sFILESYSTEM=0
  # No eval / new Function in the glue (embind then uses its plain invokers; W1-W3 unchanged within
  # noise): pages under a CSP without 'unsafe-eval' can load the package (tests/e2e/robustness).
  -sDYNAMIC_EXECUTION=0
  -sINCOMING_MODULE_JS_API=[instantiateWasm,wasmBinary,print,printErr,onAbort])

add_custom_command(TARGET lieshape_wasm POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LIESHAPE_WASM_DIST_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different
          ${CMAKE_CURRENT_BINARY_DIR}/lieshape.mjs ${CMAKE_CURRENT_BINARY_DIR}/lieshape.wasm
          ${LIESHAPE_WASM_DIST_DIR}
  COMMENT "Copying lieshape.mjs/.wasm to ${LIESHAPE_WASM_DIST_DIR}")
