# compare: K_IC by every method side by side, and (later) the report.
add_library(ccnbd_compare
  src/kic.cpp)
target_include_directories(ccnbd_compare PUBLIC include)
target_link_libraries(ccnbd_compare PUBLIC ccnbd_core nlohmann_json::nlohmann_json)
