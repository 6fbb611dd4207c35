// Y*(alpha) and Y*_min of a CCNBD specimen under the STCA (ystar.hpp). Eq. 1 of the paper
// (ISRM 1995): K_IC = P_max/(B sqrt(D)) Y*_min, so Y* = K B sqrt(D)/P.
#include "ccnbd/fem/ystar.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"
#include "ccnbd/meshes/mesh_info.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace ccnbd::fem
{
namespace
{
double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Fraction of the platen force P that acts on the model's load patches (sum of |F_x|).
double load_fraction(meshes::Model m)
{
  switch (m)
  {
  case meshes::Model::eighth:
    return 0.25; // x >= 0: one platen; y >= 0, z >= 0: a quarter
  case meshes::Model::quarter:
    return 0.5;
  case meshes::Model::half:
    return 1.0; // both platens, half of each
  case meshes::Model::full:
    return 2.0;
  }
  return 0.25;
}

/// Crack area of the model in the plane y = 0 behind x = a (ligament part only; the notch does
/// not change with a): eighth z >= 0, x >= 0; quarter x >= 0; half/full both sides.
double model_crack_area(const meshes::ChevronGeometry& g, meshes::Model m, double a)
{
  const double one_side = g.ligament_area(a);
  switch (m)
  {
  case meshes::Model::eighth:
    return 0.5 * one_side;
  case meshes::Model::quarter:
    return one_side;
  default:
    return 2 * one_side;
  }
}

/// Every rank's string, in rank order, on every rank.
std::vector<std::string> allgather(const std::string& mine)
{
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

// One solved crack length as JSON (doubles round-trip exactly through nlohmann's dump), to
// gather the curve of an alpha-parallel run.
nlohmann::json point_to_json(const AlphaPoint& p)
{
  nlohmann::json j = {{"n", {p.alpha, p.a, p.b, p.Y_energy, p.Y_mid, p.Y_meanK, p.Y_compliance,
                             p.G_avg, p.U_model, p.int_J, p.ring_spread, p.t_mesh, p.t_read,
                             p.t_setup, p.t_assemble, p.t_precondition, p.t_solve, p.t_integrals,
                             p.t_total}},
                      {"i", {p.n_dofs, p.n_cells, std::size_t(p.iterations), std::size_t(p.converged),
                             std::size_t(p.amg_nodal)}},
                      {"flags", p.flags}};
  for (const auto& f : p.front)
    j["front"].push_back({{"x", f.x},
                          {"n", {f.s, f.weight, f.J_avg, f.K_I_avg, f.K_J, f.ring_spread}},
                          {"J", f.J},
                          {"K", f.K_I},
                          {"b",
                           {f.end_point, f.on_free_surface, f.rings_disagree, f.reaches_load_patch,
                            f.reaches_kerf}}});
  return j;
}

AlphaPoint point_from_json(const nlohmann::json& j)
{
  AlphaPoint  p;
  const auto& n = j.at("n");
  double* d[] = {&p.alpha, &p.a, &p.b, &p.Y_energy, &p.Y_mid, &p.Y_meanK, &p.Y_compliance,
                 &p.G_avg, &p.U_model, &p.int_J, &p.ring_spread, &p.t_mesh, &p.t_read,
                 &p.t_setup, &p.t_assemble, &p.t_precondition, &p.t_solve, &p.t_integrals,
                 &p.t_total};
  for (std::size_t k = 0; k < std::size(d); ++k)
    *d[k] = n.at(k).get<double>();
  const auto& i = j.at("i");
  p.n_dofs      = i.at(0).get<std::size_t>();
  p.n_cells     = i.at(1).get<std::size_t>();
  p.iterations  = int(i.at(2).get<std::size_t>());
  p.converged   = i.at(3).get<std::size_t>() != 0;
  p.amg_nodal   = i.at(4).get<std::size_t>() != 0;
  p.flags       = j.at("flags").get<std::vector<std::string>>();
  if (j.contains("front"))
    for (const auto& f : j.at("front"))
    {
      FrontPointResult r;
      r.x                  = f.at("x").get<Vec3>();
      const auto& v        = f.at("n");
      r.s                  = v.at(0).get<double>();
      r.weight             = v.at(1).get<double>();
      r.J_avg              = v.at(2).get<double>();
      r.K_I_avg            = v.at(3).get<double>();
      r.K_J                = v.at(4).get<double>();
      r.ring_spread        = v.at(5).get<double>();
      r.J                  = f.at("J").get<std::vector<double>>();
      r.K_I                = f.at("K").get<std::vector<double>>();
      const auto& b        = f.at("b");
      r.end_point          = b.at(0).get<bool>();
      r.on_free_surface    = b.at(1).get<bool>();
      r.rings_disagree     = b.at(2).get<bool>();
      r.reaches_load_patch = b.at(3).get<bool>();
      r.reaches_kerf       = b.at(4).get<bool>();
      p.front.push_back(r);
    }
  return p;
}
} // namespace

ParameterSet ystar_parameters()
{
  ParameterSet p("Y*(alpha) by FEM under the straight-through crack assumption (fem/)");
  p.declare_real("material.E",
                 3.66e9,
                 Range::positive(),
                 "Pa",
                 "Young's modulus of the rock (Dazhou sandstone, paper Sect. 4.1); Y* does not "
                 "depend on it except through the Hertz contact width");
  p.declare_real("material.nu",
                 0.28,
                 Range::open(-1, 0.5),
                 "1",
                 "Poisson's ratio (paper Sect. 4.1); K = sqrt(E' J), E' = E/(1 - nu^2)");
  p.declare_real("platen.E",
                 0,
                 Range{0, 1e308, true, true},
                 "Pa",
                 "platen modulus for the Hertz contact; 0 = rigid platen");
  p.declare_real("platen.nu", 0.3, Range::open(-1, 0.5), "1", "platen Poisson's ratio");
  p.declare_real(
      "load.P",
      0,
      Range{0, 1e308, true, true},
      "N",
      "diametral load; 0 = the specimen's P_max (sets the Hertz width; Y* is per unit P)");
  p.declare_real("load.patch_scale",
                 1.0,
                 Range{0, 10, false, true},
                 "1",
                 "multiplies the Hertz contact half-width (sensitivity studies: 0.5, 2)");
  p.declare_integer("ystar.n_alpha",
                    14,
                    Range::closed(1, 200),
                    "number of crack lengths (>= 12 for a calibration, >= 3 for a fitted minimum)");
  p.declare_real("ystar.alpha_min",
                 0,
                 Range{0, 1, true, false},
                 "1",
                 "first alpha of the sweep; 0 = alpha0 + margin (alpha1 - alpha0)");
  p.declare_real("ystar.alpha_max",
                 0,
                 Range{0, 1, true, false},
                 "1",
                 "last alpha of the sweep; 0 = alpha1 - margin (alpha1 - alpha0)");
  p.declare_real("ystar.margin",
                 0.06,
                 Range{0, 0.3, true, false},
                 "1",
                 "fraction of (alpha1 - alpha0) left out at each end of the alpha range");
  p.declare_integer("fem.degree", 2, Range::closed(1, 2), "element degree (P2 default)");
  p.declare_integer(
      "fem.refinements", 0, Range::closed(0, 2), "global refinements of each gmsh mesh");
  p.declare_real(
      "fem.rel_tol",
      1e-8,
      Range{1e-14, 1e-4, true, true},
      "1",
      "CG stop: ||r|| <= rel_tol ||b|| (1e-8 and 1e-10 give the same Y* to 8 digits; 1e-6 moves it by "
      "7e-7; docs/fem-ystar.md)");
  p.declare_integer("fem.max_iterations",
                    4000,
                    Range::closed(1, 100000),
                    "CG iteration limit (a run that hits it is flagged solver_not_converged)");
  p.declare_integer("fem.amg_sweeps",
                    2,
                    Range::closed(1, 10),
                    "Chebyshev smoother sweeps per ML level");
  p.declare_real("fem.amg_threshold",
                 0.02,
                 Range{0, 1, true, false},
                 "1",
                 "ML aggregation drop threshold");
  p.declare_integer("fem.amg_nodal",
                    1,
                    Range::closed(0, 1),
                    "1: ML aggregates the 3 DoFs of a node together (PDE equations = 3); 0: by DoF");
  p.declare_real("fem.amg_damping",
                 0,
                 Range{0, 2, true, true},
                 "1",
                 "ML prolongator smoothing factor: 0 = plain aggregation (setup 4x cheaper, 1.6x "
                 "more CG iterations, net faster; docs/fem-ystar.md), 4/3 = ML's smoothed "
                 "aggregation");
  p.declare_integer(
      "fem.amg_coarse_size", 2000, Range::closed(6, 100000), "ML direct coarse solve below this size");
  p.declare_text("ystar.mpi_mode",
                 "auto",
                 {"auto", "alphas", "solve"},
                 "under mpirun: alphas = each rank solves whole crack lengths (the curve equals the "
                 "1-rank one exactly), solve = every solve is distributed over the ranks, auto = "
                 "alphas when n_alpha >= ranks");
  p.declare_integer("rings.n", 4, Range::closed(1, 8), "number of q-function rings");
  p.declare_real("rings.size_over_h",
                 1.0,
                 Range{0.2, 10, true, true},
                 "1",
                 "ring k: r_out = (k + 1) c, r_in = r_out/3 with c = size_over_h * h_front");
  p.declare_real("rings.tolerance",
                 0.02,
                 Range{0, 1, false, true},
                 "1",
                 "relative spread of J over the rings (ring 1 excluded) that is flagged");
  return p;
}

ParameterSet ystar_mesh_parameters()
{
  const ParameterSet base = meshes::ccnbd_mesh_parameters();
  ParameterSet       p(base.title());
  for (const auto& e : base.entries())
  {
    double      v   = e.number;
    std::string doc = e.doc;
    if (e.name == "mesh.h_front" || e.name == "mesh.h_global")
    {
      v = e.name == "mesh.h_front" ? 0.5e-3 : 8e-3;
      doc += " (Y* default: level 0 of the C-8 mesh study, within 0.3 % of the finest level; "
             "docs/fem-ystar.md)";
    }
    switch (e.kind)
    {
    case ParameterSet::Kind::real:
      p.declare_real(e.name, v, e.range, e.unit, doc);
      break;
    case ParameterSet::Kind::integer:
      p.declare_integer(e.name, long(v), e.range, doc);
      break;
    case ParameterSet::Kind::text:
      p.declare_text(e.name, e.text, e.choices, doc);
      break;
    }
  }
  return p;
}

FittedMinimum fit_minimum(const std::vector<double>& x,
                          const std::vector<double>& y,
                          const std::string&         definition)
{
  FittedMinimum f;
  f.definition = definition;
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (y[i] > 0)
      idx.push_back(i);
  if (idx.empty())
    return f;
  std::size_t im = 0;
  for (std::size_t k = 1; k < idx.size(); ++k)
    if (y[idx[k]] < y[idx[im]])
      im = k;
  f.alpha_m = x[idx[im]];
  f.ymin    = y[idx[im]];
  if (idx.size() < 3)
    return f;
  const std::size_t lo = im >= 2 ? std::min(im - 2, idx.size() >= 5 ? idx.size() - 5 : 0) : 0;
  const std::size_t hi = std::min(idx.size(), lo + 5);
  // least squares y = c0 + c1 t + c2 t^2, t = x - x_m (normal equations, 3x3)
  double S[5] = {0, 0, 0, 0, 0}, T[3] = {0, 0, 0};
  for (std::size_t k = lo; k < hi; ++k)
  {
    const double t = x[idx[k]] - f.alpha_m, v = y[idx[k]];
    double       p = 1;
    for (int e = 0; e < 5; ++e, p *= t)
    {
      S[e] += p;
      if (e < 3)
        T[e] += p * v;
    }
  }
  const double M[3][3] = {{S[0], S[1], S[2]}, {S[1], S[2], S[3]}, {S[2], S[3], S[4]}};
  const auto   det3    = [](const double A[3][3])
  {
    return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
           A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
           A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  };
  const double D = det3(M);
  if (std::abs(D) < 1e-300)
    return f;
  double c[3];
  for (int j = 0; j < 3; ++j)
  {
    double A[3][3];
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q)
        A[r][q] = q == j ? T[r] : M[r][q];
    c[j] = det3(A) / D;
  }
  if (!(c[2] > 0))
    return f;
  const double tv = -c[1] / (2 * c[2]);
  const double x0 = x[idx[lo]] - f.alpha_m, x1 = x[idx[hi - 1]] - f.alpha_m;
  if (tv < x0 || tv > x1)
    return f;
  f.alpha_m += tv;
  f.ymin     = c[0] + c[1] * tv + c[2] * tv * tv;
  f.interior = im > 0 && im + 1 < idx.size();
  return f;
}

YstarResult compute_ystar(const Specimen&     s,
                          const ParameterSet& fp,
                          const ParameterSet& mp,
                          const std::string&  workdir,
                          const std::string&  vtu_path)
{
  const auto  t_all = std::chrono::steady_clock::now();
  YstarResult out;
  out.specimen     = s;
  const auto     g = meshes::ChevronGeometry::from_notch(s.R, s.B, s.a0(), s.a1());
  const Material mat{fp.real("material.E"), fp.real("material.nu")};
  out.P = fp.real("load.P") > 0 ? fp.real("load.P") : s.Pmax;
  if (!(out.P > 0))
    throw InputError("ystar: load.P = 0 and specimen " + s.name + " has no P_max");
  out.contact =
      hertz_line_contact(out.P, s.R, s.B, mat.E, mat.nu, fp.real("platen.E"), fp.real("platen.nu"));
  out.E_prime          = mat.plane_strain_modulus();
  out.nu               = mat.nu;
  const double b_load  = out.contact.half_width * fp.real("load.patch_scale");
  out.patch_half_width = b_load;
  const int    n_alpha = int(fp.integer("ystar.n_alpha"));
  const double margin  = fp.real("ystar.margin");
  if (n_alpha < 12)
    log::warning("ystar: n_alpha = " + std::to_string(n_alpha) + " < 12 (not a calibration)");
  std::filesystem::create_directories(workdir);

  auto req_base            = meshes::mesh_request(mp, g);
  req_base.crack           = meshes::CrackKind::straight;
  req_base.load_half_width = b_load;
  const int    nref        = int(fp.integer("fem.refinements"));
  const double h_eff       = req_base.h_front / std::pow(2.0, nref);
  const auto   rings =
      default_rings(fp.real("rings.size_over_h") * h_eff, int(fp.integer("rings.n")));
  const double  r_max = rings.back().r_out;
  const double  scale = s.B * std::sqrt(s.D()) / out.P;
  SolverOptions so;
  so.rel_tol        = fp.real("fem.rel_tol");
  so.max_iterations = int(fp.integer("fem.max_iterations"));
  so.amg_sweeps      = int(fp.integer("fem.amg_sweeps"));
  so.amg_threshold   = fp.real("fem.amg_threshold");
  so.amg_nodal       = fp.integer("fem.amg_nodal") == 1;
  so.amg_damping     = fp.real("fem.amg_damping");
  so.amg_coarse_size = int(fp.integer("fem.amg_coarse_size"));

  // local = true: this rank alone meshes and solves (alpha-parallel runs)
  const auto solve_at = [&](double alpha, const std::string& name, bool write_vtu, bool local)
  {
    AlphaPoint pt;
    pt.alpha         = alpha;
    pt.a             = alpha * s.R;
    pt.b             = g.ligament_width(pt.a);
    auto req         = req_base;
    req.crack_length = pt.a;
    req.msh_path     = (std::filesystem::path(workdir) / (name + ".msh")).string();
    auto t0          = std::chrono::steady_clock::now();
    // rank 0 writes the mesh, the others read its sidecar once it is there
    meshes::MeshInfo info;
    if (local || mpi_rank() == 0)
      info = meshes::generate_ccnbd_mesh(req);
    if (!local)
    {
      MPI_Barrier(MPI_COMM_WORLD);
      if (mpi_rank() != 0)
        info = meshes::read_mesh_info(meshes::sidecar_path(req.msh_path));
    }
    pt.t_mesh = seconds_since(t0);
    ElasticModel model(info.msh_path, int(fp.integer("fem.degree")), nref, local);
    Load         load;
    load.profile    = Load::Profile::hertz;
    load.force      = out.P * load_fraction(info.model);
    load.half_width = b_load;
    const auto&  st = model.solve(mat, load, so);
    FrontOptions fo;
    const double L       = info.model == meshes::Model::eighth ? 0.5 * pt.b : pt.b;
    fo.points            = resample_polyline(info.fronts.at(0), front_point_count(L, h_eff));
    fo.rings             = rings;
    fo.half_space        = info.model != meshes::Model::full;
    fo.ring_tolerance    = fp.real("rings.tolerance");
    const auto res       = domain_integrals(model, mat, fo);
    pt.front             = res.points;
    const std::size_t k0 = rings.size() >= 3 ? 1 : 0;
    for (std::size_t k = k0; k < rings.size(); ++k)
      pt.int_J += res.integrated_J[k] / double(rings.size() - k0);
    pt.G_avg    = pt.int_J / res.length;
    pt.Y_energy = scale * std::sqrt(out.E_prime * std::max(pt.G_avg, 0.0));
    // mid-thickness: the front point nearest z = 0
    std::size_t imid = 0;
    double      wsum = 0, ksum = 0;
    for (std::size_t i = 0; i < res.points.size(); ++i)
    {
      if (std::abs(res.points[i].x[2]) < std::abs(res.points[imid].x[2]))
        imid = i;
      wsum += res.points[i].weight;
      ksum += res.points[i].weight * res.points[i].K_I_avg;
      if (!res.points[i].end_point)
        pt.ring_spread = std::max(pt.ring_spread, res.points[i].ring_spread);
    }
    pt.Y_mid      = scale * res.points[imid].K_J;
    pt.Y_meanK    = scale * ksum / wsum;
    pt.U_model    = model.strain_energy();
    pt.n_dofs     = st.n_dofs;
    pt.n_cells    = st.n_cells;
    pt.iterations = st.iterations;
    pt.converged  = st.converged;
    pt.t_read = st.t_read, pt.t_setup = st.t_setup, pt.t_assemble = st.t_assemble;
    pt.t_precondition = st.t_precondition, pt.t_solve = st.t_solve;
    pt.t_integrals = res.t_integrals;
    pt.amg_nodal   = st.amg_nodal;
    // where the method fails: flags, never silent
    if (L < r_max)
      pt.flags.push_back("front_too_short: front length " + std::to_string(L * 1e3) +
                         " mm < outer ring radius " + std::to_string(r_max * 1e3) + " mm");
    if (0.5 * (s.B - pt.b) < r_max)
      pt.flags.push_back("near_alpha1: the front end is within one ring radius of the faces");
    if (res.any_reaches_load_patch)
      pt.flags.push_back("domain_reaches_load_patch");
    if (res.any_reaches_kerf)
      pt.flags.push_back("domain_reaches_notch_walls");
    if (res.any_rings_disagree)
      pt.flags.push_back("rings_disagree: spread " + std::to_string(100 * pt.ring_spread) + " %");
    if (!st.converged)
      pt.flags.push_back("solver_not_converged");
    for (const auto& f : pt.flags)
      log::warning("ystar " + s.name + " alpha = " + std::to_string(alpha) + ": " + f);
    if (write_vtu)
      model.write_vtu(vtu_path);
    pt.t_total = seconds_since(t0);
    return pt;
  };

  const double lo = fp.real("ystar.alpha_min") > 0 ? fp.real("ystar.alpha_min")
                                                   : s.alpha0 + margin * (s.alpha1 - s.alpha0);
  const double hi = fp.real("ystar.alpha_max") > 0 ? fp.real("ystar.alpha_max")
                                                   : s.alpha1 - margin * (s.alpha1 - s.alpha0);
  if (!(lo > s.alpha0 && hi < s.alpha1 && lo <= hi))
    throw InputError("ystar: alpha range [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "] must lie inside (alpha0, alpha1) = (" + std::to_string(s.alpha0) + ", " +
                     std::to_string(s.alpha1) + ") of specimen " + s.name);
  // MPI: "alphas" gives each rank whole crack lengths (rank r solves i = r, r + n, ...; every
  // solve is the 1-rank solve, so the curve equals the serial one exactly); "solve" distributes
  // each solve over all ranks. "auto" = alphas when there are at least as many crack lengths as
  // ranks.
  const int         n_ranks = mpi_size(), rank = mpi_rank();
  const std::string mode    = fp.text("ystar.mpi_mode");
  const bool        split   = n_ranks > 1 && (mode == "alphas" || (mode == "auto" && n_alpha >= n_ranks));
  out.alpha_parallel        = split;
  log::Progress progress("ystar " + s.name, split ? (n_alpha - rank + n_ranks - 1) / n_ranks : n_alpha);
  int           done = 0;
  std::vector<std::string> mine;
  for (int i = 0; i < n_alpha; ++i)
  {
    if (split && i % n_ranks != rank)
      continue;
    const double       alpha = n_alpha == 1 ? lo : lo + (hi - lo) * i / (n_alpha - 1.0);
    std::ostringstream name;
    name << s.name << "_alpha_" << std::fixed << std::setprecision(4) << alpha;
    const AlphaPoint pt = solve_at(alpha, name.str(), false, split);
    progress.update(++done);
    log::info("ystar " + s.name + ": alpha = " + std::to_string(alpha) +
              ", Y*_G = " + std::to_string(pt.Y_energy) + ", " + std::to_string(pt.n_dofs) +
              " DoFs");
    if (split)
      mine.push_back(point_to_json(pt).dump());
    else
      out.curve.push_back(pt);
  }
  if (split) // every rank gets the whole curve, in alpha order
  {
    std::string packed = nlohmann::json(mine).dump();
    for (const auto& part : allgather(packed))
      for (const auto& sp : nlohmann::json::parse(part))
        out.curve.push_back(point_from_json(nlohmann::json::parse(sp.get<std::string>())));
    std::sort(out.curve.begin(),
              out.curve.end(),
              [](const AlphaPoint& a, const AlphaPoint& b) { return a.alpha < b.alpha; });
  }
  progress.finish();
  // compliance check: G = 2 dU_model/dA_model (Irwin-Kies, at fixed load) from a least-squares
  // polynomial U(A) through the whole curve: each crack length has its own mesh, and the mesh
  // noise of U is of the order of U(a + da) - U(a), so differences of neighbours are useless.
  const auto model = meshes::model_from_string(mp.text("mesh.model"));
  if (out.curve.size() >= 4)
  {
    const std::size_t   n = out.curve.size();
    std::vector<double> A(n), U(n);
    double              am = 0, as = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      A[i] = model_crack_area(g, model, out.curve[i].a);
      U[i] = out.curve[i].U_model;
      am += A[i] / n;
    }
    for (std::size_t i = 0; i < n; ++i)
      as = std::max(as, std::abs(A[i] - am));
    const int                        deg = int(std::min<std::size_t>(4, n - 2));
    std::vector<std::vector<double>> M(deg + 1, std::vector<double>(deg + 2, 0.0));
    for (std::size_t i = 0; i < n; ++i)
    {
      const double t = (A[i] - am) / as;
      for (int r = 0; r <= deg; ++r)
      {
        for (int c = 0; c <= deg; ++c)
          M[r][c] += std::pow(t, r + c);
        M[r][deg + 1] += std::pow(t, r) * U[i];
      }
    }
    for (int c = 0; c <= deg; ++c) // Gaussian elimination with partial pivoting
    {
      int piv = c;
      for (int r = c + 1; r <= deg; ++r)
        if (std::abs(M[r][c]) > std::abs(M[piv][c]))
          piv = r;
      std::swap(M[c], M[piv]);
      for (int r = 0; r <= deg; ++r)
        if (r != c)
        {
          const double f = M[r][c] / M[c][c];
          for (int k = c; k <= deg + 1; ++k)
            M[r][k] -= f * M[c][k];
        }
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const double t  = (A[i] - am) / as;
      double       dU = 0;
      for (int r = 1; r <= deg; ++r)
        dU += r * (M[r][deg + 1] / M[r][r]) * std::pow(t, r - 1) / as;
      out.curve[i].Y_compliance = scale * std::sqrt(out.E_prime * std::max(2 * dU, 0.0));
    }
  }
  std::vector<double> al, ye, ym, yk, yc, ac;
  for (const auto& p : out.curve)
  {
    al.push_back(p.alpha);
    ye.push_back(p.Y_energy);
    ym.push_back(p.Y_mid);
    yk.push_back(p.Y_meanK);
    if (p.Y_compliance > 0)
    {
      ac.push_back(p.alpha);
      yc.push_back(p.Y_compliance);
    }
  }
  out.minima = {fit_minimum(al, ye, "energy"),
                fit_minimum(al, ym, "mid"),
                fit_minimum(al, yk, "meanK"),
                fit_minimum(ac, yc, "compliance")};
  for (const auto& m : out.minima)
    if (!m.interior)
      log::warning("ystar " + s.name + ": the " + m.definition +
                   " minimum is at the edge of the sampled alpha range (not a fitted minimum)");
  if (!vtu_path.empty())
  {
    const auto t_vtu = std::chrono::steady_clock::now();
    solve_at(out.minima[0].alpha_m, s.name + "_alpha_m", true, false);
    out.t_vtu = seconds_since(t_vtu);
  }
  out.vtu_path        = vtu_path;
  out.parameters_text = fp.to_string() + "\n" + mp.to_string();
  out.wall_s          = seconds_since(t_all);
  return out;
}

