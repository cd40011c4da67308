find_package(benchmark REQUIRED)
file(GLOB _bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(_bench_sources)
  add_executable(glidekit_bench ${_bench_sources})
  target_link_libraries(glidekit_bench PRIVATE glidekit::glidekit benchmark::benchmark benchmark::benchmark_main)
endif()
if(TARGET glidekit_bench)
  # bench_calibrate reads the Slocum record of tests/data/glider.
  target_compile_definitions(glidekit_bench PRIVATE
    GLIDEKIT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
endif()
