// Y*(alpha) and Y*_min of a CCNBD specimen under the STCA (ystar.hpp). Eq. 1 of the paper
// (ISRM 1995): K_IC = P_max/(B sqrt(D)) Y*_min, so Y* = K B sqrt(D)/P.
#include "ccnbd/fem/ystar.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/lsq.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"
#include "ccnbd/meshes/mesh_info.hpp"
#include "ystar_internal.hpp"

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

} // namespace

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
  // least squares y = c0 + c1 t + c2 t^2, t = x - x_m (QR, core/lsq.hpp)
  std::vector<double> xs, ys;
  for (std::size_t k = lo; k < hi; ++k)
    xs.push_back(x[idx[k]]), ys.push_back(y[idx[k]]);
  const auto c = polyfit_qr(xs, ys, 2, f.alpha_m);
  if (c.size() < 3)
    return f;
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

namespace
{
/// What every crack length of one sweep shares: the specimen, the material and load (Eq. 1 and
/// the Hertz strip), the mesh request, the rings and the solver. Built once by the sweep.
struct Sweep
{
  const Specimen&          s;
  const ParameterSet&      fp;
  std::string              workdir, vtu_path;
  meshes::ChevronGeometry  g;
  Material                 mat;
  double                   P = 0, E_prime = 0, b_load = 0;
  meshes::CcnbdMeshRequest req_base;
  int                      nref  = 0;
  double                   h_eff = 0, r_max = 0, scale = 0;
  std::vector<Ring>        rings;
  SolverOptions            so;
  bool                     morph = false;
  std::string              compliance;

  Sweep(const Specimen& sp, const ParameterSet& params, std::string work, std::string vtu)
      : s(sp), fp(params), workdir(std::move(work)), vtu_path(std::move(vtu)),
        g(meshes::ChevronGeometry::of(sp)),
        mat{params.real("material.E"), params.real("material.nu")}
  {
  }

