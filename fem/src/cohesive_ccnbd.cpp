// The cohesive model of the CCNBD test (cohesive_ccnbd.hpp): parameters, the notch-only 1/8
// mesh, the run, crack fronts, the inverse problem G_c(P_max) and the output tables.
#include "ccnbd/fem/cohesive_ccnbd.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/fem/contact.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace ccnbd::fem
{
ParameterSet cohesive_parameters()
{
  ParameterSet p("cohesive-crack model of the CCNBD test (fem/, docs/cohesive.md)");
  p.declare_real("material.E", 3.66e9, Range::positive(), "Pa",
                 "Young's modulus (data/reference-kic.csv dem_E_ucs: paper Sect. 4.1; the CLI "
                 "reads it from there unless set)");
  p.declare_real("material.nu", 0.28, Range::open(-1, 0.5), "1",
                 "Poisson's ratio (data/reference-kic.csv dem_nu_ucs: paper Sect. 4.1)");
  p.declare_text("cohesive.law", "bilinear", {"bilinear", "exponential"},
                 "traction-separation law (bilinear: Hillerborg linear softening)");
  p.declare_real("cohesive.sigma_t", 4.0e6, Range::positive(), "Pa",
                 "tensile strength. ASSUMED: the paper gives no macroscopic tensile strength of "
                 "Dazhou sandstone (Table 2's 20.5 MPa is the DEM bond strength); 4 MPa is a "
                 "typical Brazilian strength of a fine sandstone. K_IC,CZM depends on it");
  p.declare_real("cohesive.G_c", 90.0, Range::positive(), "J/m^2",
                 "fracture energy of the forward run (the inverse problem finds it from P_max); "
                 "90 J/m^2 ~ K^2/E' with K = 0.6 MPa m^0.5");
  p.declare_real("cohesive.delta0_ratio", 0.01, Range::open(0, 0.5), "1",
                 "bilinear: opening at peak traction / critical opening (elastic penalty "
                 "K0 = sigma_t/delta_0)");
  p.declare_integer("fem.degree", 2, Range::closed(1, 2), "element degree (P2 default)");
  p.declare_integer("fem.face_quadrature", 3, Range::closed(1, 6),
                    "QGaussSimplex<2>(n) on the ligament faces");
  p.declare_real("platen.E", 0, Range{0, 1e308, true, true}, "Pa",
                 "platen modulus for the Hertz width of the load patch; 0 = rigid");
  p.declare_real("platen.nu", 0.3, Range::open(-1, 0.5), "1", "platen Poisson's ratio");
  p.declare_real("load.patch_scale", 1.0, Range{0, 10, false, true}, "1",
                 "multiplies the Hertz half-width (at the specimen's P_max) of the load patch");
  p.declare_text("control.mode", "displacement", {"displacement", "opening"},
                 "displacement: platen displacement; opening: the opening at the chevron tip "
                 "(indirect displacement control, for snap-back)");
  p.declare_real("control.step_over_dc", 0.04, Range::open(0, 1), "1",
                 "first increment of the tip opening (opening control), or with step_tol = 0 "
                 "the fixed target increment of the tip opening per step, in units of delta_c");
  p.declare_real("control.step_tol", 0, Range{0, 0.1, true, true}, "1",
                 "adaptive steps: target error of the linear extrapolation of P over one step, "
                 "relative to P (bounds the sampling error of P_max by ~step_tol/4); 0 = fixed "
                 "steps of step_over_dc");
  p.declare_real("control.max_step_over_dc", 0.2, Range{0, 10, false, true}, "1",
                 "adaptive steps: largest increment of the tip opening per step / delta_c");
  p.declare_real("control.cg_forcing", 0, Range{0, 0.1, true, true}, "1",
                 "inexact Newton: CG relative tolerance max(cg_tol, min(cg_forcing, "
                 "||r||/ref)); 0 = always cg_tol");
  p.declare_integer("control.max_steps", 300, Range::closed(2, 100000), "step limit");
  p.declare_real("control.stop_fraction", 0.6, Range::closed(0, 1), "1",
                 "stop once P < stop_fraction * P_max after the peak");
  p.declare_real("control.peak_drop", 0.01, Range::open(0, 1), "1",
                 "the first peak is confirmed once P < (1 - peak_drop) * the largest load so far "
                 "(P_max is then frozen; a later rise above it stops the run, flagged)");
  p.declare_real("control.max_opening_over_dc", 30, Range::positive(), "1",
                 "stop once the tip opening exceeds this * delta_c");
  p.declare_text("control.predictor", "secant", {"secant", "none"},
                 "Newton's start in each step: secant extrapolation of the last converged "
                 "increment, or the last state (none)");
  p.declare_integer("control.max_newton", 30, Range::closed(1, 500), "Newton iterations per step");
  p.declare_real("control.newton_tol", 1e-8, Range::open(0, 1), "1",
                 "Newton: ||r_free|| <= tol * max(|reaction|, ||f_cohesive||)");
  p.declare_integer("control.max_cuts", 6, Range::closed(0, 30),
                    "step halvings before the scheme gives up (reported as a failure)");
  p.declare_real("control.cg_tol", 1e-10, Range::open(0, 1), "1", "CG relative tolerance");
  p.declare_real("control.min_elements_per_zone", 4, Range::positive(), "1",
                 "warn when l_cz / h is below this, h = (largest ligament face in the process zone) / "
                 "element degree (node spacing; docs/cohesive.md Sect. 8)");
  p.declare_real("inverse.rel_tol", 2e-3, Range::open(0, 1), "1",
                 "inverse problem: |P_max - P_target| <= rel_tol * P_target");
  p.declare_integer("inverse.max_evaluations", 12, Range::closed(2, 100), "forward runs at most");
  p.declare_real("inverse.stop_after_peak", 0.03, Range::open(0, 1), "1",
                 "forward runs of the inverse problem stop once P < (1 - this) P_max");
  p.declare_integer("front.n_bins", 12, Range::closed(2, 1000), "z bins of the crack front");
  return p;
}

namespace
{
CohesiveLaw law_from(const ParameterSet& cp, double G_c)
{
  CohesiveLaw l;
  l.kind = cp.text("cohesive.law") == "exponential" ? CohesiveLawKind::exponential
                                                    : CohesiveLawKind::bilinear;
  l.sigma_t      = cp.real("cohesive.sigma_t");
  l.G_c          = G_c > 0 ? G_c : cp.real("cohesive.G_c");
  l.delta0_ratio = cp.real("cohesive.delta0_ratio");
  return l;
}
} // namespace

CohesiveFront crack_front(const std::vector<LigamentPoint>& pts, double B, double R, double a0,
                          double a1, double delta_c, int n_bins)
{
  const auto    g = meshes::ChevronGeometry::from_notch(R, B, a0, a1);
  CohesiveFront f;
  const double  dz = 0.5 * B / n_bins;
  std::vector<double> xmax(n_bins, -1.0);
  for (const auto& p : pts)
    if (p.kappa >= delta_c)
    {
      const int k = std::clamp(int(p.z / dz), 0, n_bins - 1);
      xmax[k]     = std::max(xmax[k], p.x);
    }
  for (int k = 0; k < n_bins; ++k)
  {
    const double z    = (k + 0.5) * dz;
    const double edge = g.notch_half_length(z);
    const bool   cut  = xmax[k] > edge;
    f.xz.push_back({cut ? xmax[k] : edge, z});
    f.on_notch.push_back(!cut);
  }
  return f;
}

CcnbdCohesiveResult run_ccnbd_cohesive(const Specimen& s, const ParameterSet& cp,
                                       const ParameterSet& mp, const std::string& workdir,
                                       const std::string& vtu_path, double G_c,
                                       double stop_after_peak)
{
  CcnbdCohesiveResult out;
  out.specimen = s;
  out.E        = cp.real("material.E");
  out.nu       = cp.real("material.nu");
  out.law      = law_from(cp, G_c);
  const auto g = meshes::ChevronGeometry::of(s);
  if (!(s.Pmax > 0))
    throw InputError("cohesive: specimen " + s.name + " has no P_max (sets the load patch)");
  const auto hc = hertz_line_contact(s.Pmax, s.R, s.B, out.E, out.nu, cp.real("platen.E"),
                                     cp.real("platen.nu"));
  out.patch_half_width = hc.half_width * cp.real("load.patch_scale");

  std::filesystem::create_directories(workdir);
  auto req            = meshes::mesh_request(mp, g);
  req.crack           = meshes::CrackKind::notch;
  req.load_half_width = out.patch_half_width;
  req.msh_path        = (std::filesystem::path(workdir) / "notch.msh").string();
  if (req.model != meshes::Model::eighth)
    throw InputError("cohesive: mesh.model must be 'eighth' (the crack plane and the mid-thickness "
                     "plane are symmetry planes of the cohesive model)");
  const auto t0  = std::chrono::steady_clock::now();
  const auto info = meshes::generate_ccnbd_mesh(req);
  out.t_mesh     = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.mesh_path  = info.msh_path;
  out.notch_area = 4 * info.crack_area_exact;

  CohesiveSetup su;
  su.degree              = int(cp.integer("fem.degree"));
  su.face_quadrature     = int(cp.integer("fem.face_quadrature"));
  su.load_component      = 0;
  su.load_sign           = -1;
  su.force_factor        = 4; // the 1/8 model carries a quarter of the platen load
  su.displacement_factor = 2; // both platens move
  su.energy_factor       = 8;
  su.area_factor         = 4; // the model's crack plane is a quarter of the crack
  su.control_point       = {s.a0(), 0.0, 0.0};
  CohesiveModel model(info.msh_path, su);

  CohesiveControl c;
  c.mode = cp.text("control.mode") == "opening" ? CohesiveControl::Mode::opening
                                                : CohesiveControl::Mode::displacement;
  c.step_over_dc          = cp.real("control.step_over_dc");
  c.step_tol              = cp.real("control.step_tol");
  c.max_step_over_dc      = cp.real("control.max_step_over_dc");
  c.cg_forcing            = cp.real("control.cg_forcing");
  c.secant_predictor      = cp.text("control.predictor") == "secant";
  c.max_steps             = int(cp.integer("control.max_steps"));
  c.stop_fraction         = cp.real("control.stop_fraction");
  c.peak_drop             = cp.real("control.peak_drop");
  c.stop_after_peak       = stop_after_peak;
  c.max_opening_over_dc   = cp.real("control.max_opening_over_dc");
  c.max_newton            = int(cp.integer("control.max_newton"));
  c.newton_tol            = cp.real("control.newton_tol");
  c.max_cuts              = int(cp.integer("control.max_cuts"));
  c.cg_tol                = cp.real("control.cg_tol");
  c.min_elements_per_zone = cp.real("control.min_elements_per_zone");
  const int n_bins        = int(cp.integer("front.n_bins"));
  double    P_best        = -1;
  out.run = model.run(out.E, out.nu, out.law, c,
                      [&](const CohesiveStep& st)
                      {
                        auto pts = model.ligament_state();
                        auto f   = crack_front(pts, s.B, s.R, s.a0(), s.a1(), out.law.delta_c(),
                                             n_bins);
                        f.step   = st.step;
                        f.P      = st.P;
                        out.fronts.push_back(f);
                        if (st.P > P_best)
                        {
                          P_best           = st.P;
                          out.zone_at_peak = std::move(pts);
                        }
                        log::debug("cohesive: step " + std::to_string(st.step) + " P = " +
                                   std::to_string(st.P) + " N, Newton " +
                                   std::to_string(st.newton_iterations));
                      });
  out.zone = model.ligament_state();
  for (const auto& f : out.run.flags)
    log::warning("cohesive (" + s.name + "): " + f);
  if (!out.run.failure.empty())
    log::warning("cohesive (" + s.name + "): " + out.run.failure);
  if (!vtu_path.empty())
    model.write_vtu(vtu_path);
  out.parameters_text = cp.to_string() + "\n" + mp.to_string();
  return out;
}

// Secant iteration on y(x) = log P_max(exp x) - log P_target, x = log G_c. Start: G_0 from the
// parameters, G_1 = G_0 (P_target/P_0)^2 (LEFM: P ~ sqrt(G)).
GcInverse find_gc_for_pmax(const Specimen& s, double P_target, const ParameterSet& cp,
                           const ParameterSet& mp, const std::string& workdir)
{
  if (!(P_target > 0))
    throw InputError("cohesive: target P_max = " + std::to_string(P_target) + " N (valid: > 0)");
  GcInverse    inv;
  inv.P_target = P_target;
  const double tol = cp.real("inverse.rel_tol"), drop = cp.real("inverse.stop_after_peak");
  const int    n_max = int(cp.integer("inverse.max_evaluations"));
  const auto   eval  = [&](double G)
  {
    auto r = run_ccnbd_cohesive(s, cp, mp, workdir, "", G, drop);
    ++inv.evaluations;
    if (!r.run.peak_passed)
      throw std::runtime_error("cohesive inverse: the forward run at G_c = " + std::to_string(G) +
                               " J/m^2 did not pass the peak (" +
                               (r.run.failure.empty() ? "step limit" : r.run.failure) + ")");
    inv.history.push_back({G, r.run.P_max});
    log::info("cohesive inverse: G_c = " + std::to_string(G) + " J/m^2 -> P_max = " +
              std::to_string(r.run.P_max) + " N (target " + std::to_string(P_target) + ")");
    inv.last = std::move(r);
    return std::log(inv.last.run.P_max / P_target);
  };
  double x0 = std::log(cp.real("cohesive.G_c")), y0 = eval(std::exp(x0));
  double x1 = x0 - 2 * y0, y1 = std::abs(y0) <= tol ? y0 : eval(std::exp(x1));
  if (std::abs(y0) <= tol)
    x1 = x0;
  while (std::abs(y1) > tol && inv.evaluations < n_max)
  {
    double slope = (y1 - y0) / (x1 - x0);
    if (!(slope > 0.05) || !std::isfinite(slope))
      slope = 0.5; // P_max grows with G_c; fall back to the LEFM exponent
    const double x2 = x1 - std::clamp(y1 / slope, -1.0, 1.0);
    x0 = x1;
    y0 = y1;
    x1 = x2;
    y1 = eval(std::exp(x1));
  }
  inv.converged  = std::abs(y1) <= tol;
  inv.G_c        = std::exp(x1);
  inv.P_achieved = inv.last.run.P_max;
  inv.K_IC       = std::sqrt(inv.G_c * cp.real("material.E") /
                       (1 - cp.real("material.nu") * cp.real("material.nu")));
  return inv;
}

CohesiveKic cohesive_kic(const Specimen& s, const ParameterSet& cp, const ParameterSet& mp,
                         const std::string& workdir)
{
  CohesiveKic k;
  k.specimen = s.name;
  k.P_target = s.Pmax;
  k.sigma_t  = cp.real("cohesive.sigma_t");
  k.E        = cp.real("material.E");
  k.nu       = cp.real("material.nu");
  try
  {
    const auto inv = find_gc_for_pmax(s, s.Pmax, cp, mp, workdir);
    const auto& run = inv.last.run;
    k.G_c           = inv.G_c;
    k.K_IC          = inv.K_IC;
    k.P_max         = inv.P_achieved;
    k.converged     = inv.converged;
    k.evaluations   = inv.evaluations;
    k.l_cz          = run.l_cz;
    k.min_elements_per_zone = run.min_elements_per_zone;
    k.flags         = run.flags;
    if (!run.failure.empty())
      k.flags.push_back(run.failure);
    if (!inv.converged)
      k.flags.push_back("inverse problem not converged in " + std::to_string(inv.evaluations) +
                        " forward runs");
    for (const auto& f : inv.last.fronts)
      if (f.step == run.peak_step)
        k.front_at_peak = f;
  }
  catch (const InputError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    k.flags.push_back(e.what());
  }
  return k;
}

std::vector<std::array<double, 2>> gmethod_points(const CcnbdCohesiveResult& r)
{
  std::vector<std::array<double, 2>> pts;
  for (const auto& st : r.run.steps)
    if (r.run.peak_passed && st.step > r.run.peak_step && st.cracked_area > 0)
      pts.push_back({st.cracked_area, st.D_dissipated});
  return pts;
}

nlohmann::json to_json(const CcnbdCohesiveResult& r)
{
  using nlohmann::json;
  const auto& run = r.run;
  json        steps = json::array();
  for (const auto& s : run.steps)
    steps.push_back({{"step", s.step}, {"newton_iterations", s.newton_iterations},
                     {"cg_iterations", s.cg_iterations}, {"cuts", s.cuts}});
  double max_balance = 0;
  int    max_newton  = 0;
  for (const auto& s : run.steps)
  {
    max_balance = std::max(max_balance, s.balance_error);
    max_newton  = std::max(max_newton, s.newton_iterations);
  }
  const double Ep = r.E / (1 - r.nu * r.nu);
  json front_peak = json::array();
  for (const auto& f : r.fronts)
    if (f.step == run.peak_step)
      for (std::size_t i = 0; i < f.xz.size(); ++i)
        front_peak.push_back({{"x_m", f.xz[i][0]}, {"z_m", f.xz[i][1]},
                              {"on_notch_edge", bool(f.on_notch[i])}});
  return {{"specimen", r.specimen.name},
          {"front_at_peak", front_peak},
          {"model", "1/8 model, notch alone, cohesive ligament (tag 11), rigid flat platen"},
          {"material", {{"E_Pa", r.E}, {"nu", r.nu}, {"E_prime_Pa", Ep}}},
          {"law",
           {{"kind", r.law.kind == CohesiveLawKind::bilinear ? "bilinear" : "exponential"},
            {"sigma_t_Pa", r.law.sigma_t}, {"G_c_J_per_m2", r.law.G_c},
            {"delta_c_m", r.law.delta_c()}, {"delta_0_m", r.law.delta_0()},
            {"K0_Pa_per_m", r.law.K0()}}},
          {"K_IC_czm_Pa_sqrt_m", std::sqrt(r.law.G_c * Ep)},
          {"P_max_N", run.P_max},
          {"displacement_at_peak_m", run.displacement_at_peak},
          {"peak_step", run.peak_step},
          {"peak_passed", run.peak_passed},
          {"rise_after_peak", run.rise_after_peak},
          {"P_global_max_N", run.P_global_max},
          {"completed", run.completed},
          {"failure", run.failure},
          {"flags", run.flags},
          {"cohesive_zone",
           {{"l_cz_m", run.l_cz}, {"h_ligament_max_m", run.h_ligament_max},
            {"min_elements_per_zone", run.min_elements_per_zone}}},
          {"energy_balance_max_error", max_balance},
          {"newton_iterations_max", max_newton},
          {"steps", steps},
          {"n_dofs", run.n_dofs},
          {"n_cells", run.n_cells},
          {"n_ligament_faces", run.n_ligament_faces},
          {"load_patch_half_width_m", r.patch_half_width},
          {"notch_area_m2", r.notch_area},
          {"mesh", r.mesh_path},
          {"t_mesh_s", r.t_mesh},
          {"t_solve_s", run.wall_s}};
}

std::string load_displacement_csv(const CcnbdCohesiveResult& r)
{
  std::ostringstream os;
  os.precision(10);
  os << "step,displacement_m,force_N,tip_opening_m,max_opening_m,cracked_area_m2,"
        "process_zone_area_m2,newton_iterations,cg_iterations,cuts\n";
  for (const auto& s : r.run.steps)
    os << s.step << ',' << s.displacement << ',' << s.P << ',' << s.control_opening << ','
       << s.max_opening << ',' << s.cracked_area << ',' << s.process_zone_area << ','
       << s.newton_iterations << ',' << s.cg_iterations << ',' << s.cuts << '\n';
  return os.str();
}

std::string energy_csv(const CcnbdCohesiveResult& r)
{
  std::ostringstream os;
  os.precision(10);
  os << "step,displacement_m,force_N,external_work_J,elastic_energy_J,cohesive_stored_J,"
        "dissipated_J,balance_error,cracked_area_m2\n";
  for (const auto& s : r.run.steps)
    os << s.step << ',' << s.displacement << ',' << s.P << ',' << s.W_ext << ',' << s.U_elastic
       << ',' << s.U_cohesive << ',' << s.D_dissipated << ',' << s.balance_error << ','
       << s.cracked_area << '\n';
  return os.str();
}

std::string fronts_csv(const CcnbdCohesiveResult& r)
{
  std::ostringstream os;
  os.precision(8);
  os << "step,force_N,x_m,z_m,on_notch_edge\n";
  for (const auto& f : r.fronts)
    for (std::size_t i = 0; i < f.xz.size(); ++i)
      os << f.step << ',' << f.P << ',' << f.xz[i][0] << ',' << f.xz[i][1] << ','
         << (f.on_notch[i] ? 1 : 0) << '\n';
  return os.str();
}

std::string zone_csv(const std::vector<LigamentPoint>& zone)
{
  std::ostringstream os;
  os.precision(8);
  os << "x_m,z_m,opening_m,max_opening_m,damage\n";
  for (const auto& p : zone)
    os << p.x << ',' << p.z << ',' << p.opening << ',' << p.kappa << ',' << p.damage << '\n';
  return os.str();
}

std::string front_polyline_csv(const CohesiveFront& f)
{
  std::ostringstream os;
  os.precision(10);
  os << "# cohesive-model crack front (opening >= delta_c) at step " << f.step << ", P = " << f.P
     << " N; crack plane y = 0, mirrored about z = 0, low to high z\nx_m,z_m\n";
  for (std::size_t i = f.xz.size(); i-- > 0;)
    if (f.xz[i][1] > 0) // a point on z = 0 is its own mirror image: written once
      os << f.xz[i][0] << ',' << -f.xz[i][1] << '\n';
  for (const auto& p : f.xz)
    os << p[0] << ',' << p[1] << '\n';
  return os.str();
}
} // namespace ccnbd::fem
