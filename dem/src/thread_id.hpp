// The OpenMP thread number inside a parallel region (0 without OpenMP): the slot of per-thread
// scratch in the engine's parallel phases (simulation.cpp, neighbors.cpp).
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace ccnbd::dem::detail
{
inline int thread_id()
{
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}
} // namespace ccnbd::dem::detail
