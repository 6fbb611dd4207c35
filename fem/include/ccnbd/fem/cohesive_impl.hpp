// Internal to fem/src/cohesive*.cpp: the deal.II state of CohesiveModel (cohesive.hpp), shared
// by the set-up and assembly (cohesive.cpp) and the load-step loop (cohesive_run.cpp).
// Not for use outside the cohesive model.
#pragma once

#include "ccnbd/core/format.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/fem/cohesive.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ccnbd::fem
{
using namespace dealii;
namespace tag = ccnbd::meshes;

namespace cohesive_detail
{
struct LigamentFace
{
  std::vector<types::global_dof_index> dofs; ///< u_y dofs with support on the face
  std::vector<double>                  N;    ///< N[q * n + i]
  std::vector<double>                  JxW;
  std::vector<Point<2>>                xz;   ///< (x, z) of the quadrature points
  double                               diameter = 0;
  unsigned int                         cell     = 0; ///< active cell index
  std::size_t                          q0       = 0; ///< offset into the per-point arrays
};

} // namespace cohesive_detail

struct CohesiveModel::Impl
{
  CohesiveSetup              setup;
  Triangulation<3>           tria;
  std::unique_ptr<FESystem<3>> fe;
  MappingFE<3>               mapping{FE_SimplexP<3>(1)};
  DoFHandler<3>              dof;
  AffineConstraints<double>  constraints; ///< homogeneous: symmetry planes and load patch
  std::vector<types::global_dof_index> load_dofs;
  std::vector<Point<3>>      support;
  std::vector<cohesive_detail::LigamentFace> faces;
  std::size_t                n_q = 0;
  std::vector<double>        kappa; ///< committed history per ligament point
  types::global_dof_index    control_dof = 0;
  TrilinosWrappers::SparseMatrix K_full, K_c, K_t;
  Vector<double>             u;
  std::unique_ptr<TrilinosWrappers::PreconditionAMG> amg;
  CohesiveLaw                law;
  bool                       ready = false;

  void setup_dofs();
  void assemble_bulk(double E, double nu);
  void build_amg(const TrilinosWrappers::SparseMatrix& A);
  /// f_c (plain, unconstrained) and, if `K` given, K = K_c + cohesive tangent (secant if asked).
  void cohesive_terms(const Vector<double>& v, Vector<double>& fc,
                      TrilinosWrappers::SparseMatrix* K, bool secant) const;
  double opening_at(const Vector<double>& v, types::global_dof_index i) const { return 2 * v[i]; }
};

} // namespace ccnbd::fem
