// Backend gamg of ElasticModel::solve(): PETSc's CG preconditioned by PCGAMG (smoothed
// aggregation), the six rigid-body modes as the near null space (MatSetNearNullSpace; the PETSc
// manual: for elasticity GAMG "it is critical to supply a near null space"), block size 3 when the
// numbering is node-interleaved (../shared/notes/fem-methods.md, sections 3.4 and 5). deal.II 9.4
// has no PreconditionGAMG wrapper, so the KSP is driven through PETSc's own API on the
// PETScWrappers matrix, and PETSc's options database tunes and profiles it without recompiling
// (-ksp_monitor, -pc_gamg_threshold, -log_view, ...).
#include "model_impl.hpp"

#include "ccnbd/core/format.hpp"

#include <petscksp.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ccnbd::fem
{
namespace
{
void check(PetscErrorCode ierr, const char* what)
{
  if (ierr == 0)
    return;
  const char* text = nullptr;
  PetscErrorMessage(ierr, &text, nullptr);
  throw std::runtime_error(std::string("fem: PETSc ") + what + " failed (error " +
                           std::to_string(int(ierr)) + (text ? std::string(": ") + text : "") +
                           ")");
}

/// The PETSc objects of one solve, destroyed in every case. `db` is the options database of
/// this solve: PETSC_OPTIONS, then SolverOptions::petsc_options, pushed as PETSc's default while
/// the solver is built and run, so one model's options never leak into the next.
struct GamgObjects
{
  PetscOptions     db     = nullptr;
  bool             pushed = false;
  KSP              ksp    = nullptr;
  MatNullSpace     nsp = nullptr;
  std::vector<Vec> modes;
  ~GamgObjects()
  {
    if (pushed)
      PetscOptionsPop();
    if (db)
      PetscOptionsDestroy(&db);
    if (ksp)
      KSPDestroy(&ksp);
    if (nsp)
      MatNullSpaceDestroy(&nsp);
    for (Vec& v : modes)
      VecDestroy(&v);
  }
};

// The near null space: the six modes, orthonormalised by modified Gram-Schmidt
// (MatNullSpaceCreate takes orthonormal vectors).
void set_near_null_space(GamgObjects& g, Mat M, Vec like, const std::vector<double>& modes,
                         MPI_Comm comm)
{
  const std::size_t n_local = modes.size() / 6;
  g.modes.assign(6, nullptr);
  for (int k = 0; k < 6; ++k)
  {
    check(VecDuplicate(like, &g.modes[k]), "VecDuplicate");
    PetscScalar* a = nullptr;
    check(VecGetArray(g.modes[k], &a), "VecGetArray");
    for (std::size_t i = 0; i < n_local; ++i)
      a[i] = modes[k * n_local + i];
    check(VecRestoreArray(g.modes[k], &a), "VecRestoreArray");
    for (int j = 0; j < k; ++j)
    {
      PetscScalar dot = 0;
      check(VecDot(g.modes[k], g.modes[j], &dot), "VecDot");
      check(VecAXPY(g.modes[k], -dot, g.modes[j]), "VecAXPY");
    }
    PetscReal norm = 0;
    check(VecNormalize(g.modes[k], &norm), "VecNormalize");
  }
  check(MatNullSpaceCreate(comm, PETSC_FALSE, 6, g.modes.data(), &g.nsp), "MatNullSpaceCreate");
  check(MatSetNearNullSpace(M, g.nsp), "MatSetNearNullSpace");
}
} // namespace

void ensure_petsc()
{
  ensure_mpi();
  PetscBool initialized = PETSC_FALSE;
  PetscInitialized(&initialized);
  if (initialized)
    return;
  // PETSC_OPTIONS (and ~/.petscrc) are read here; PETSc then finalises before MPI (atexit runs
  // in reverse order, and ensure_mpi() registered first).
  check(PetscInitializeNoArguments(), "PetscInitialize");
  // Errors come back as codes (check() turns them into exceptions), not as PETSc's printout;
  // crashes stay the process's own, not PETSc's signal handler's.
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  PetscPopSignalHandler();
  std::atexit(
      []
      {
        PetscBool finalized = PETSC_FALSE;
        PetscFinalized(&finalized);
        if (!finalized)
          PetscFinalize();
      });
}

void solve_with_gamg(const dealii::PETScWrappers::MPI::SparseMatrix& A,
                     const dealii::PETScWrappers::MPI::Vector&       b,
                     dealii::PETScWrappers::MPI::Vector&             x,
                     const std::vector<double>&                      modes,
                     bool                                            nodal,
                     MPI_Comm                                        comm,
                     const SolverOptions&                            opt,
                     SolveStats&                                     st)
{
  ensure_petsc();
  auto        t0 = std::chrono::steady_clock::now();
  Mat         M  = A;
  Vec         vb = b, vx = x;
  GamgObjects g;
  if (nodal)
    check(MatSetBlockSize(M, 3), "MatSetBlockSize(3)");
  set_near_null_space(g, M, vb, modes, comm);

  check(KSPCreate(comm, &g.ksp), "KSPCreate");
  check(KSPSetOperators(g.ksp, M, M), "KSPSetOperators");
  check(KSPSetType(g.ksp, KSPCG), "KSPSetType(cg)");
  // the ML path's stop, ||r|| <= rel_tol ||b|| in the true residual (zero initial guess)
  check(KSPSetNormType(g.ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  check(KSPSetTolerances(g.ksp, opt.rel_tol, 1e-300, PETSC_DEFAULT, opt.max_iterations),
        "KSPSetTolerances");
  PC pc = nullptr;
  check(KSPGetPC(g.ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, PCGAMG), "PCSetType(gamg)");
  check(PetscOptionsCreate(&g.db), "PetscOptionsCreate");
  if (const char* env = std::getenv("PETSC_OPTIONS"))
    check(PetscOptionsInsertString(g.db, env),
          ("reading PETSC_OPTIONS '" + std::string(env) + "'").c_str());
  check(PetscOptionsInsertString(g.db, opt.petsc_options.c_str()),
        ("reading petsc.options '" + opt.petsc_options + "'").c_str());
  check(PetscOptionsPush(g.db), "PetscOptionsPush");
  g.pushed = true;
  check(KSPSetFromOptions(g.ksp), "KSPSetFromOptions");
  check(KSPSetUp(g.ksp), "KSPSetUp (GAMG hierarchy)");
  check(PCSetUp(pc), "PCSetUp (GAMG hierarchy)");
  st.t_precondition += seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  check(KSPSolve(g.ksp, vb, vx), "KSPSolve");
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  PetscInt           its    = 0;
  PetscReal          rnorm = 0, bnorm = 0;
  check(KSPGetConvergedReason(g.ksp, &reason), "KSPGetConvergedReason");
  check(KSPGetIterationNumber(g.ksp, &its), "KSPGetIterationNumber");
  check(KSPGetResidualNorm(g.ksp, &rnorm), "KSPGetResidualNorm");
  check(VecNorm(vb, NORM_2, &bnorm), "VecNorm");
  st.converged  = reason > 0;
  st.iterations = int(its);
  st.residual   = double(rnorm) / std::max(double(bnorm), 1e-300);
  st.t_solve    = seconds_since(t0);
}
} // namespace ccnbd::fem
