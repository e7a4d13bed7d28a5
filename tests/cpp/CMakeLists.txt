# One GoogleTest executable per test_*.cpp, registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)
set(LIESHAPE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "the shared data folder (CMU files, reference oracles)")
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# Tests of the CLI's shared helpers in-process (cli/ without a subcommand: lieshape_cli_support),
# built only with the CLI; the others run the built executables.
set(cli_support_tests test_checkpoint_folder)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  if(name IN_LIST cli_support_tests AND NOT TARGET lieshape_cli_support)
    continue()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lieshape GTest::gtest GTest::gtest_main)
  if(name IN_LIST cli_support_tests)
    target_link_libraries(${name} PRIVATE lieshape_cli_support)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The tests' own code needs no -O3 (the library they call keeps it): -O1 compiles them 1.3x faster.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  target_compile_definitions(${name} PRIVATE
    LIESHAPE_SHARED_DIR="${LIESHAPE_SHARED_DIR}"
    LIESHAPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    LIESHAPE_CLI_PATH="${CMAKE_BINARY_DIR}/bin/lieshape"
    LIESHAPE_MPI_PATH="${CMAKE_BINARY_DIR}/bin/lieshape-mpi"
    LIESHAPE_HAVE_MPI=$<BOOL:${LIESHAPE_HAVE_MPI}>)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
include(${PROJECT_SOURCE_DIR}/fuzz/replay.cmake)
