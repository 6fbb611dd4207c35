// Linear elasticity on gmsh tets: deal.II 9.4 (FE_SimplexP, MappingFE, QGaussSimplex) with
// CG with Trilinos ML or PETSc GAMG; see elasticity.hpp and ../shared/notes/fem-methods.md sections 3 and 5.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/format.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"
#include "model_impl.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/petsc_sparse_matrix.h>
#include <deal.II/lac/petsc_vector.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/resource.h>
#include <stdexcept>

namespace ccnbd::fem
{
using namespace dealii;
namespace tag = ccnbd::meshes;

namespace
{
} // namespace

void ensure_mpi()
{
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized)
    return;
  MPI_Init(nullptr, nullptr);
  std::atexit(
      []
      {
        int finalized = 0;
        MPI_Finalized(&finalized);
        if (!finalized)
          MPI_Finalize();
      });
}

int mpi_rank()
{
  ensure_mpi();
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

std::vector<std::string> mpi_allgather(const std::string& mine)
{
  ensure_mpi();
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  int              len = int(mine.size());
  std::vector<int> lens(n), offs(n, 0);
  MPI_Allgather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < n; ++r)
    offs[r] = offs[r - 1] + lens[r - 1];
  std::string all(std::size_t(offs[n - 1] + lens[n - 1]), '\0');
  MPI_Allgatherv(
      mine.data(), len, MPI_CHAR, all.data(), lens.data(), offs.data(), MPI_CHAR, MPI_COMM_WORLD);
  std::vector<std::string> parts;
  for (int r = 0; r < n; ++r)
    parts.push_back(all.substr(std::size_t(offs[r]), std::size_t(lens[r])));
  return parts;
}

