# The one executable: ccnbd <command>.
add_executable(ccnbd main.cpp cmd_kic.cpp cmd_geometry.cpp cmd_dem.cpp)
target_link_libraries(ccnbd PRIVATE CLI11::CLI11 ccnbd_compare ccnbd_dem ccnbd_fem ccnbd_meshes ccnbd_core)
