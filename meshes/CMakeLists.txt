# meshes: CCNBD geometry (no gmsh needed) and, later, gmsh (OpenCASCADE) meshes of the specimens.
add_library(ccnbd_meshes
  src/chevron_geometry.cpp)
target_include_directories(ccnbd_meshes PUBLIC include)
target_link_libraries(ccnbd_meshes PUBLIC ccnbd_core)
target_include_directories(ccnbd_meshes PUBLIC ${GMSH_INCLUDE_DIR})
target_link_libraries(ccnbd_meshes PUBLIC ${GMSH_LIBRARY})
