# dem: the bonded-particle DEM engine. It must not depend on deal.II: it stays light and fast.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ccnbd_dem ${sources})
target_include_directories(ccnbd_dem PUBLIC include)
target_link_libraries(ccnbd_dem PUBLIC ccnbd_core)
