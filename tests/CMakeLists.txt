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

# Issue 30: the include graph between the folders stays acyclic and layered, and nothing outside
# cli/ includes from cli/ (scripts/check-layers.py; its self-test plants a cycle).
if(CCNBD_PYTHON3)
  add_test(NAME layers.include_graph
           COMMAND ${CCNBD_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py ${PROJECT_SOURCE_DIR})
  add_test(NAME layers.include_graph_self_test
           COMMAND ${CCNBD_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-layers.py --self-test)
endif()
