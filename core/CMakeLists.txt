# core: what every part shares (specimen files, parameter sets, logging/progress, atomic output).
# No deal.II, no gmsh: dem/ builds on this alone.
execute_process(COMMAND git rev-parse --short HEAD
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE CCNBD_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT CCNBD_GIT_HASH)
  set(CCNBD_GIT_HASH "unknown")
endif()
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

add_library(ccnbd_core
  src/numbers.cpp
  src/specimen.cpp
  src/params.cpp
  src/log.cpp
  src/output.cpp
  src/reference.cpp
  src/csv.cpp
  src/svg_plot.cpp
  src/png.cpp
  src/lsq.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(ccnbd_core PUBLIC include)
target_compile_features(ccnbd_core PUBLIC cxx_std_17)
target_link_libraries(ccnbd_core PUBLIC nlohmann_json::nlohmann_json PRIVATE Eigen3::Eigen
                      tomlplusplus::tomlplusplus)