nlohmann::json to_json(const YstarResult& r)
{
  nlohmann::json j;
  j["specimen"]    = r.specimen.name;
  j["assumption"]  = "straight-through crack (STCA), 1/8 model, plane-strain E' along the front";
  j["P_N"]         = r.P;
  j["E_prime_Pa"]  = r.E_prime;
  j["load_model"]  = {{"type", "Hertz line contact pressure p0 sqrt(1 - (y/b)^2)"},
                      {"hertz_half_width_m", r.contact.half_width},
                      {"half_width_used_m", r.patch_half_width},
                      {"half_angle_deg", r.contact.half_angle_rad * 180 / M_PI},
                      {"peak_pressure_Pa", r.contact.peak_pressure_Pa}};
  j["definitions"] = {
      {"energy", "Y* = B sqrt(D)/P sqrt(E' G_avg), G_avg = int J ds / L (STCA calibrations)"},
      {"mid", "Y* = B sqrt(D)/P K(z = 0) from J (mid-thickness)"},
      {"meanK", "Y* = B sqrt(D)/P mean over the front of K_I (interaction integral)"},
      {"compliance",
       "Y* = B sqrt(D)/P sqrt(E' G), G = 2 dU_model/dA_model (polynomial fit of U(A))"}};
  for (const auto& m : r.minima)
    j["minima"][m.definition] = {{"ymin", m.ymin}, {"alpha_m", m.alpha_m}, {"fitted", m.interior}};
  j["ymin"]       = r.minima.at(0).ymin;
  j["alpha_m"]    = r.minima.at(0).alpha_m;
  j["definition"] = "energy";
  if (r.specimen.ymin.count("wang2013"))
  {
    const double w = r.specimen.ymin.at("wang2013");
    j["wang2013"]  = {{"ymin", w}, {"difference_percent", 100 * (r.minima.at(0).ymin / w - 1)}};
  }
  for (const auto& p : r.curve)
  {
    nlohmann::json c = {
        {"alpha", p.alpha},
        {"a_m", p.a},
        {"b_m", p.b},
        {"Y_energy", p.Y_energy},
        {"Y_mid", p.Y_mid},
        {"Y_meanK", p.Y_meanK},
        {"Y_compliance", p.Y_compliance > 0 ? nlohmann::json(p.Y_compliance) : nlohmann::json()},
        {"G_avg_J_per_m2", p.G_avg},
        {"U_model_J", p.U_model},
        {"int_J_J_per_m", p.int_J},
        {"ring_spread", p.ring_spread},
        {"dofs", p.n_dofs},
        {"cells", p.n_cells},
        {"iterations", p.iterations},
        {"converged", p.converged},
        {"flags", p.flags}};
    c["timing"] = {{"mesh_s", p.t_mesh},
                   {"read_s", p.t_read},
                   {"dof_setup_s", p.t_setup},
                   {"assembly_s", p.t_assemble},
                   {"amg_setup_s", p.t_precondition},
                   {"cg_solve_s", p.t_solve},
                   {"integrals_s", p.t_integrals},
                   {"total_s", p.t_total}};
    c["amg_nodal"] = p.amg_nodal;
    j["curve"].push_back(c);
  }
  // time split summed over the solves of the curve (the extra solve at alpha_m for the VTU
  // is counted separately); wall_s is the whole call
  const char*    keys[] = {"mesh_s",
                           "read_s",
                           "dof_setup_s",
                           "assembly_s",
                           "amg_setup_s",
                           "cg_solve_s",
                           "integrals_s",
                           "curve_solves_s"};
  double         sum[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& p : r.curve)
  {
    const double v[] = {p.t_mesh,
                        p.t_read,
                        p.t_setup,
                        p.t_assemble,
                        p.t_precondition,
                        p.t_solve,
                        p.t_integrals,
                        p.t_total};
    for (int k = 0; k < 8; ++k)
      sum[k] += v[k];
  }
  nlohmann::json tot;
  for (int k = 0; k < 8; ++k)
    tot[keys[k]] = sum[k];
  tot["n_solves"]           = r.curve.size();
  tot["vtu_solve_s"]        = r.t_vtu;
  tot["wall_s"]             = r.wall_s;
  j["timing"]               = tot;
  j["wall_s"]    = r.wall_s;
  j["mpi_ranks"] = mpi_size();
  j["mpi_mode"]  = r.alpha_parallel ? "alphas" : "solve";
  j["nu"]        = r.E_prime > 0 ? r.nu : 0.0;
  if (!r.vtu_path.empty())
    j["vtu"] = r.vtu_path;
  return j;
}

std::string front_csv(const YstarResult& r)
{
  std::ostringstream os;
  os.precision(10);
  os << "alpha,point,x_m,z_m,s_m,J_J_per_m2,K_J_Pa_sqrt_m,K_I_Pa_sqrt_m,Ystar_local,"
        "ring_spread,end_point,on_free_surface,rings_disagree\n";
  const double scale = r.specimen.B * std::sqrt(r.specimen.D()) / r.P;
  for (const auto& p : r.curve)
    for (std::size_t i = 0; i < p.front.size(); ++i)
    {
      const auto& f = p.front[i];
      os << p.alpha << "," << i << "," << f.x[0] << "," << f.x[2] << "," << f.s << "," << f.J_avg
         << "," << f.K_J << "," << f.K_I_avg << "," << scale * f.K_J << "," << f.ring_spread << ","
         << f.end_point << "," << f.on_free_surface << "," << f.rings_disagree << "\n";
    }
  return os.str();
}
} // namespace ccnbd::fem
