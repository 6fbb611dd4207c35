# Tests mirror the source folders: tests/<part>/test_*.cpp build one GoogleTest executable
# test_<part> linked to ccnbd_<part>; every test is registered with ctest. CLI behaviour (exit
# codes, messages, no half-written output) is tested by tests/cli/.
include(GoogleTest)

foreach(part core meshes dem fem compare pipeline)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/test_*.cpp)
  add_executable(test_${part} ${sources})
  target_link_libraries(test_${part} PRIVATE ccnbd_${part} GTest::gtest_main)
  target_compile_definitions(test_${part} PRIVATE CCNBD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(test_${part} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endforeach()

add_subdirectory(cli)
