# Benchmarks (built, never run by ctest): build-x/bench/dem_bench prints particle-steps/s and
# bond-updates/s of the DEM time loop for a fixed scene at 1 and 2 threads (docs/dem-calibration.md).
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped (apt-get install libbenchmark-dev)")
  return()
endif()
add_executable(dem_bench dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE ccnbd_dem benchmark::benchmark)
target_compile_definitions(dem_bench PRIVATE CCNBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
