# compare: K_IC by every method side by side, and (later) the report.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ccnbd_compare ${sources})
target_include_directories(ccnbd_compare PUBLIC include)
target_link_libraries(ccnbd_compare PUBLIC ccnbd_core ccnbd_meshes nlohmann_json::nlohmann_json
                      PRIVATE Boost::headers)
