// Cohesive-crack model on the reduced symmetric model (cohesive.hpp; docs/cohesive.md).
// Bulk: linear elasticity, K_full assembled once; the ligament faces (tag 11) carry the cohesive
// traction t(delta), delta = 2 u_y, as a nonlinear boundary term:
//   r(u) = K_full u + f_c(u),  f_c,i = int_lig t(2 u_y) N_i dA,  K_t = K + int_lig 2 t'(delta) N_i N_j dA
// with u = load_sign * Delta on the load patch (Dirichlet) and the symmetry planes fixed.
// Everything is serial (MPI_COMM_SELF): several ranks would each run the same model.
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

namespace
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

std::string num(double v)
{
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}
} // namespace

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
  std::vector<LigamentFace>  faces;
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

CohesiveModel::CohesiveModel() : impl_(std::make_unique<Impl>()) {}
CohesiveModel::~CohesiveModel() = default;

CohesiveModel::CohesiveModel(const std::string& msh_path, const CohesiveSetup& setup)
    : CohesiveModel()
{
  impl_->setup = setup;
  std::ifstream in(msh_path);
  if (!in)
    throw InputError("cohesive: cannot open mesh file '" + msh_path + "'");
  GridIn<3> gi;
  gi.attach_triangulation(impl_->tria);
  gi.read_msh(in);
  impl_->setup_dofs();
}

