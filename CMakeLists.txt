cmake_minimum_required(VERSION 3.16)
project(ccnbd VERSION 0.1.0 LANGUAGES CXX)

# CCNBD fracture-toughness toolkit: dem (bonded-particle DEM, no deal.II), meshes (geometry, gmsh),
# fem (deal.II + PETSc), compare (K_IC side by side, report), one executable `ccnbd`.

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Debug or Release" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)
if(NOT TARGET ${DEAL_II_TARGET_RELEASE})
  include(${DEAL_II_TARGET_CONFIG}) # imported targets with deal.II's own link interface
endif()
find_package(Eigen3 3.4 REQUIRED NO_MODULE) # small dense linear algebra (core/src/lsq.cpp)
find_package(Boost 1.74 REQUIRED) # Boost.Math, header-only (compare/src/stats.cpp)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus 3 REQUIRED) # TOML scene and parameter files (core/src/params.cpp)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)

# Links a target against the optimised deal.II (with PETSc, MPI) using keyword signatures, so it
# mixes with our own target_link_libraries calls (deal_ii_setup_target uses the plain signature).
function(ccnbd_use_dealii target)
  target_include_directories(${target} SYSTEM PUBLIC ${DEAL_II_INCLUDE_DIRS})
  set(_flags "${DEAL_II_CXX_FLAGS} ${DEAL_II_CXX_FLAGS_RELEASE}")
  separate_arguments(_flags)
  target_compile_options(${target} PUBLIC $<$<COMPILE_LANGUAGE:CXX>:${_flags}>)
  target_compile_definitions(${target} PUBLIC ${DEAL_II_USER_DEFINITIONS}
                                              ${DEAL_II_USER_DEFINITIONS_RELEASE})
  target_link_libraries(${target} PUBLIC ${DEAL_II_TARGET_RELEASE})
endfunction()

add_subdirectory(core)
add_subdirectory(meshes)
add_subdirectory(dem)
add_subdirectory(fem)
add_subdirectory(compare)
add_subdirectory(pipeline)
add_subdirectory(cli)
if(EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench) # benchmarks: built, never run by ctest
endif()

enable_testing()
add_subdirectory(tests)