int mpi_size()
{
  ensure_mpi();
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

namespace
{
int rank_local_depth = 0; // RankLocalScope nesting (one thread drives the FEM of a process)
} // namespace

RankLocalScope::RankLocalScope()
{
  ++rank_local_depth;
}

RankLocalScope::~RankLocalScope()
{
  --rank_local_depth;
}

bool rank_local()
{
  return rank_local_depth > 0;
}

int model_rank()
{
  return rank_local() ? 0 : mpi_rank();
}

int model_size()
{
  return rank_local() ? 1 : mpi_size();
}

void model_barrier()
{
  if (!rank_local())
  {
    ensure_mpi();
    MPI_Barrier(MPI_COMM_WORLD);
  }
}

namespace
{
std::unique_ptr<parallel::TriangulationBase<3>> make_triangulation(MPI_Comm c)
{
  if (Utilities::MPI::n_mpi_processes(c) == 1)
    return std::make_unique<parallel::shared::Triangulation<3>>(c);
  return std::make_unique<parallel::fullydistributed::Triangulation<3>>(c);
}

// The mesh file into the model's triangulation. Several ranks: rank 0 reads and refines the
// whole mesh, partitions it (METIS) and hands each rank the description of its own cells and
// their ghosts (TriangulationDescription, deal.II's recipe for fullydistributed meshes).
void read_mesh(ElasticModel::Impl& d, const std::string& msh_path, int n_refinements)
{
  const auto read = [&](Triangulation<3>& t)
  {
    std::ifstream in(msh_path);
    GridIn<3>     gi;
    gi.attach_triangulation(t);
    gi.read_msh(in);
    if (n_refinements > 0)
      t.refine_global(n_refinements);
  };
  if (!d.distributed)
  {
    read(d.tria);
    return;
  }
  const auto description =
      TriangulationDescription::Utilities::create_description_from_triangulation_in_groups<3, 3>(
          read,
          [](Triangulation<3>& t, const MPI_Comm& comm, unsigned int)
          { GridTools::partition_triangulation(Utilities::MPI::n_mpi_processes(comm), t); },
          d.comm,
          int(Utilities::MPI::n_mpi_processes(d.comm)));
  static_cast<parallel::fullydistributed::Triangulation<3>&>(d.tria).create_triangulation(
      description);
}
} // namespace

ElasticModel::Impl::Impl(int p, MPI_Comm c)
    : comm(c), tria_owner(make_triangulation(c)), tria(*tria_owner),
      distributed(Utilities::MPI::n_mpi_processes(c) > 1), degree(p), fe_scalar(p),
      fe(FE_SimplexP<3>(p), 3), mapping(FE_SimplexP<3>(1))
{
}

ElasticModel::ElasticModel(const std::string& msh_path, int degree, int n_refinements)
    : ElasticModel(msh_path, degree, n_refinements, false)
{
}

ElasticModel::ElasticModel(const std::string& msh_path,
                           int                degree,
                           int                n_refinements,
                           bool               rank_local)
{
  ensure_mpi();
  if (degree < 1 || degree > 2)
    throw InputError("fem: element degree " + std::to_string(degree) + " (valid: 1 or 2)");
  if (n_refinements < 0 || n_refinements > 3)
    throw InputError("fem: refinements " + std::to_string(n_refinements) + " (valid: 0..3)");
  const auto t0 = std::chrono::steady_clock::now();
  impl_ = std::make_unique<Impl>(degree,
                                 rank_local || fem::rank_local() ? MPI_COMM_SELF : MPI_COMM_WORLD);
  if (!std::ifstream(msh_path))
    throw InputError("fem: cannot open mesh file '" + msh_path + "'");
  read_mesh(*impl_, msh_path, n_refinements);
  stats_.t_read  = seconds_since(t0);
  stats_.n_cells = impl_->tria.n_global_active_cells();
  stats_.n_ranks = Utilities::MPI::n_mpi_processes(impl_->comm);
}

ElasticModel::~ElasticModel() = default;

void ElasticModel::add_point_constraint(const PointConstraint& c)
{
  impl_->pins.push_back(c);
}

namespace
{
bool has_boundary(const ElasticModel::Impl& d, int id)
{
  const auto ids = d.tria.get_boundary_ids();
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

/// Quadrature at the support points of every DoF of a cell: their coordinates.
FEValues<3> support_point_values(const ElasticModel::Impl& d)
{
  return FEValues<3>(
      d.mapping, d.fe, Quadrature<3>(d.fe.get_unit_support_points()), update_quadrature_points);
}

// Step 1 (deal.II step-8 setup_system): DoFs, the Dirichlet conditions of the reduced model
// (ligament u_y = 0, symmetry_z u_z = 0, symmetry_x u_x = 0), the pins, and the sparsity pattern
// of the constrained matrix.
DynamicSparsityPattern setup_system(ElasticModel::Impl& d)
{
  d.dof.reinit(d.tria);
  d.dof.distribute_dofs(d.fe);
  d.owned = d.dof.locally_owned_dofs();
  DoFTools::extract_locally_relevant_dofs(d.dof, d.relevant);
  d.constraints.clear();
  d.constraints.reinit(d.relevant);
  const std::pair<int, int> dirichlet[] = {
      {tag::ligament, 1}, {tag::symmetry_z, 2}, {tag::symmetry_x, 0}};
  for (const auto& [bid, comp] : dirichlet)
    if (has_boundary(d, bid))
      VectorTools::interpolate_boundary_values(
          d.mapping,
          d.dof,
          bid,
          Functions::ZeroFunction<3>(3),
          d.constraints,
          d.fe.component_mask(FEValuesExtractors::Scalar(comp)));

  // each pin: the nearest support point of the component among this rank's cells, then the
  // nearest over the ranks (the lowest rank on a tie); one rank alone gives its own search
  FEValues<3>                          fsp = support_point_values(d);
  const unsigned int                   nd  = d.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(nd);
  for (const auto& pin : d.pins)
  {
    double                  best     = std::numeric_limits<double>::max();
    types::global_dof_index best_dof = 0;
    const Point<3>          target(pin.point[0], pin.point[1], pin.point[2]);
    for (const auto& cell : d.dof.active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      fsp.reinit(cell);
      cell->get_dof_indices(dofs);
      for (unsigned int i = 0; i < nd; ++i)
        if (int(d.fe.system_to_component_index(i).first) == pin.component &&
            fsp.quadrature_point(i).distance(target) < best)
        {
          best     = fsp.quadrature_point(i).distance(target);
          best_dof = dofs[i];
        }
    }
    if (Utilities::MPI::n_mpi_processes(d.comm) > 1)
    {
      struct
      {
        double value;
        int    rank;
      } mine{best, int(Utilities::MPI::this_mpi_process(d.comm))}, nearest{};
      MPI_Allreduce(&mine, &nearest, 1, MPI_DOUBLE_INT, MPI_MINLOC, d.comm);
      unsigned long long dof = best_dof;
      MPI_Bcast(&dof, 1, MPI_UNSIGNED_LONG_LONG, nearest.rank, d.comm);
      best_dof = types::global_dof_index(dof);
    }
    if (d.relevant.is_element(best_dof) && !d.constraints.is_constrained(best_dof))
      d.constraints.add_line(best_dof);
  }
  d.constraints.close();

  DynamicSparsityPattern dsp(d.relevant);
  DoFTools::make_sparsity_pattern(d.dof, dsp, d.constraints, false);
  SparsityTools::distribute_sparsity_pattern(dsp, d.owned, d.comm, d.relevant);
  return dsp;
}

/// The traction on load_patch: a uniform pressure, or the Hertz strip p0 sqrt(1 - (y/b)^2)
/// scaled so that its x-resultant is the requested force.
struct LoadShape
{
  Load   load;
  double scale   = 1.0; ///< p0 of the Hertz strip [Pa]
  double applied = 0;   ///< sum of |F_x| (Hertz) or |F_y| (uniform) [N]

  double profile(const Point<3>& x) const
  {
    if (load.profile == Load::Profile::uniform)
      return load.pressure;
    const double s = 1.0 - (x[1] / load.half_width) * (x[1] / load.half_width);
    return s > 0 ? std::sqrt(s) : 0.0;
  }
};

// The resultant of the unit profile over the load patch, which scales the Hertz pressure.
LoadShape load_shape(const ElasticModel::Impl& d, const Load& load)
{
  LoadShape ls{load};
  if (load.profile == Load::Profile::hertz && !(load.half_width > 0 && load.force > 0))
    throw InputError("fem: Hertz load needs force > 0 and half_width > 0");
  const QGaussSimplex<2> fquad(d.degree + 1);
  FEFaceValues<3>        ffv(d.mapping,
                      d.fe,
                      fquad,
                      update_values | update_quadrature_points | update_normal_vectors |
                          update_JxW_values);
  double fx = 0, fy = 0;
  for (const auto& cell : d.dof.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == tag::load_patch)
        {
          ffv.reinit(cell, f);
          for (unsigned int q = 0; q < fquad.size(); ++q)
          {
            const double p = ls.profile(ffv.quadrature_point(q));
            fx += p * std::abs(ffv.normal_vector(q)[0]) * ffv.JxW(q);
            fy += p * std::abs(ffv.normal_vector(q)[1]) * ffv.JxW(q);
          }
        }
  fx = Utilities::MPI::sum(fx, d.comm);
  fy = Utilities::MPI::sum(fy, d.comm);
  if (load.profile == Load::Profile::hertz)
  {
    if (std::abs(fx) <= 0)
      throw std::runtime_error("fem: the Hertz strip misses the load patch (b too small?)");
    ls.scale   = load.force / std::abs(fx);
    ls.applied = load.force;
  }
  else
    ls.applied = std::abs(fy);
  return ls;
}

// Step 2 (step-8 assemble_system): isotropic Hooke's law sigma = lambda tr(eps) I + 2 mu eps;
// weak form a(u, v) = (sigma(u), eps(v)) = (t, v)_load_patch on P1/P2 tets, into either
// backend's matrix (Trilinos or PETSc: the same cell matrices, the same constraints).
template <typename MatrixType, typename VectorType>
void assemble_system(const ElasticModel::Impl& d,
                     const Material&           m,
                     const LoadShape&          ls,
                     MatrixType&               A,
                     VectorType&               rhs)
{
  const double lambda = m.E * m.nu / ((1 + m.nu) * (1 - 2 * m.nu));
  const double mu     = m.E / (2 * (1 + m.nu));
  // grad(phi_i) . grad(phi_j) on an affine tet has degree 2(p - 1); QGaussSimplex(n) is exact
  // to degree 2n - 1, so n = p integrates the stiffness exactly (P2: 4 points, not 10)
  const QGaussSimplex<3>           quad(d.degree);
  const QGaussSimplex<2>           fquad(d.degree + 1);
  FEValues<3>                      fev(d.mapping, d.fe, quad, update_gradients | update_JxW_values);
  FEFaceValues<3>                  ffv(d.mapping,
                      d.fe,
                      fquad,
                      update_values | update_quadrature_points | update_normal_vectors |
                          update_JxW_values);
  const FEValuesExtractors::Vector disp(0);
  const unsigned int               nd = d.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(nd);
  FullMatrix<double>                 cell_matrix(nd, nd);
  Vector<double>                     cell_rhs(nd);
  std::vector<SymmetricTensor<2, 3>> eps(nd);
  std::vector<double>                div(nd);
  for (const auto& cell : d.dof.active_cell_iterators())
  {
    if (!cell->is_locally_owned())
      continue;
    cell_matrix = 0;
    cell_rhs    = 0;
    fev.reinit(cell);
    for (unsigned int q = 0; q < quad.size(); ++q)
    {
      for (unsigned int i = 0; i < nd; ++i)
      {
        eps[i] = fev[disp].symmetric_gradient(i, q);
        div[i] = trace(eps[i]);
      }
      const double w = fev.JxW(q);
      for (unsigned int i = 0; i < nd; ++i)
        for (unsigned int j = 0; j <= i; ++j)
          cell_matrix(i, j) += (lambda * div[i] * div[j] + 2 * mu * (eps[i] * eps[j])) * w;
    }
    for (unsigned int i = 0; i < nd; ++i)
      for (unsigned int j = i + 1; j < nd; ++j)
        cell_matrix(i, j) = cell_matrix(j, i);
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == tag::load_patch)
      {
        ffv.reinit(cell, f);
        for (unsigned int q = 0; q < fquad.size(); ++q)
        {
          const Tensor<1, 3> t =
              -ls.scale * ls.profile(ffv.quadrature_point(q)) * ffv.normal_vector(q);
          for (unsigned int i = 0; i < nd; ++i)
            cell_rhs(i) += t * ffv[disp].value(i, q) * ffv.JxW(q);
        }
      }
    cell->get_dof_indices(dofs);
    d.constraints.distribute_local_to_global(cell_matrix, cell_rhs, dofs, A, rhs);
  }
  A.compress(VectorOperation::add);
  rhs.compress(VectorOperation::add);
}

// The six rigid-body modes (translations, rotations about the centroid) at the owned DoFs,
// column-major (n_owned x 6): the near null space of both AMG backends.
std::vector<double> rigid_body_modes(const ElasticModel::Impl& d)
{
  const std::size_t   n_local = d.owned.n_elements();
  std::vector<double> modes(6 * n_local, 0.0);
  std::vector<bool>   done(n_local, false);
  // the rotations' centre: any point gives the same span; the vertex mean where every rank
  // holds every vertex, the bounding box's middle where each holds its own part
  Point<3> centre;
  if (!d.distributed)
    for (const auto& v : d.tria.get_vertices())
      centre += v / double(d.tria.n_vertices());
  else
  {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const auto& cell : d.tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int v = 0; v < cell->n_vertices(); ++v)
          for (int c = 0; c < 3; ++c)
          {
            lo[c] = std::min(lo[c], cell->vertex(v)[c]);
            hi[c] = std::max(hi[c], cell->vertex(v)[c]);
          }
    MPI_Allreduce(MPI_IN_PLACE, lo, 3, MPI_DOUBLE, MPI_MIN, d.comm);
    MPI_Allreduce(MPI_IN_PLACE, hi, 3, MPI_DOUBLE, MPI_MAX, d.comm);
    for (int c = 0; c < 3; ++c)
      centre[c] = 0.5 * (lo[c] + hi[c]);
  }
  FEValues<3>                          fsp = support_point_values(d);
  const unsigned int                   nd  = d.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(nd);
  for (const auto& cell : d.dof.active_cell_iterators())
  {
    if (!cell->is_locally_owned())
      continue;
    fsp.reinit(cell);
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < nd; ++i)
    {
      if (!d.owned.is_element(dofs[i]))
        continue;
      const std::size_t k = d.owned.index_within_set(dofs[i]);
      if (done[k])
        continue;
      done[k]                = true;
      const unsigned int c   = d.fe.system_to_component_index(i).first;
      const Tensor<1, 3> x   = fsp.quadrature_point(i) - centre;
      modes[c * n_local + k] = 1.0;
      // rotations: about z (-y, x, 0), about x (0, -z, y), about y (z, 0, -x)
      const double rz[3] = {-x[1], x[0], 0.0}, rx[3] = {0.0, -x[2], x[1]},
                   ry[3]     = {x[2], 0.0, -x[0]};
      modes[3 * n_local + k] = rz[c];
      modes[4 * n_local + k] = rx[c];
      modes[5 * n_local + k] = ry[c];
    }
  }
  return modes;
}

