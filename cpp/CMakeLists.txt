# The core library: one folder per concept of the data path
#   core/ -> lie/ -> curve/ -> srvt/ -> align/ -> signature/ -> mocap/ -> analysis/ -> shape/ ...
# Every *.cpp under a listed folder belongs to the library (new files need no edit here).
set(LIESHAPE_MODULES core lie curve srvt align io signature synthetic mocap analysis shape study batch)
set(LIESHAPE_SOURCES)
foreach(module ${LIESHAPE_MODULES})
  file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  list(APPEND LIESHAPE_SOURCES ${module_sources})
endforeach()

add_library(lieshape STATIC ${LIESHAPE_SOURCES})
target_include_directories(lieshape PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(EMSCRIPTEN)
  target_include_directories(lieshape SYSTEM PUBLIC ${EIGEN3_INCLUDE_DIR})
  target_include_directories(lieshape SYSTEM PRIVATE ${FASTFLOAT_INCLUDE_DIR})
else()
  target_link_libraries(lieshape PUBLIC Eigen3::Eigen)
  target_link_libraries(lieshape PRIVATE FastFloat::fast_float)
  find_package(Threads REQUIRED)
  target_link_libraries(lieshape PUBLIC Threads::Threads)
endif()
target_compile_options(lieshape PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
# The DP's hot loops take square roots of clamped (non-negative) energies; without errno the
# compiler vectorises them. Values are unchanged (IEEE sqrt is exact-rounded either way).
set_source_files_properties(align/banded_dp.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno;-ffp-contract=off>")

if(LIESHAPE_BUILD_CLI)
  # Subcommands self-register (cli/command_registry.hpp); each lives in its own cmd_*.cpp and is
  # compiled into the executable. The other cli/*.cpp (shared helpers: file I/O, the distances
  # job, checkpoints) form lieshape_cli_support, which lieshape-mpi links too.
  file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  set(cli_commands ${cli_sources})
  list(FILTER cli_commands INCLUDE REGEX "/cli/(cmd_[^/]*|main)\\.cpp$")
  set(cli_support ${cli_sources})
  list(FILTER cli_support EXCLUDE REGEX "/cli/(cmd_[^/]*|main)\\.cpp$")
  add_library(lieshape_cli_support STATIC ${cli_support})
  target_link_libraries(lieshape_cli_support PUBLIC lieshape)
  target_compile_options(lieshape_cli_support PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  add_executable(lieshape_cli ${cli_commands})
  set_target_properties(lieshape_cli PROPERTIES OUTPUT_NAME lieshape RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_link_libraries(lieshape_cli PRIVATE lieshape_cli_support)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp PROPERTIES
                              COMPILE_DEFINITIONS LIESHAPE_VERSION="${PROJECT_VERSION}")
  target_compile_options(lieshape_cli PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

  # lieshape-mpi (cpp/mpi/): only when an MPI implementation is found (Debian: libopenmpi-dev).
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi)
    file(GLOB mpi_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
    add_executable(lieshape_mpi ${mpi_sources})
    set_target_properties(lieshape_mpi PROPERTIES OUTPUT_NAME lieshape-mpi RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    target_link_libraries(lieshape_mpi PRIVATE lieshape_cli_support MPI::MPI_CXX)
    target_compile_options(lieshape_mpi PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
    set(LIESHAPE_HAVE_MPI ON PARENT_SCOPE)
  else()
    message(STATUS "lieshape-mpi: MPI not found, not built (Debian: apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()