  AlphaPoint solve_at(double alpha, const std::string& name, bool write_vtu, bool local) const;
  /// Y* of an energy release rate G (Eq. 1 with K = sqrt(E' G)): B sqrt(D) sqrt(E' G) / P.
  double ystar_of(double G) const { return scale * std::sqrt(E_prime * std::max(G, 0.0)); }

private:
  meshes::MeshInfo mesh_at(AlphaPoint& pt, const std::string& name, bool local) const;
  void             flag_failures(AlphaPoint& pt, const FrontResult& res, double L, bool converged) const;
  void compliance_by_morph(AlphaPoint& pt, ElasticModel& model, const Load& load,
                           const meshes::MeshInfo& info, const FrontResult& res,
                           const FrontOptions& fo) const;
  void morph_check(AlphaPoint& pt, ElasticModel& model, const Load& load, const FrontResult& res,
                   const FrontOptions& fo, double alpha) const;
  MorphResult morph_solve(AlphaPoint& pt, ElasticModel& model, const Load& load, const MorphSpec& spec,
                    const std::string& which) const;
};

// Step 1 of a crack length: its straight-front mesh (rank 0 writes it, the others read its
// sidecar once it is there; `local`: this rank alone).
meshes::MeshInfo Sweep::mesh_at(AlphaPoint& pt, const std::string& name, bool local) const
{
  auto req         = req_base;
  req.crack_length = pt.a;
  req.msh_path     = (std::filesystem::path(workdir) / (name + ".msh")).string();
  const auto       t0 = std::chrono::steady_clock::now();
  meshes::MeshInfo info;
  if (local || model_rank() == 0)
    info = meshes::generate_ccnbd_mesh(req);
  if (!local)
  {
    model_barrier();
    if (model_rank() != 0)
      info = meshes::read_mesh_info(meshes::sidecar_path(req.msh_path));
  }
  pt.t_mesh = seconds_since(t0);
  return info;
}

// Where the method fails: flags, never silent (docs/fem-ystar.md "Flags").
void Sweep::flag_failures(AlphaPoint& pt, const FrontResult& res, double L, bool converged) const
{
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
  if (!converged)
    pt.flags.push_back("solver_not_converged");
  for (const auto& f : pt.flags)
    log::warning("ystar " + s.name + " alpha = " + std::to_string(pt.alpha) + ": " + f);
}

// Compliance on one mesh family: G = -dPi/dA = (P^2/2) dC/dA by the same mesh morphed by
// +-delta along the crack, every front node advancing, the ends along the saw-cut edge (the
// second route of ccnbd front ystar, issue 26; Parks 1974, deLorenzi 1982).
void Sweep::compliance_by_morph(AlphaPoint& pt, ElasticModel& model, const Load& load,
                                const meshes::MeshInfo& info, const FrontResult& res,
                                const FrontOptions& fo) const
{
  const auto& geo  = g;
  auto        spec = front_morph_spec(info, res, fo, fp.real("ystar.compliance_delta") * h_eff,
                                      [&geo](const Vec3& X) { return boundary_tangent(geo, X); });
  spec.central     = fp.text("ystar.compliance_difference") == "central";
  const auto mr    = morph_solve(pt, model, load, spec, "a compliance morph solve");
  pt.G_compliance  = mr.G;
  pt.Y_compliance  = ystar_of(mr.G);
}

// The solves of one morphed mesh (ystar_morph.cpp), on the point's clock; a flag naming `which`
// when one did not converge.
MorphResult Sweep::morph_solve(AlphaPoint& pt, ElasticModel& model, const Load& load,
                         const MorphSpec& spec, const std::string& which) const
{
  const auto mr = morph_energy_release(model, mat, load, so, spec);
  pt.t_morph += mr.t_total;
  if (!mr.converged)
    pt.flags.push_back("solver_not_converged: " + which);
  return mr;
}

// The same-topology virtual crack extension (ystar_morph.cpp): the check of int J ds.
void Sweep::morph_check(AlphaPoint& pt, ElasticModel& model, const Load& load,
                        const FrontResult& res, const FrontOptions& fo, double alpha) const
{
  MorphSpec ms;
  ms.front      = fo.points;
  ms.ring       = rings.back();
  ms.delta      = fp.real("ystar.morph_delta") * h_eff;
  ms.half_space = fo.half_space;
  const auto& geo = g;
  if (fo.edge_tangent) // the same extension as the domain integral's at the saw-cut edge
    ms.edge_tangent = [&geo](const Vec3& X) { return boundary_tangent(geo, X); };
  const bool ends = fp.integer("ystar.morph_ends") == 1;
  double     cJw = 0, cw = 0;
  for (const auto& f : res.points)
  {
    ms.weights.push_back(ends || !f.end_point ? 1.0 : 0.0);
    cJw += ms.weights.back() * f.J.back() * f.weight;
    cw += ms.weights.back() * f.weight;
  }
  pt.G_morph_ref = cJw / cw;
  const auto mr  = morph_solve(pt, model, load, ms, "a morphed solve");
  pt.G_morph     = mr.G;
  pt.Y_morph     = ystar_of(mr.G);
  log::info("ystar " + s.name + " alpha = " + std::to_string(alpha) + ": morph check G = " +
            std::to_string(mr.G) + " J/m^2 vs the domain integral with the same q " +
            std::to_string(pt.G_morph_ref) + " J/m^2 (" +
            std::to_string(100 * (mr.G / pt.G_morph_ref - 1)) + " %; G_avg " +
            std::to_string(pt.G_avg) + "), " + std::to_string(mr.n_moved) + " vertices moved");
}

// One crack length: mesh, solve under the Hertz strip, domain integrals along the front, the
// three Y* of the front (energy-averaged, mid-thickness, mean K), flags, then the compliance
// morph (or the VTU of the minimum, or the morph check).
AlphaPoint Sweep::solve_at(double alpha, const std::string& name, bool write_vtu, bool local) const
{
  AlphaPoint pt;
  pt.alpha                     = alpha;
  pt.a                         = alpha * s.R;
  pt.b                         = g.ligament_width(pt.a);
  const auto             t0    = std::chrono::steady_clock::now();
  const meshes::MeshInfo info  = mesh_at(pt, name, local);
  ElasticModel           model(info.msh_path, int(fp.integer("fem.degree")), nref, local);
  Load                   load;
  load.profile    = Load::Profile::hertz;
  load.force      = P * load_fraction(info.model);
  load.half_width = b_load;
  const auto&  st = model.solve(mat, load, so);
  FrontOptions fo;
  const double L    = info.model == meshes::Model::eighth ? 0.5 * pt.b : pt.b;
  fo.points         = resample_polyline(info.fronts.at(0), front_point_count(L, h_eff));
  fo.rings          = rings;
  fo.half_space     = info.model != meshes::Model::full;
  fo.ring_tolerance = fp.real("rings.tolerance");
  if (fp.integer("rings.edge_slide") == 1)
    fo.edge_tangent = saw_cut_edge_tangent(g);
  const auto res       = domain_integrals(model, mat, fo);
  pt.front             = res.points;
  const std::size_t k0 = rings.size() >= 3 ? 1 : 0;
  for (std::size_t k = k0; k < rings.size(); ++k)
    pt.int_J += res.integrated_J[k] / double(rings.size() - k0);
  pt.G_avg    = pt.int_J / res.length;
  pt.Y_energy = ystar_of(pt.G_avg);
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
  flag_failures(pt, res, L, st.converged);
  if (!write_vtu && compliance == "morph")
    compliance_by_morph(pt, model, load, info, res, fo);
  if (write_vtu)
    model.write_vtu(vtu_path);
  else if (morph)
    morph_check(pt, model, load, res, fo, alpha);
  pt.t_total = seconds_since(t0);
  return pt;
}

// The earlier compliance definition (ystar.compliance = polyfit): G = 2 dU_model/dA_model
// (Irwin-Kies, at fixed load) from a least-squares polynomial U(A) through the whole curve:
// each crack length has its own mesh, and the mesh noise of U is of the order of
// U(a + da) - U(a), so differences of neighbours are useless.
void compliance_by_polyfit(YstarResult& out, const Sweep& sw, meshes::Model model)
{
  const std::size_t   n = out.curve.size();
  std::vector<double> A(n), U(n);
  double              am = 0, as = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    A[i] = model_crack_area(sw.g, model, out.curve[i].a);
    U[i] = out.curve[i].U_model;
    am += A[i] / n;
  }
  for (std::size_t i = 0; i < n; ++i)
    as = std::max(as, std::abs(A[i] - am));
  const int  deg = int(std::min<std::size_t>(4, n - 2));
  const auto c   = polyfit_qr(A, U, deg, am, as); // QR, core/lsq.hpp
  for (std::size_t i = 0; i < n; ++i)
  {
    const double t  = (A[i] - am) / as;
    double       dU = 0;
    for (int r = 1; r <= deg; ++r)
      dU += r * c[r] * std::pow(t, r - 1) / as;
    out.curve[i].Y_compliance = sw.ystar_of(2 * dU);
  }
}

