# meshes: CCNBD geometry (no gmsh needed) and, later, gmsh (OpenCASCADE) meshes of the specimens.
# ccnbd_geometry: the pure chevron geometry, without gmsh or deal.II, so that dem/ can use it.
add_library(ccnbd_geometry src/chevron_geometry.cpp)
target_include_directories(ccnbd_geometry PUBLIC include)
target_link_libraries(ccnbd_geometry PUBLIC ccnbd_core)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER sources EXCLUDE REGEX "/chevron_geometry\\.cpp$")
add_library(ccnbd_meshes ${sources})
target_link_libraries(ccnbd_meshes PUBLIC ccnbd_geometry)
target_include_directories(ccnbd_meshes PUBLIC include)
target_link_libraries(ccnbd_meshes PUBLIC ccnbd_core)
target_include_directories(ccnbd_meshes PUBLIC ${GMSH_INCLUDE_DIR})
target_link_libraries(ccnbd_meshes PUBLIC ${GMSH_LIBRARY})
ccnbd_use_dealii(ccnbd_meshes)
