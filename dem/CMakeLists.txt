# dem: the bonded-particle DEM engine. It must not depend on deal.II: it stays light and fast.
# It uses OpenMP when available (results do not depend on the thread count) and the deal.II-free
# chevron geometry (ccnbd_geometry) for the CCNBD notch.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ccnbd_dem ${sources})
target_include_directories(ccnbd_dem PUBLIC include)
target_link_libraries(ccnbd_dem PUBLIC ccnbd_core ccnbd_geometry)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(ccnbd_dem PUBLIC OpenMP::OpenMP_CXX)
endif()
