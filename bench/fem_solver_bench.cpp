// fem_solver_bench: one ElasticModel solve of a mesh file (P2, uniform pressure on the load
// patch, the reduced model's symmetry conditions) with one backend, timed by phase. Prints one
// CSV row (header with --header): the split of the solve, the iterations, the strain energy (to
// check the backends agree) and the peak resident set, the largest over the MPI ranks and their
// sum. scripts/fem-solver-bench.sh runs it at three mesh levels, ML against GAMG, each in its own
// process so that each peak belongs to one backend (docs/fem-ystar.md "Solver backends").
//   fem_solver_bench MESH.msh ml|gamg [--rel-tol T] [--petsc "OPTIONS"] [--header]
#include "ccnbd/fem/elasticity.hpp"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

namespace
{
int run(int argc, char** argv)
{
  using namespace ccnbd::fem;
  if (argc < 3)
  {
    std::cerr << "usage: fem_solver_bench MESH.msh ml|gamg [--rel-tol T] [--petsc OPTS] [--header]\n";
    return 2;
  }
  ensure_mpi();
  SolverOptions so;
  so.rel_tol = 1e-8; // the ystar default (fem.rel_tol)
  const std::string solver = argv[2];
  if (solver != "ml" && solver != "gamg")
  {
    std::cerr << "fem_solver_bench: solver '" << solver << "' (valid: ml, gamg)\n";
    return 2;
  }
  so.backend = solver == "gamg" ? SolverOptions::Backend::gamg : SolverOptions::Backend::ml;
  so.amg_damping = 0; // the ystar default (fem.amg_damping)
  bool header    = false;
  for (int k = 3; k < argc; ++k)
  {
    if (!std::strcmp(argv[k], "--rel-tol") && k + 1 < argc)
      so.rel_tol = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--petsc") && k + 1 < argc)
      so.petsc_options = argv[++k];
    else if (!std::strcmp(argv[k], "--header"))
      header = true;
    else
    {
      std::cerr << "fem_solver_bench: unknown argument '" << argv[k] << "'\n";
      return 2;
    }
  }
  ElasticModel model(argv[1], 2, 0);
  Load         load;
  load.pressure = 1e6;
  Material         m{20e9, 0.25};
  const SolveStats st = model.solve(m, load, so);
  const double     U  = model.strain_energy();
  long             rss = long(st.peak_rss_kB), rss_max = 0, rss_sum = 0;
  MPI_Allreduce(&rss, &rss_max, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&rss, &rss_sum, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (mpi_rank() == 0)
  {
    if (header)
      std::printf("solver,ranks,dofs,cells,dof_setup_s,assembly_s,amg_setup_s,cg_solve_s,"
                  "iterations,converged,residual,strain_energy_J,peak_rss_max_MB,"
                  "peak_rss_sum_MB,petsc_options\n");
    std::printf("%s,%d,%zu,%zu,%.3f,%.3f,%.3f,%.3f,%d,%d,%.3e,%.12e,%.1f,%.1f,\"%s\"\n",
                st.solver.c_str(), st.n_ranks, st.n_dofs, st.n_cells, st.t_setup, st.t_assemble,
                st.t_precondition, st.t_solve, st.iterations, int(st.converged), st.residual, U,
                rss_max / 1024.0, rss_sum / 1024.0, so.petsc_options.c_str());
  }
  return st.converged ? 0 : 1;
}
} // namespace

int main(int argc, char** argv)
{
  try
  {
    return run(argc, argv);
  }
  catch (const std::exception& e)
  {
    std::cerr << "fem_solver_bench: " << e.what() << "\n";
    return 2;
  }
}
