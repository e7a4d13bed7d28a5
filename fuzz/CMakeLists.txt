# libFuzzer targets for the ASF and AMC parsers (clang only; run them with scripts/fuzz.sh).
# The parsers and what they feed (mocap/, lie/, curve/, core/) are compiled here with coverage
# instrumentation and ASan+UBSan, so the fuzz build does not depend on the rest of the library.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LIESHAPE_BUILD_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
endif()
set(LIESHAPE_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
file(GLOB fuzz_lib_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/cpp/mocap/*.cpp ${PROJECT_SOURCE_DIR}/cpp/lie/*.cpp
  ${PROJECT_SOURCE_DIR}/cpp/curve/*.cpp)
add_library(lieshape_fuzz_core STATIC ${fuzz_lib_sources})
target_include_directories(lieshape_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR}/cpp)
target_link_libraries(lieshape_fuzz_core PUBLIC Eigen3::Eigen)
target_compile_options(lieshape_fuzz_core PRIVATE -fsanitize=fuzzer-no-link ${LIESHAPE_FUZZ_FLAGS})
foreach(name fuzz_asf fuzz_amc)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lieshape_fuzz_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${LIESHAPE_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
