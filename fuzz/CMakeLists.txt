# libFuzzer targets (clang only; run them with scripts/fuzz.sh): every parser (ASF, AMC, manifest,
# curve CSV; BVH when it exists) and the SRVT/DP/log-signature entry points fed parsed curves.
# The library sources are compiled here with coverage instrumentation and ASan+UBSan (or, in the
# sanitizer build, LIESHAPE_SANITIZE=ON, taken from it: scripts/test.sh fuzzes there). Without
# libFuzzer the same targets are replayed over fuzz/synthetic_regression/ by CTest (replay.cmake).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LIESHAPE_BUILD_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()
# Line tables (file:line in reports) instead of full debug info: a much faster build.
set(LIESHAPE_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -gline-tables-only)
if(LIESHAPE_SANITIZE)
  # The sanitizer build (LIESHAPE_SANITIZE, clang) already compiles the library with ASan, UBSan
  # and the coverage instrumentation (CMakeLists.txt): the targets link it.
  set(fuzz_core lieshape)
else()
  set(fuzz_lib_sources)
  foreach(module core lie curve srvt align io signature mocap)
    file(GLOB module_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/${module}/*.cpp)
    list(APPEND fuzz_lib_sources ${module_sources})
  endforeach()
  add_library(lieshape_fuzz_core STATIC ${fuzz_lib_sources})
  target_include_directories(lieshape_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
  target_link_libraries(lieshape_fuzz_core PUBLIC Eigen3::Eigen)
  target_compile_options(lieshape_fuzz_core PRIVATE -fsanitize=fuzzer-no-link ${LIESHAPE_FUZZ_FLAGS})
  set(fuzz_core lieshape_fuzz_core)
endif()
file(GLOB fuzz_target_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${fuzz_target_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${fuzz_core})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${LIESHAPE_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
