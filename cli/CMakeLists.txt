# The one executable: ccnbd <command>. Each cmd_*.cpp registers one subcommand.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(ccnbd main.cpp ${command_sources})
target_link_libraries(ccnbd PRIVATE CLI11::CLI11 ccnbd_pipeline ccnbd_compare ccnbd_dem ccnbd_fem ccnbd_meshes
                                    ccnbd_core)
