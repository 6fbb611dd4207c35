// Linear elasticity on gmsh tets: deal.II 9.4 (FE_SimplexP, MappingFE, QGaussSimplex) with
// Trilinos ML + CG; see elasticity.hpp and ../shared/notes/fem-methods.md sections 3 and 5.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"
#include "model_impl.hpp"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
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
#include <stdexcept>

namespace ccnbd::fem
{
using namespace dealii;
namespace tag = ccnbd::meshes;

namespace
{
double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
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

ElasticModel::Impl::Impl(int p, MPI_Comm c)
    : comm(c), tria(c), degree(p), fe_scalar(p), fe(FE_SimplexP<3>(p), 3),
      mapping(FE_SimplexP<3>(1))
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
  std::ifstream in(msh_path);
  if (!in)
    throw InputError("fem: cannot open mesh file '" + msh_path + "'");
  GridIn<3> gi;
  gi.attach_triangulation(impl_->tria);
  gi.read_msh(in);
  if (n_refinements > 0)
    impl_->tria.refine_global(n_refinements);
  stats_.t_read  = seconds_since(t0);
  stats_.n_cells = impl_->tria.n_global_active_cells();
  stats_.n_ranks = Utilities::MPI::n_mpi_processes(impl_->comm);
}

ElasticModel::~ElasticModel() = default;

void ElasticModel::add_point_constraint(const PointConstraint& c)
{
  impl_->pins.push_back(c);
}

// Isotropic Hooke's law sigma = lambda tr(eps) I + 2 mu eps; weak form a(u, v) = (sigma(u), eps(v))
// = (t, v)_load_patch, assembled on P2 tets (deal.II step-8/step-17 pattern).
const SolveStats& ElasticModel::solve(const Material& m, const Load& load, const SolverOptions& opt)
{
  Impl& d = *impl_;
  if (!(m.E > 0) || !(m.nu > -1 && m.nu < 0.5))
    throw InputError("fem: material E = " + std::to_string(m.E) +
                     " Pa, nu = " + std::to_string(m.nu) + " (valid: E > 0, -1 < nu < 0.5)");
  auto       t0  = std::chrono::steady_clock::now();
  const auto ids = d.tria.get_boundary_ids();
  const auto has = [&](int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
  if (!has(tag::load_patch))
    throw std::runtime_error("fem: the mesh has no load_patch faces (physical tag 2)");

  d.dof.reinit(d.tria);
  d.dof.distribute_dofs(d.fe);
  d.owned = d.dof.locally_owned_dofs();
  DoFTools::extract_locally_relevant_dofs(d.dof, d.relevant);
  d.constraints.clear();
  d.constraints.reinit(d.relevant);
  const std::pair<int, int> dirichlet[] = {
      {tag::ligament, 1}, {tag::symmetry_z, 2}, {tag::symmetry_x, 0}};
  for (const auto& [bid, comp] : dirichlet)
    if (has(bid))
      VectorTools::interpolate_boundary_values(
          d.mapping,
          d.dof,
          bid,
          Functions::ZeroFunction<3>(3),
          d.constraints,
          d.fe.component_mask(FEValuesExtractors::Scalar(comp)));

  // support points of every cell (all cells exist on every rank of a shared triangulation)
  FEValues<3> fsp(
      d.mapping, d.fe, Quadrature<3>(d.fe.get_unit_support_points()), update_quadrature_points);
  const unsigned int                   nd = d.fe.n_dofs_per_cell();
  std::vector<types::global_dof_index> dofs(nd);
  for (const auto& pin : d.pins)
  {
    double                  best     = std::numeric_limits<double>::max();
    types::global_dof_index best_dof = 0;
    const Point<3>          target(pin.point[0], pin.point[1], pin.point[2]);
    for (const auto& cell : d.dof.active_cell_iterators())
    {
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
    if (d.relevant.is_element(best_dof) && !d.constraints.is_constrained(best_dof))
      d.constraints.add_line(best_dof);
  }
  d.constraints.close();

  DynamicSparsityPattern dsp(d.relevant);
  DoFTools::make_sparsity_pattern(d.dof, dsp, d.constraints, false);
  SparsityTools::distribute_sparsity_pattern(dsp, d.owned, d.comm, d.relevant);
  d.matrix.reinit(d.owned, d.owned, dsp, d.comm);
  d.rhs.reinit(d.owned, d.comm);
  d.solution.reinit(d.owned, d.comm);
  stats_.n_dofs  = d.dof.n_dofs();
  stats_.t_setup = seconds_since(t0);

  // ---- assembly
  t0                                      = std::chrono::steady_clock::now();
  const double                     lambda = m.E * m.nu / ((1 + m.nu) * (1 - 2 * m.nu));
  const double                     mu     = m.E / (2 * (1 + m.nu));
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
  const double                     b = load.half_width;
  if (load.profile == Load::Profile::hertz && !(b > 0 && load.force > 0))
    throw InputError("fem: Hertz load needs force > 0 and half_width > 0");
  const auto profile = [&](const Point<3>& x)
  {
    if (load.profile == Load::Profile::uniform)
      return load.pressure;
    const double s = 1.0 - (x[1] / b) * (x[1] / b);
    return s > 0 ? std::sqrt(s) : 0.0;
  };
  // resultant of the unit profile, to scale the Hertz pressure to the requested force
  double fx = 0, fy = 0;
  for (const auto& cell : d.dof.active_cell_iterators())
    if (cell->is_locally_owned())
      for (const auto f : cell->face_indices())
        if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == tag::load_patch)
        {
          ffv.reinit(cell, f);
          for (unsigned int q = 0; q < fquad.size(); ++q)
          {
            const double p = profile(ffv.quadrature_point(q));
            fx += p * std::abs(ffv.normal_vector(q)[0]) * ffv.JxW(q);
            fy += p * std::abs(ffv.normal_vector(q)[1]) * ffv.JxW(q);
          }
        }
  fx           = Utilities::MPI::sum(fx, d.comm);
  fy           = Utilities::MPI::sum(fy, d.comm);
  double scale = 1.0;
  if (load.profile == Load::Profile::hertz)
  {
    if (std::abs(fx) <= 0)
      throw std::runtime_error("fem: the Hertz strip misses the load patch (b too small?)");
    scale          = load.force / std::abs(fx);
    applied_force_ = load.force;
  }
  else
    applied_force_ = std::abs(fy);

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
          const Tensor<1, 3> t = -scale * profile(ffv.quadrature_point(q)) * ffv.normal_vector(q);
          for (unsigned int i = 0; i < nd; ++i)
            cell_rhs(i) += t * ffv[disp].value(i, q) * ffv.JxW(q);
        }
      }
    cell->get_dof_indices(dofs);
    d.constraints.distribute_local_to_global(cell_matrix, cell_rhs, dofs, d.matrix, d.rhs);
  }
  d.matrix.compress(VectorOperation::add);
  d.rhs.compress(VectorOperation::add);
  stats_.t_assemble = seconds_since(t0);

  // ---- AMG with the six rigid-body modes (translations, rotations about the centroid)
  t0                          = std::chrono::steady_clock::now();
  const std::size_t   n_local = d.owned.n_elements();
  std::vector<double> modes(6 * n_local, 0.0);
  std::vector<bool>   done(n_local, false);
  Point<3>            centre;
  for (const auto& v : d.tria.get_vertices())
    centre += v / double(d.tria.n_vertices());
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
  // node-wise aggregation needs the numbering index % 3 == component for every owned DoF
  bool interleaved = opt.amg_nodal && d.owned.n_elements() % 3 == 0;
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
  interleaved      = Utilities::MPI::min(int(interleaved), d.comm) == 1;
  stats_.amg_nodal = interleaved;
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
  plist.set("null space: vectors", modes.data());
  plist.set("PDE equations", interleaved ? 3 : 1);
  plist.set("aggregation: damping factor", opt.amg_damping);
  plist.set("coarse: max size", std::max(opt.amg_coarse_size, 6));
  amg.initialize(d.matrix, plist);
  stats_.t_precondition = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  SolverControl control(opt.max_iterations, opt.rel_tol * d.rhs.l2_norm(), false, false);
  SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
  stats_.converged = true;
  try
  {
    cg.solve(d.matrix, d.solution, d.rhs, amg);
  }
  catch (const SolverControl::NoConvergence&)
  {
    stats_.converged = false;
  }
  stats_.iterations = control.last_step();
  stats_.residual   = control.last_value() / std::max(d.rhs.l2_norm(), 1e-300);
  d.constraints.distribute(d.solution);
  d.ghosted.reinit(d.owned, d.relevant, d.comm);
  d.ghosted      = d.solution;
  stats_.t_solve = seconds_since(t0);
  d.solved       = true;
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