// Y*_min of each definition: the fitted minimum of its curve (fit_minimum).
void fit_minima(YstarResult& out)
{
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
      log::warning("ystar " + out.specimen.name + ": the " + m.definition +
                   " minimum is at the edge of the sampled alpha range (not a fitted minimum)");
}
} // namespace

// Y*(alpha) under the STCA and its minimum (docs/fem-ystar.md): the sweep's shared set-up, the
// alpha range, the crack lengths (shared out over MPI ranks or each distributed), the
// compliance by polyfit where chosen, the fitted minima, and the VTU at alpha_m.
YstarResult compute_ystar(const Specimen&     s,
                          const ParameterSet& fp,
                          const ParameterSet& mp,
                          const std::string&  workdir,
                          const std::string&  vtu_path)
{
  const auto  t_all = std::chrono::steady_clock::now();
  YstarResult out;
  out.specimen = s;
  Sweep sw(s, fp, workdir, vtu_path);
  out.P = fp.real("load.P") > 0 ? fp.real("load.P") : s.Pmax;
  if (!(out.P > 0))
    throw InputError("ystar: load.P = 0 and specimen " + s.name + " has no P_max");
  out.contact = hertz_line_contact(
      out.P, s.R, s.B, sw.mat.E, sw.mat.nu, fp.real("platen.E"), fp.real("platen.nu"));
  out.E_prime          = sw.mat.plane_strain_modulus();
  out.nu               = sw.mat.nu;
  sw.P                 = out.P;
  sw.E_prime           = out.E_prime;
  sw.b_load            = out.contact.half_width * fp.real("load.patch_scale");
  out.patch_half_width = sw.b_load;
  const int    n_alpha = int(fp.integer("ystar.n_alpha"));
  const double margin  = fp.real("ystar.margin");
  if (n_alpha < 12)
    log::warning("ystar: n_alpha = " + std::to_string(n_alpha) + " < 12 (not a calibration)");
  std::filesystem::create_directories(workdir);

  sw.req_base                 = meshes::mesh_request(mp, sw.g);
  sw.req_base.crack           = meshes::CrackKind::straight;
  sw.req_base.load_half_width = sw.b_load;
  sw.nref                     = int(fp.integer("fem.refinements"));
  sw.h_eff                    = sw.req_base.h_front / std::pow(2.0, sw.nref);
  sw.rings = default_rings(fp.real("rings.size_over_h") * sw.h_eff, int(fp.integer("rings.n")));
  sw.r_max = sw.rings.back().r_out;
  sw.scale = s.B * std::sqrt(s.D()) / out.P;
  sw.so    = ystar_solver_options(fp);
  sw.morph               = fp.integer("ystar.morph_check") == 1;
  sw.compliance          = fp.text("ystar.compliance");
  out.compliance_mode    = sw.compliance;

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
  const int         n_ranks = model_size(), rank = model_rank();
  const std::string mode    = fp.text("ystar.mpi_mode");
  const bool        serial  = mode == "serial"; // an ensemble member: this rank alone
  const bool        split   = !serial && n_ranks > 1 &&
                       (mode == "alphas" || (mode == "auto" && n_alpha >= n_ranks));
  out.alpha_parallel        = split;
  log::Progress progress("ystar " + s.name, split ? (n_alpha - rank + n_ranks - 1) / n_ranks : n_alpha);
  int                     done = 0;
  std::vector<AlphaPoint> mine;
  for (int i = 0; i < n_alpha; ++i)
  {
    if (split && i % n_ranks != rank)
      continue;
    const double       alpha = n_alpha == 1 ? lo : lo + (hi - lo) * i / (n_alpha - 1.0);
    std::ostringstream name;
    name << s.name << "_alpha_" << std::fixed << std::setprecision(4) << alpha;
    const AlphaPoint pt = sw.solve_at(alpha, name.str(), false, split || serial);
    progress.update(++done);
    log::info("ystar " + s.name + ": alpha = " + std::to_string(alpha) +
              ", Y*_G = " + std::to_string(pt.Y_energy) + ", " + std::to_string(pt.n_dofs) +
              " DoFs");
    (split ? mine : out.curve).push_back(pt);
  }
  if (split) // every rank gets the whole curve, in alpha order
    out.curve = allgather_curve(mine);
  progress.finish();
  if (sw.compliance == "polyfit" && out.curve.size() >= 4)
    compliance_by_polyfit(out, sw, meshes::model_from_string(mp.text("mesh.model")));
  fit_minima(out);
  if (!vtu_path.empty())
  {
    const auto t_vtu = std::chrono::steady_clock::now();
    sw.solve_at(out.minima[0].alpha_m, s.name + "_alpha_m", true, serial);
    out.t_vtu = seconds_since(t_vtu);
  }
  out.vtu_path        = vtu_path;
  out.parameters_text = fp.to_string() + "\n" + mp.to_string();
  out.wall_s          = seconds_since(t_all);
  return out;
}

} // namespace ccnbd::fem
