// Private: the deal.II objects behind ElasticModel, shared by elasticity.cpp and
// domain_integral.cpp.
#pragma once

#include "ccnbd/fem/elasticity.hpp"

#include <deal.II/distributed/shared_tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace ccnbd::fem
{
struct ElasticModel::Impl
{
  Impl(int degree, MPI_Comm comm);

  MPI_Comm                                   comm;
  dealii::parallel::shared::Triangulation<3> tria;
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
} // namespace ccnbd::fem