std::unique_ptr<CohesiveModel>
CohesiveModel::bar(double L, double w, int n_L, int n_w, CohesiveSetup setup)
{
  if (!(L > 0 && w > 0 && n_L >= 1 && n_w >= 1))
    throw InputError("cohesive bar: L, w > 0 and n_L, n_w >= 1 needed");
  std::unique_ptr<CohesiveModel> m(new CohesiveModel());
  setup.load_component = 1;
  setup.load_sign      = 1;
  m->impl_->setup      = setup;
  Triangulation<3> hex;
  GridGenerator::subdivided_hyper_rectangle(
      hex, {unsigned(n_w), unsigned(n_L), unsigned(n_w)}, Point<3>(0, 0, 0), Point<3>(w, L, w), true);
  GridGenerator::convert_hypercube_to_simplex_mesh(hex, m->impl_->tria);
  const types::boundary_id map_id[6] = {
      tag::symmetry_x, tag::outer_surface, tag::ligament, tag::load_patch, tag::symmetry_z,
      tag::outer_surface};
  for (const auto& cell : m->impl_->tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        cell->face(f)->set_boundary_id(map_id[cell->face(f)->boundary_id()]);
  m->impl_->setup_dofs();
  return m;
}

void CohesiveModel::Impl::setup_dofs()
{
  if (setup.degree < 1 || setup.degree > 2)
    throw InputError("cohesive: element degree " + std::to_string(setup.degree) +
                     " (valid: 1 or 2)");
  if (setup.face_quadrature < 1 || setup.face_quadrature > 6)
    throw InputError("cohesive: face_quadrature " + std::to_string(setup.face_quadrature) +
                     " (valid: 1..6)");
  const auto ids = tria.get_boundary_ids();
  const auto has = [&](int id) { return std::find(ids.begin(), ids.end(), id) != ids.end(); };
  if (!has(tag::ligament) || !has(tag::load_patch))
    throw std::runtime_error("cohesive: the mesh needs ligament (11) and load_patch (2) faces");
  fe = std::make_unique<FESystem<3>>(FE_SimplexP<3>(setup.degree), 3);
  dof.reinit(tria);
  dof.distribute_dofs(*fe);
  support.resize(dof.n_dofs());
  DoFTools::map_dofs_to_support_points(mapping, dof, support);

  constraints.clear();
  const std::pair<int, int> sym[] = {{tag::symmetry_z, 2}, {tag::symmetry_x, 0}};
  for (const auto& [bid, comp] : sym)
    if (has(bid))
      VectorTools::interpolate_boundary_values(
          mapping, dof, bid, Functions::ZeroFunction<3>(3), constraints,
          fe->component_mask(FEValuesExtractors::Scalar(comp)));
  std::map<types::global_dof_index, double> load_map;
  VectorTools::interpolate_boundary_values(
      mapping, dof, tag::load_patch, Functions::ConstantFunction<3>(1.0, 3), load_map,
      fe->component_mask(FEValuesExtractors::Scalar(setup.load_component)));
  load_dofs.clear();
  for (const auto& [i, v] : load_map)
    if (!constraints.is_constrained(i))
    {
      load_dofs.push_back(i);
      constraints.add_line(i);
    }
  constraints.close();

  // ligament faces: u_y shape values at the face quadrature points, stored once
  const QGaussSimplex<2> fq(setup.face_quadrature);
  FEFaceValues<3> ffv(mapping, *fe, fq, update_values | update_quadrature_points | update_JxW_values);
  std::vector<types::global_dof_index> cell_dofs(fe->n_dofs_per_cell());
  faces.clear();
  n_q = 0;
  double best = std::numeric_limits<double>::max();
  for (const auto& cell : dof.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == tag::ligament)
      {
        ffv.reinit(cell, f);
        cell->get_dof_indices(cell_dofs);
        LigamentFace lf;
        std::vector<unsigned int> local;
        for (unsigned int i = 0; i < fe->n_dofs_per_cell(); ++i)
          if (fe->system_to_component_index(i).first == 1 && fe->has_support_on_face(i, f))
          {
            local.push_back(i);
            lf.dofs.push_back(cell_dofs[i]);
          }
        for (unsigned int q = 0; q < fq.size(); ++q)
        {
          for (const unsigned int i : local)
            lf.N.push_back(ffv.shape_value_component(i, q, 1));
          lf.JxW.push_back(ffv.JxW(q));
          lf.xz.emplace_back(ffv.quadrature_point(q)[0], ffv.quadrature_point(q)[2]);
        }
        lf.diameter = cell->face(f)->diameter();
        lf.cell     = cell->active_cell_index();
        lf.q0       = n_q;
        n_q += fq.size();
        for (const auto i : lf.dofs)
        {
          const Point<3> c(setup.control_point[0], setup.control_point[1], setup.control_point[2]);
          if (support[i].distance(c) < best)
          {
            best        = support[i].distance(c);
            control_dof = i;
          }
        }
        faces.push_back(std::move(lf));
      }
  kappa.assign(n_q, 0.0);

  DynamicSparsityPattern dsp(dof.n_dofs());
  DoFTools::make_sparsity_pattern(dof, dsp);
  const IndexSet all = complete_index_set(dof.n_dofs());
  K_full.reinit(all, all, dsp, MPI_COMM_SELF);
  K_c.reinit(all, all, dsp, MPI_COMM_SELF);
  K_t.reinit(all, all, dsp, MPI_COMM_SELF);
  u.reinit(dof.n_dofs());
}

// Hooke's law sigma = lambda tr(eps) I + 2 mu eps (as elasticity.cpp); K_full without and K_c
// with the (homogeneous) constraints.
void CohesiveModel::Impl::assemble_bulk(double E, double nu)
{
  K_full = 0;
  K_c    = 0;
  const double           lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
  const QGaussSimplex<3> quad(setup.degree + 1);
  FEValues<3>            fev(mapping, *fe, quad, update_gradients | update_JxW_values);
  const unsigned int     nd = fe->n_dofs_per_cell();
  FullMatrix<double>     cm(nd, nd);
  std::vector<types::global_dof_index> dofs(nd);
  std::vector<SymmetricTensor<2, 3>>   eps(nd);
  const FEValuesExtractors::Vector     disp(0);
  for (const auto& cell : dof.active_cell_iterators())
  {
    fev.reinit(cell);
    cm = 0;
    for (unsigned int q = 0; q < quad.size(); ++q)
    {
      for (unsigned int i = 0; i < nd; ++i)
        eps[i] = fev[disp].symmetric_gradient(i, q);
      const double w = fev.JxW(q);
      for (unsigned int i = 0; i < nd; ++i)
        for (unsigned int j = 0; j <= i; ++j)
          cm(i, j) += (lambda * trace(eps[i]) * trace(eps[j]) + 2 * mu * (eps[i] * eps[j])) * w;
    }
    for (unsigned int i = 0; i < nd; ++i)
      for (unsigned int j = i + 1; j < nd; ++j)
        cm(i, j) = cm(j, i);
    cell->get_dof_indices(dofs);
    K_full.add(dofs, cm);
    constraints.distribute_local_to_global(cm, dofs, K_c);
  }
  K_full.compress(VectorOperation::add);
  K_c.compress(VectorOperation::add);
}

void CohesiveModel::Impl::cohesive_terms(const Vector<double>& v, Vector<double>& fc,
                                         TrilinosWrappers::SparseMatrix* K, bool secant) const
{
  fc.reinit(v.size());
  if (K)
    K->copy_from(K_c);
  FullMatrix<double> km;
  Vector<double>     fl;
  for (const auto& lf : faces)
  {
    const std::size_t n = lf.dofs.size();
    km.reinit(n, n);
    fl.reinit(n);
    for (std::size_t q = 0; q < lf.JxW.size(); ++q)
    {
      const double* N  = &lf.N[q * n];
      double        uy = 0;
      for (std::size_t i = 0; i < n; ++i)
        uy += N[i] * v[lf.dofs[i]];
      const double k  = kappa[lf.q0 + q];
      const auto   st = law.traction(2 * uy, k);
      const double dt = secant ? law.secant(std::max(k, 2 * uy)) : st.dt;
      for (std::size_t i = 0; i < n; ++i)
      {
        fl(i) += st.t * N[i] * lf.JxW[q];
        for (std::size_t j = 0; j < n; ++j)
          km(i, j) += 2 * dt * N[i] * N[j] * lf.JxW[q];
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      fc[lf.dofs[i]] += fl(i);
    if (K)
      constraints.distribute_local_to_global(km, lf.dofs, *K);
  }
  if (K)
    K->compress(VectorOperation::add);
}

void CohesiveModel::Impl::build_amg(const TrilinosWrappers::SparseMatrix& A)
{
  // six rigid-body modes about the centroid (as elasticity.cpp)
  const std::size_t   n = dof.n_dofs();
  std::vector<double> modes(6 * n, 0.0);
  Point<3>            centre;
  for (const auto& p : support)
    centre += p / double(n);
  std::vector<unsigned int> comp(n, 0);
  std::vector<types::global_dof_index> dofs(fe->n_dofs_per_cell());
  for (const auto& cell : dof.active_cell_iterators())
  {
    cell->get_dof_indices(dofs);
    for (unsigned int i = 0; i < dofs.size(); ++i)
      comp[dofs[i]] = fe->system_to_component_index(i).first;
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    const unsigned int c = comp[k];
    const Tensor<1, 3> x = support[k] - centre;
    const double rz[3] = {-x[1], x[0], 0.0}, rx[3] = {0.0, -x[2], x[1]}, ry[3] = {x[2], 0.0, -x[0]};
    modes[c * n + k]     = 1.0;
    modes[3 * n + k]     = rz[c];
    modes[4 * n + k]     = rx[c];
    modes[5 * n + k]     = ry[c];
  }
  TrilinosWrappers::PreconditionAMG::AdditionalData data;
  data.elliptic              = true;
  data.higher_order_elements = setup.degree > 1;
  data.smoother_sweeps       = 2;
  data.aggregation_threshold = 0.02;
  Teuchos::ParameterList              plist;
  std::unique_ptr<Epetra_MultiVector> dcm;
  data.set_parameters(plist, dcm, A);
  plist.set("null space: type", "pre-computed");
  plist.set("null space: dimension", 6);
  plist.set("null space: vectors", modes.data());
  amg = std::make_unique<TrilinosWrappers::PreconditionAMG>();
  amg->initialize(A, plist);
}

std::vector<LigamentPoint> CohesiveModel::ligament_state() const
{
  const Impl&                d = *impl_;
  std::vector<LigamentPoint> out;
  out.reserve(d.n_q);
  for (const auto& lf : d.faces)
  {
    const std::size_t n = lf.dofs.size();
    for (std::size_t q = 0; q < lf.JxW.size(); ++q)
    {
      double uy = 0;
      for (std::size_t i = 0; i < n; ++i)
        uy += lf.N[q * n + i] * d.u[lf.dofs[i]];
      LigamentPoint p;
      p.x       = lf.xz[q][0];
      p.z       = lf.xz[q][1];
      p.area    = lf.JxW[q];
      p.opening = 2 * uy;
      p.kappa   = d.kappa[lf.q0 + q];
      p.damage  = d.ready ? d.law.damage(p.kappa) : 0.0;
      out.push_back(p);
    }
  }
  return out;
}

double CohesiveModel::ligament_area() const
{
  double a = 0;
  for (const auto& lf : impl_->faces)
    for (const double w : lf.JxW)
      a += w;
  return a;
}

void CohesiveModel::write_vtu(const std::string& path) const
{
  const Impl& d = *impl_;
  DataOut<3>  out;
  out.attach_dof_handler(d.dof);
  const std::vector<std::string> names(3, "displacement_m");
  const std::vector<DataComponentInterpretation::DataComponentInterpretation> interp(
      3, DataComponentInterpretation::component_is_part_of_vector);
  out.add_data_vector(d.u, names, DataOut<3>::type_dof_data, interp);
  Vector<double> dmg(d.tria.n_active_cells());
  for (const auto& lf : d.faces)
  {
    double s = 0;
    for (std::size_t q = 0; q < lf.JxW.size(); ++q)
      s += d.law.damage(d.kappa[lf.q0 + q]);
    dmg[lf.cell] = std::max(dmg[lf.cell], s / lf.JxW.size());
  }
  out.add_data_vector(dmg, "ligament_damage", DataOut<3>::type_cell_data);
  out.build_patches(d.mapping, d.setup.degree);
  write_file_atomic(path, [&](std::ostream& os) { out.write_vtu(os); });
}

CohesiveResult CohesiveModel::run(double E, double nu, const CohesiveLaw& law,
                                  const CohesiveControl& ctl,
                                  const std::function<void(const CohesiveStep&)>& on_step)
{
  Impl& d = *impl_;
  if (!(E > 0) || !(nu > -1 && nu < 0.5))
    throw InputError("cohesive: E = " + num(E) + " Pa, nu = " + num(nu) +
                     " (valid: E > 0, -1 < nu < 0.5)");
  if (!(law.sigma_t > 0) || !(law.G_c > 0))
    throw InputError("cohesive: sigma_t = " + num(law.sigma_t) + " Pa, G_c = " + num(law.G_c) +
                     " J/m^2 (valid: both > 0)");
  if (law.kind == CohesiveLawKind::bilinear && !(law.delta0_ratio > 0 && law.delta0_ratio < 0.5))
    throw InputError("cohesive: delta0_ratio = " + num(law.delta0_ratio) + " (valid: (0, 0.5))");
  const auto t_start = std::chrono::steady_clock::now();
  d.law              = law;
  d.ready            = true;
  d.kappa.assign(d.n_q, 0.0);
  d.u = 0;
  d.assemble_bulk(E, nu);

  CohesiveResult res;
  res.n_dofs           = d.dof.n_dofs();
  res.n_cells          = d.tria.n_active_cells();
  res.n_ligament_faces = d.faces.size();
  res.l_cz             = E / (1 - nu * nu) * law.G_c / (law.sigma_t * law.sigma_t);
  for (const auto& lf : d.faces)
    res.h_ligament_max = std::max(res.h_ligament_max, lf.diameter);
  res.min_elements_per_zone = std::numeric_limits<double>::max();
  const double dc           = law.delta_c();
  const double s            = d.setup.load_sign;

  // e_s: the load pattern; g = K_full e_s on the free rows (response to a unit Delta)
  Vector<double> es(d.dof.n_dofs()), g(d.dof.n_dofs());
  for (const auto i : d.load_dofs)
    es[i] = s;
  d.K_full.vmult(g, es);
  d.constraints.set_zero(g);

  Vector<double> fc, r, Ku, du, du2, rhs;
  int            total_cg = 0;
  double         force_scale = 0; // largest reaction so far (floor of the Newton tolerance)
  const auto     residual = [&](const Vector<double>& v, TrilinosWrappers::SparseMatrix* K,
                            bool secant, double& reaction, double& ref)
  {
    d.cohesive_terms(v, fc, K, secant);
    Ku.reinit(v.size());
    d.K_full.vmult(Ku, v);
    r = Ku;
    r += fc;
    reaction = 0;
    for (const auto i : d.load_dofs)
      reaction += s * r[i];
    ref = std::max({std::abs(reaction), fc.l2_norm(), 1e-3 * force_scale});
    d.constraints.set_zero(r);
  };
  // CG with the stored AMG; rebuilt when it gets slow; false if it does not converge
  const auto linear_solve = [&](const TrilinosWrappers::SparseMatrix& A, Vector<double>& x,
                                const Vector<double>& b) -> bool
  {
    x.reinit(b.size());
    if (b.l2_norm() == 0)
      return true;
    for (int attempt = 0; attempt < 2; ++attempt)
    {
      if (!d.amg)
        d.build_amg(A);
      SolverControl         sc(4000, ctl.cg_tol * b.l2_norm(), false, false);
      SolverCG<Vector<double>> cg(sc);
      try
      {
        x = 0;
        cg.solve(A, x, b, *d.amg);
        total_cg += sc.last_step();
        if (sc.last_step() > ctl.rebuild_cg_iterations)
          d.amg.reset();
        return true;
      }
      catch (const std::exception&)
      {
        total_cg += sc.last_step();
        d.amg.reset(); // retry once with a fresh hierarchy of this matrix
      }
    }
    return false;
  };

  // One Newton solve to a target (Delta in displacement mode, the control opening otherwise).
  double     Delta = 0;
  const auto newton = [&](bool by_opening, double target, int& iters) -> bool
  {
    if (!by_opening)
    {
      for (const auto i : d.load_dofs)
        d.u[i] += s * (target - Delta);
      Delta = target;
    }
    double reaction = 0, ref = 0;
    for (iters = 0; iters <= ctl.max_newton; ++iters)
    {
      bool secant = false;
      residual(d.u, &d.K_t, secant, reaction, ref);
      const double c_err = by_opening ? target - d.opening_at(d.u, d.control_dof) : 0.0;
      if (!std::isfinite(r.l2_norm()))
        return false;
      if (r.l2_norm() <= ctl.newton_tol * std::max(ref, 1e-300) &&
          std::abs(c_err) <= 1e-9 * dc)
        return true;
      if (iters == ctl.max_newton)
        return false;
      rhs = r;
      rhs *= -1.0;
      if (!linear_solve(d.K_t, du, rhs))
      {
        residual(d.u, &d.K_t, true, reaction, ref); // fall back to the secant tangent
        if (!linear_solve(d.K_t, du, rhs))
          return false;
      }
      d.constraints.set_zero(du);
      if (by_opening)
      {
        rhs = g;
        rhs *= -1.0;
        if (!linear_solve(d.K_t, du2, rhs))
          return false;
        d.constraints.set_zero(du2);
        const double cII = 2 * du2[d.control_dof];
        if (std::abs(cII) < 1e-300)
          return false;
        const double dD = (c_err - 2 * du[d.control_dof]) / cII;
        du.add(dD, du2);
        for (const auto i : d.load_dofs)
          du[i] += s * dD;
        Delta += dD;
      }
      d.u += du;
    }
    return false;
  };

  // ---- step 1: the response to a unit Delta with the initial stiffness K0 (a linear problem),
  // scaled so that the largest ligament opening is delta_0 (bilinear: still linear, exact) or
  // 0.1 delta_0 (exponential: nonlinear from the start), then equilibrated by Newton.
  {
    Vector<double> zero(d.dof.n_dofs()), x;
    d.cohesive_terms(zero, fc, &d.K_t, false);
    rhs = g;
    rhs *= -1.0;
    if (!linear_solve(d.K_t, x, rhs))
      throw std::runtime_error("cohesive: the linear elastic solve failed");
    d.constraints.set_zero(x);
    x += es;
    d.u            = x;
    double max_open = 0;
    for (const auto& p : ligament_state())
      max_open = std::max(max_open, p.opening);
    if (!(max_open > 0))
      throw std::runtime_error("cohesive: the load does not open the ligament");
    const double frac  = law.kind == CohesiveLawKind::bilinear ? 1.0 : 0.1;
    const double onset = frac * law.delta_0() / max_open;
    d.u *= onset;
    Delta = onset;
  }
  int it0 = 0;
  if (!newton(false, Delta, it0))
    throw std::runtime_error("cohesive: no equilibrium at the first load step");
  const double onset = Delta;

  // ---- the load history
  Vector<double> u_prev;
  double         W = 0, P_prev = 0, Delta_prev = 0, c_prev = 0;
  double         inc      = 0; // control increment (opening mode) or Delta increment
  const double   d_target = ctl.step_over_dc * dc;
  int            step = 0, cuts_total = 0;
  const auto     commit = [&](int iters, int cuts, int cg_its)
  {
    double reaction = 0, ref = 0;
    residual(d.u, nullptr, false, reaction, ref);
    // history update and the energies of this state
    double U_coh = 0, D = 0, A_cr = 0, A_pz = 0, h_pz = 0;
    for (const auto& lf : d.faces)
    {
      const std::size_t n = lf.dofs.size();
      bool              in_zone = false;
      for (std::size_t q = 0; q < lf.JxW.size(); ++q)
      {
        double uy = 0;
        for (std::size_t i = 0; i < n; ++i)
          uy += lf.N[q * n + i] * d.u[lf.dofs[i]];
        double& k = d.kappa[lf.q0 + q];
        k         = std::max(k, 2 * uy);
        U_coh += 0.5 * law.recoverable(2 * uy, k) * lf.JxW[q];
        D += 0.5 * law.dissipation(k) * lf.JxW[q];
        if (k >= dc)
          A_cr += lf.JxW[q];
        else if (law.damage(k) > 0)
        {
          A_pz += lf.JxW[q];
          in_zone = true;
        }
      }
      if (in_zone)
        h_pz = std::max(h_pz, lf.diameter);
    }
    const double U = 0.5 * (d.u * Ku);
    W += 0.5 * (reaction + P_prev) * (Delta - Delta_prev);
    CohesiveStep st;
    st.step              = step;
    st.displacement      = d.setup.displacement_factor * Delta;
    st.P                 = d.setup.force_factor * reaction;
    st.control_opening   = d.opening_at(d.u, d.control_dof);
    for (const auto& lf : d.faces)
      for (const auto i : lf.dofs)
        st.max_opening = std::max(st.max_opening, 2 * d.u[i]);
    const double ef      = d.setup.energy_factor;
    st.W_ext             = ef * W;
    st.U_elastic         = ef * U;
    st.U_cohesive        = ef * U_coh;
    st.D_dissipated      = ef * D;
    st.balance_error     = W > 0 ? std::abs(W - U - U_coh - D) / W : 0.0;
    st.cracked_area      = d.setup.area_factor * A_cr;
    st.process_zone_area = d.setup.area_factor * A_pz;
    st.newton_iterations = iters;
    st.cg_iterations     = cg_its;
    st.cuts              = cuts;
    st.h_zone_max        = h_pz;
    if (h_pz > 0)
      res.min_elements_per_zone = std::min(res.min_elements_per_zone, res.l_cz / h_pz);
    res.steps.push_back(st);
    if (st.P > res.P_max)
    {
      res.P_max                = st.P;
      res.displacement_at_peak = st.displacement;
      res.peak_step            = step;
    }
    P_prev      = reaction;
    Delta_prev  = Delta;
    force_scale = std::max(force_scale, std::abs(reaction));
    if (on_step)
      on_step(st);
    ++step;
  };
  commit(it0, 0, total_cg);
  c_prev = d.opening_at(d.u, d.control_dof);
  inc    = ctl.mode == CohesiveControl::Mode::opening ? d_target : 0.5 * onset;

  while (true)
  {
    const auto& last = res.steps.back();
    if (step > ctl.max_steps)
    {
      res.flags.push_back("max_steps reached (" + std::to_string(ctl.max_steps) + ")");
      res.completed = true;
      break;
    }
    if (res.peak_step >= 0 && last.P < res.P_max * (1 - 1e-3))
      res.peak_passed = true;
    if (res.peak_passed &&
        (last.P < ctl.stop_fraction * res.P_max ||
         (ctl.stop_after_peak > 0 && last.P < (1 - ctl.stop_after_peak) * res.P_max)))
    {
      res.completed = true;
      break;
    }
    if (last.control_opening > ctl.max_opening_over_dc * dc)
    {
      res.completed = true;
      break;
    }
    if (last.cracked_area >= 0.999999 * d.setup.area_factor * ligament_area())
    {
      res.flags.push_back("ligament fully cracked");
      res.completed = true;
      break;
    }
    u_prev                 = d.u;
    const double Delta_old = Delta;
    int          cuts = 0, iters = 0;
    const int    cg0 = total_cg;
    bool         ok  = false;
    while (cuts <= ctl.max_cuts)
    {
      ok = ctl.mode == CohesiveControl::Mode::opening ? newton(true, c_prev + inc, iters)
                                                      : newton(false, Delta_old + inc, iters);
      if (ok)
        break;
      d.u   = u_prev;
      Delta = Delta_old;
      d.amg.reset();
      inc *= 0.5;
      ++cuts;
    }
    if (!ok)
    {
      std::ostringstream os;
      os << "Newton failed at step " << step << " after " << ctl.max_cuts
         << " step halvings (control "
         << (ctl.mode == CohesiveControl::Mode::opening ? "opening" : "displacement")
         << ", last increment " << num(inc * 2) << " m, load-line displacement "
         << num(d.setup.displacement_factor * Delta_old) << " m, P "
         << num(res.steps.back().P) << " N)";
      if (ctl.mode == CohesiveControl::Mode::displacement && res.peak_step >= 0)
        os << "; snap-back suspected: use control.mode = opening";
      res.failure = os.str();
      break;
    }
    cuts_total += cuts;
    commit(iters, cuts, total_cg - cg0);
    // step size: aim at d_target of control opening per step
    const double c_now = d.opening_at(d.u, d.control_dof);
    if (ctl.mode == CohesiveControl::Mode::opening)
      inc = std::min(d_target, inc * (cuts ? 1.0 : 1.5));
    else
    {
      const double dc_meas = c_now - c_prev;
      const double factor  = dc_meas > 0 ? d_target / dc_meas : 2.0;
      inc *= std::clamp(factor, 0.5, cuts ? 1.0 : 2.0);
    }
    c_prev = c_now;
  }
  if (cuts_total > 0)
    res.flags.push_back(std::to_string(cuts_total) + " step halvings (Newton did not converge)");
  if (res.min_elements_per_zone < ctl.min_elements_per_zone)
    res.flags.push_back("cohesive zone under-resolved: l_cz/h = " +
                        num(res.min_elements_per_zone) + " < " + num(ctl.min_elements_per_zone) +
                        " faces (l_cz = " + num(res.l_cz) + " m)");
  if (res.min_elements_per_zone == std::numeric_limits<double>::max())
    res.min_elements_per_zone = 0;
  // a load dip that the curve later climbs out of is not a peak: the maximum must lie before
  // the last step
  if (!res.steps.empty() && res.peak_step == res.steps.back().step)
    res.peak_passed = false;
  if (!res.peak_passed)
    res.flags.push_back("peak not passed (P_max is the last step's load)");
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}
} // namespace ccnbd::fem
