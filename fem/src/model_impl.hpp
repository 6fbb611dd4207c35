// Private: the deal.II objects behind ElasticModel, shared by elasticity.cpp,
// elasticity_petsc.cpp and domain_integral.cpp.
#pragma once

#include "ccnbd/fem/elasticity.hpp"

#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace ccnbd::fem
{
struct ElasticModel::Impl
{
  Impl(int degree, MPI_Comm comm);

  MPI_Comm comm;
  /// parallel::shared on one rank (unchanged from earlier versions); on several ranks
  /// parallel::fullydistributed: rank 0 alone reads and partitions the mesh, and each rank then
  /// holds only its own cells and one layer of ghosts (docs/fem-ystar.md "Solver backends":
  /// the replicated mesh was 0.55 kB per DoF on every rank).
  std::unique_ptr<dealii::parallel::TriangulationBase<3>> tria_owner;
  dealii::parallel::TriangulationBase<3>&                 tria;
  bool                                                    distributed = false;
  int                                        degree;
  dealii::FE_SimplexP<3>                     fe_scalar;
  dealii::FESystem<3>                        fe;
  dealii::MappingFE<3>                       mapping;
  dealii::DoFHandler<3>                      dof;
  dealii::AffineConstraints<double>          constraints;
  dealii::IndexSet                           owned, relevant;
  dealii::TrilinosWrappers::SparseMatrix     matrix;
  dealii::TrilinosWrappers::MPI::Vector      rhs, solution; ///< owned entries
  dealii::TrilinosWrappers::MPI::Vector      ghosted;       ///< solution with relevant ghosts
  std::vector<PointConstraint>               pins;
  bool                                       solved = false;
};

/// PetscInitialize on first use (after ensure_mpi(); PetscFinalize at exit), errors as codes.
void ensure_petsc();

/// Backend gamg (elasticity_petsc.cpp): KSPCG + PCGAMG on A x = b, the rigid-body `modes`
/// (column-major, owned DoFs x 6) as near null space, block size 3 when `nodal`; PETSc's options
/// (PETSC_OPTIONS, then SolverOptions::petsc_options, in a database of this solve's own) are
/// read last, so they override every default set here. Fills the precondition and solve times, iterations, residual and
/// convergence of `st`.
void solve_with_gamg(const dealii::PETScWrappers::MPI::SparseMatrix& A,
                     const dealii::PETScWrappers::MPI::Vector&       b,
                     dealii::PETScWrappers::MPI::Vector&             x,
                     const std::vector<double>&                      modes,
                     bool                                            nodal,
                     MPI_Comm                                        comm,
                     const SolverOptions&                            opt,
                     SolveStats&                                     st);
} // namespace ccnbd::fem