// Node-wise aggregation (block size 3) needs the numbering index % 3 == component for every
// owned DoF, on every rank.
bool node_interleaved(const ElasticModel::Impl& d)
{
  bool               interleaved = d.owned.n_elements() % 3 == 0;
  const unsigned int nd          = d.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(nd);
  for (const auto& cell : d.dof.active_cell_iterators())
  {
    if (!interleaved)
      break;
    if (!cell->is_locally_owned())
      continue;
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < nd; ++i)
      if (d.owned.is_element(dofs[i]) &&
          (d.owned.index_within_set(dofs[i]) % 3 != d.fe.system_to_component_index(i).first))
        interleaved = false;
  }
  return Utilities::MPI::min(int(interleaved), d.comm) == 1;
}

// Step 3, backend ml: Trilinos ML (smoothed or plain aggregation) with the rigid-body modes,
// then deal.II's CG.
void solve_with_ml(ElasticModel::Impl& d, const SolverOptions& opt, SolveStats& st)
{
  auto                      t0    = std::chrono::steady_clock::now();
  const std::vector<double> modes = rigid_body_modes(d);
  const bool                nodal = opt.amg_nodal && node_interleaved(d);
  st.amg_nodal                    = nodal;
  TrilinosWrappers::PreconditionAMG                 amg;
  TrilinosWrappers::PreconditionAMG::AdditionalData data;
  data.elliptic              = true;
  data.higher_order_elements = d.degree > 1;
  data.smoother_sweeps       = unsigned(std::max(1, opt.amg_sweeps));
  data.aggregation_threshold = opt.amg_threshold;
  Teuchos::ParameterList              plist;
  std::unique_ptr<Epetra_MultiVector> dcm;
  data.set_parameters(plist, dcm, d.matrix);
  plist.set("null space: type", "pre-computed");
  plist.set("null space: dimension", 6);
  plist.set("null space: vectors", const_cast<double*>(modes.data()));
  plist.set("PDE equations", nodal ? 3 : 1);
  plist.set("aggregation: damping factor", opt.amg_damping);
  plist.set("coarse: max size", std::max(opt.amg_coarse_size, 6));
  amg.initialize(d.matrix, plist);
  st.t_precondition = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  SolverControl control(opt.max_iterations, opt.rel_tol * d.rhs.l2_norm(), false, false);
  SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
  st.converged = true;
  try
  {
    cg.solve(d.matrix, d.solution, d.rhs, amg);
  }
  catch (const SolverControl::NoConvergence&)
  {
    st.converged = false;
  }
  st.iterations = control.last_step();
  st.residual   = control.last_value() / std::max(d.rhs.l2_norm(), 1e-300);
  st.t_solve    = seconds_since(t0);
}

