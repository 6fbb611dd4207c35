# Benchmarks (built, never run by ctest): build-x/bench/dem_bench prints particle-steps/s and
# bond-updates/s of the DEM time loop for a fixed scene at 1 and 2 threads (docs/dem-calibration.md).
# dem_run: `ccnbd dem run` without the CLI's FEM dependencies (DEM studies, bench/dem_run.cpp).
add_executable(dem_run dem_run.cpp)
target_link_libraries(dem_run PRIVATE ccnbd_dem)
# gmethod_run: `ccnbd gmethod DIR --E --nu` with the default options, without the CLI.
add_executable(gmethod_run gmethod_run.cpp)
target_link_libraries(gmethod_run PRIVATE ccnbd_pipeline ccnbd_compare ccnbd_dem)
# fem_solver_bench: one ElasticModel solve with ML or GAMG, timed by phase
# (scripts/fem-solver-bench.sh, docs/fem-ystar.md "Solver backends").
add_executable(fem_solver_bench fem_solver_bench.cpp)
target_link_libraries(fem_solver_bench PRIVATE ccnbd_fem)
ccnbd_use_dealii(fem_solver_bench)
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ skipped (apt-get install libbenchmark-dev)")
  return()
endif()
add_executable(dem_bench dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE ccnbd_dem benchmark::benchmark)
target_compile_definitions(dem_bench PRIVATE CCNBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
