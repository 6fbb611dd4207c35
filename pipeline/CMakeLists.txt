# ccnbd_pipeline: the orchestration between the parts and the CLI (issue 30): ensembles of
# independent members shared out over MPI ranks (ensemble.hpp), the studies built on them (the
# Y*_min table, ystar_table_run.hpp), and the comparison report: its stages, cache and method
# adapters (report.hpp, report_stages.hpp), and the resolution of a DEM run
# (dem_resolution.hpp).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ccnbd_pipeline ${sources})
target_include_directories(ccnbd_pipeline PUBLIC include)
target_link_libraries(ccnbd_pipeline PUBLIC ccnbd_fem ccnbd_compare ccnbd_dem ccnbd_core)
ccnbd_use_dealii(ccnbd_pipeline)