/// The owned entries of a PETSc vector into the Trilinos vector of the same layout.
void copy_owned(const PETScWrappers::MPI::Vector& from, TrilinosWrappers::MPI::Vector& to)
{
  const auto range = from.local_range();
  for (auto i = range.first; i < range.second; ++i)
    to[i] = from[i];
  to.compress(VectorOperation::insert);
}

std::size_t peak_rss_kB()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return std::size_t(u.ru_maxrss);
}
} // namespace

// Isotropic linear elasticity, deal.II step-8/step-17: set up, assemble, solve with the chosen
// backend; the solution and the right-hand side end in the Trilinos vectors that the domain
// integrals read, whichever backend solved.
const SolveStats& ElasticModel::solve(const Material& m, const Load& load, const SolverOptions& opt)
{
  Impl& d = *impl_;
  if (!(m.E > 0) || !(m.nu > -1 && m.nu < 0.5))
    throw InputError("fem: material E = " + std::to_string(m.E) +
                     " Pa, nu = " + std::to_string(m.nu) + " (valid: E > 0, -1 < nu < 0.5)");
  if (!has_boundary(d, tag::load_patch))
    throw std::runtime_error("fem: the mesh has no load_patch faces (physical tag 2)");
  auto                         t0  = std::chrono::steady_clock::now();
  const DynamicSparsityPattern dsp = setup_system(d);
  d.rhs.reinit(d.owned, d.comm);
  d.solution.reinit(d.owned, d.comm);
  stats_.n_dofs  = d.dof.n_dofs();
  stats_.t_setup = seconds_since(t0);
  const LoadShape ls = load_shape(d, load);
  applied_force_     = ls.applied;

  if (opt.backend == SolverOptions::Backend::ml)
  {
    stats_.solver = "ml";
    t0            = std::chrono::steady_clock::now();
    d.matrix.reinit(d.owned, d.owned, dsp, d.comm);
    assemble_system(d, m, ls, d.matrix, d.rhs);
    stats_.t_assemble = seconds_since(t0);
    solve_with_ml(d, opt, stats_);
  }
  else
  {
    // Step 3, backend gamg: the same system in a PETSc matrix, PETSc's KSPCG + PCGAMG
    // (elasticity_petsc.cpp); the Trilinos matrix is never allocated.
    stats_.solver = "gamg";
    ensure_petsc();
    t0 = std::chrono::steady_clock::now();
    PETScWrappers::MPI::SparseMatrix A;
    PETScWrappers::MPI::Vector       b(d.owned, d.comm), x(d.owned, d.comm);
    A.reinit(d.owned, d.owned, dsp, d.comm);
    assemble_system(d, m, ls, A, b);
    stats_.t_assemble = seconds_since(t0);
    t0                = std::chrono::steady_clock::now();
    const std::vector<double> modes = rigid_body_modes(d);
    stats_.amg_nodal                = opt.amg_nodal && node_interleaved(d);
    stats_.t_precondition           = seconds_since(t0);
    solve_with_gamg(A, b, x, modes, stats_.amg_nodal, d.comm, opt, stats_);
    copy_owned(x, d.solution);
    copy_owned(b, d.rhs);
  }
  t0 = std::chrono::steady_clock::now();
  d.constraints.distribute(d.solution);
  d.ghosted.reinit(d.owned, d.relevant, d.comm);
  d.ghosted = d.solution;
  stats_.t_solve += seconds_since(t0);
  stats_.peak_rss_kB = peak_rss_kB();
  d.solved           = true;
  return stats_;
}

