# dem: the bonded-particle DEM engine. It must not depend on deal.II: it stays light and fast.
# It uses OpenMP when available (results do not depend on the thread count) and the deal.II-free
# chevron geometry (ccnbd_geometry) for the CCNBD notch.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ccnbd_dem ${sources})
target_include_directories(ccnbd_dem PUBLIC include)
target_link_libraries(ccnbd_dem PUBLIC ccnbd_core ccnbd_geometry)
find_package(OpenMP)
if(OpenMP_CXX_FOUND)
  target_link_libraries(ccnbd_dem PUBLIC OpenMP::OpenMP_CXX)
endif()
# Floating point: no contraction into fused multiply-adds anywhere the DEM's laws are compiled
# (they are inline in the headers), so that the results are the same bits with and without the
# host's FMA and vector units; -fno-math-errno: sqrt without its errno branch (errno is never read).
# CCNBD_NATIVE (default ON) builds the engine for the host's instruction set (-march=native):
# about 9 % faster at paper resolution (docs/dem-calibration.md Sect. 2), the same bits
# (DemSimulation.TinyBrazilianTestKeepsItsRecordedBits). Turn it off for a binary that has to run
# on other CPUs.
option(CCNBD_NATIVE "build the DEM engine for this machine's instruction set (-march=native)" ON)
target_compile_options(ccnbd_dem PUBLIC -ffp-contract=off)
target_compile_options(ccnbd_dem PRIVATE -fno-math-errno)
if(CCNBD_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native CCNBD_HAS_MARCH_NATIVE)
  if(CCNBD_HAS_MARCH_NATIVE)
    target_compile_options(ccnbd_dem PRIVATE -march=native)
  endif()
endif()
