# One Google Benchmark program per bench_*.cpp; run them with scripts/bench.sh.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lieshape benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)  # file_text.hpp
  target_compile_definitions(${name} PRIVATE LIESHAPE_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()

# Experiment drivers (plain programs printing figures; not Google Benchmark, not run in CI).
foreach(name multires_accuracy)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lieshape)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
