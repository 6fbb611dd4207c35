# meshes: CCNBD geometry (no gmsh needed) and, later, gmsh (OpenCASCADE) meshes of the specimens.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ccnbd_meshes ${sources})
target_include_directories(ccnbd_meshes PUBLIC include)
target_link_libraries(ccnbd_meshes PUBLIC ccnbd_core)
target_include_directories(ccnbd_meshes PUBLIC ${GMSH_INCLUDE_DIR})
target_link_libraries(ccnbd_meshes PUBLIC ${GMSH_LIBRARY})
ccnbd_use_dealii(ccnbd_meshes)
