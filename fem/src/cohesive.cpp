// Cohesive-crack model on the reduced symmetric model (cohesive.hpp; docs/cohesive.md).
// Bulk: linear elasticity, K_full assembled once; the ligament faces (tag 11) carry the cohesive
// traction t(delta), delta = 2 u_y, as a nonlinear boundary term:
//   r(u) = K_full u + f_c(u),  f_c,i = int_lig t(2 u_y) N_i dA,  K_t = K + int_lig 2 t'(delta) N_i N_j dA
// with u = load_sign * Delta on the load patch (Dirichlet) and the symmetry planes fixed.
// Everything is serial (MPI_COMM_SELF): several ranks would each run the same model.
#include "ccnbd/fem/cohesive_impl.hpp"

namespace ccnbd::fem
{
using namespace dealii;
using cohesive_detail::LigamentFace;
namespace tag = ccnbd::meshes;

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
  // a coarse level of <= 150 rows instead of deal.II's 2000: the KLU solves of the coarse level
  // took a third of the run (perf, coarse P2 C-8); 15 % less CPU for 6 % more CG iterations
  plist.set("coarse: max size", 150);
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
  const Impl&    d = *impl_;
  Vector<double> dmg(d.tria.n_active_cells());
  for (const auto& lf : d.faces)
  {
    double s = 0;
    for (std::size_t q = 0; q < lf.JxW.size(); ++q)
      s += d.law.damage(d.kappa[lf.q0 + q]);
    dmg[lf.cell] = std::max(dmg[lf.cell], s / lf.JxW.size());
  }
  write_displacement_vtu(d.dof, d.mapping, d.setup.degree, d.u, path, [&](DataOut<3>& out)
                         { out.add_data_vector(dmg, "ligament_damage", DataOut<3>::type_cell_data); });
}
} // namespace ccnbd::fem