double ElasticModel::strain_energy() const
{
  if (!impl_->solved)
    throw std::logic_error("fem: strain_energy() before solve()");
  return 0.5 * (impl_->rhs * impl_->solution);
}

namespace
{
/// The displacement vector "displacement_m" of a 3-component field (shared by both writers).
template <typename VectorType>
void add_displacement(DataOut<3>& out, const VectorType& u)
{
  const std::vector<std::string> names(3, "displacement_m");
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> interp(
      3, DataComponentInterpretation::component_is_part_of_vector);
  out.add_data_vector(u, names, DataOut<3>::type_dof_data, interp);
}
} // namespace

void write_displacement_vtu(const DoFHandler<3>& dof, const Mapping<3>& mapping, unsigned int degree,
                            const Vector<double>& u, const std::string& path,
                            const std::function<void(DataOut<3>&)>& extra)
{
  DataOut<3> out;
  out.attach_dof_handler(dof);
  add_displacement(out, u);
  if (extra)
    extra(out);
  out.build_patches(mapping, degree);
  write_file_atomic(path, [&](std::ostream& os) { out.write_vtu(os); });
}

void ElasticModel::write_vtu(const std::string& path) const
{
  const Impl& d = *impl_;
  if (Utilities::MPI::n_mpi_processes(d.comm) == 1)
  {
    write_displacement_vtu(d.dof, d.mapping, d.degree, Vector<double>(d.ghosted), path);
    return;
  }
  DataOut<3> out;
  out.attach_dof_handler(d.dof);
  add_displacement(out, d.ghosted);
  out.build_patches(d.mapping, d.degree);
  const std::string tmp = path + ".tmp.vtu";
  out.write_vtu_in_parallel(tmp, d.comm);
  if (Utilities::MPI::this_mpi_process(d.comm) == 0)
    std::rename(tmp.c_str(), path.c_str());
}
} // namespace ccnbd::fem
