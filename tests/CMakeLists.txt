# Tests mirror the source folders. GoogleTest executables, one per part, each test registered
# with ctest; CLI behaviour (exit codes, messages, no half-written output) by tests/cli/*.cmake.
include(GoogleTest)

function(ccnbd_add_test_exe name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE CCNBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

ccnbd_add_test_exe(test_core core/test_numbers.cpp core/test_specimen.cpp core/test_params.cpp
                   core/test_output.cpp core/test_log.cpp)
target_link_libraries(test_core PRIVATE ccnbd_core)

ccnbd_add_test_exe(test_meshes meshes/test_chevron_geometry.cpp)
target_link_libraries(test_meshes PRIVATE ccnbd_meshes)

ccnbd_add_test_exe(test_dem dem/test_material.cpp)
target_link_libraries(test_dem PRIVATE ccnbd_dem)

ccnbd_add_test_exe(test_fem fem/test_contact.cpp)
target_link_libraries(test_fem PRIVATE ccnbd_fem)

ccnbd_add_test_exe(test_compare compare/test_kic.cpp)
target_link_libraries(test_compare PRIVATE ccnbd_compare)

add_subdirectory(cli)
