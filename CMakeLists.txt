cmake_minimum_required(VERSION 3.16)
project(lieshape VERSION 0.1.0 LANGUAGES CXX)

# lieshape: elastic shape analysis of curves in Lie groups (SO(3)^n, SE(3)^n).
# One C++17 core (cpp/) built natively (default) or with Emscripten (emcmake cmake).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Reuse object files across build folders and worktrees when ccache is installed (not required).
find_program(LIESHAPE_CCACHE ccache)
if(LIESHAPE_CCACHE AND NOT EMSCRIPTEN AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${LIESHAPE_CCACHE})
endif()

option(LIESHAPE_BUILD_TESTS "Build GoogleTest suites" ON)
option(LIESHAPE_BUILD_BENCH "Build Google Benchmark programs" ON)
option(LIESHAPE_BUILD_CLI "Build the lieshape command-line tool" ON)
option(LIESHAPE_BUILD_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(LIESHAPE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

if(EMSCRIPTEN)
  set(LIESHAPE_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(LIESHAPE_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  set(LIESHAPE_BUILD_CLI OFF CACHE BOOL "" FORCE)
  # Exceptions must be enabled for errors to reach JavaScript (see ../shared/TOOLCHAIN.md).
  add_compile_options(-fexceptions)
  add_link_options(-fexceptions)
  set(EIGEN3_INCLUDE_DIR /usr/include/eigen3 CACHE PATH "Eigen headers")
  # fast_float (Debian's libfast-float-dev, header-only) lives in /usr/include/fast_float; putting
  # all of /usr/include on emcc's path would mix the host's C headers into the wasm sysroot, so
  # the build tree gets a directory holding only a link to it.
  set(FASTFLOAT_HEADERS /usr/include/fast_float CACHE PATH "fast_float headers (libfast-float-dev)")
  if(NOT EXISTS ${FASTFLOAT_HEADERS}/fast_float.h)
    message(FATAL_ERROR "fast_float not found in ${FASTFLOAT_HEADERS}: apt-get install libfast-float-dev (scripts/setup.sh)")
  endif()
  set(FASTFLOAT_INCLUDE_DIR ${CMAKE_BINARY_DIR}/third_party)
  file(MAKE_DIRECTORY ${FASTFLOAT_INCLUDE_DIR})
  file(CREATE_LINK ${FASTFLOAT_HEADERS} ${FASTFLOAT_INCLUDE_DIR}/fast_float SYMBOLIC)
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(FastFloat 3.9 REQUIRED)
endif()

if(LIESHAPE_SANITIZE)
  # -O1 keeps sanitized test runs fast enough for CI; heavy tests shrink their workload when
  # LIESHAPE_UNDER_SANITIZER is defined.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Line tables are all a sanitizer report needs (file:line per frame) and compile much faster
  # than full debug info (scripts/test.sh builds this with clang++: 1.9x less CPU than g++ -g).
  add_compile_options($<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_compile_definitions(LIESHAPE_UNDER_SANITIZER=1)
  if(LIESHAPE_BUILD_FUZZ)
    # One build for the sanitized tests and the libFuzzer targets (fuzz/CMakeLists.txt): the
    # library carries libFuzzer's edge counters, which other programs ignore. Only the counters:
    # -fsanitize=fuzzer-no-link's comparison tracing made the sanitized tests 2.4x slower (416 s
    # against 170 s); the fuzzers have dictionaries, and scripts/fuzz.sh's own build keeps it.
    add_compile_options(-fsanitize-coverage=inline-8bit-counters,pc-table)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(cpp)

if(LIESHAPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
endif()
if(LIESHAPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(EMSCRIPTEN AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/wasm/CMakeLists.txt)
  add_subdirectory(wasm)
endif()
if(LIESHAPE_BUILD_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
