# dem: the bonded-particle DEM engine. It must not depend on deal.II: it stays light and fast.
add_library(ccnbd_dem
  src/material.cpp)
target_include_directories(ccnbd_dem PUBLIC include)
target_link_libraries(ccnbd_dem PUBLIC ccnbd_core)
