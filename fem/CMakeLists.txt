# fem: deal.II + PETSc finite elements (load model now; Y*, domain integrals, cohesive model next).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ccnbd_fem ${sources})
target_include_directories(ccnbd_fem PUBLIC include)
target_link_libraries(ccnbd_fem PUBLIC ccnbd_core ccnbd_meshes)
ccnbd_use_dealii(ccnbd_fem)
