// The iso-K and cohesive stages of `ccnbd report` (issue 9, docs/report.md): each runs the
// owner's library entry point at the report's level, caches its result by input hash (a failure
// too: it is deterministic), and returns a compare::MethodResult with flags, details and the
// front it calls critical (Fig. 9). Registers no command.
#include "ccnbd/pipeline/report_stages.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/params.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/fem/cohesive_ccnbd.hpp"
#include "ccnbd/compare/stats.hpp"
#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/isok.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/crack_front.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

namespace ccnbd::pipeline::report_stage
{
namespace
{
namespace fs = std::filesystem;

// A full-thickness front (x_m, z_m), the crack-front format of meshes::read_front_csv.
std::string polyline_csv(const std::vector<std::array<double, 2>>& pts)
{
  std::ostringstream os;
  os.precision(10);
  os << "x_m,z_m\n";
  for (const auto& p : pts)
    os << p[0] << "," << p[1] << "\n";
  return os.str();
}

// The iso-K family of one specimen at `alphas`, written into `dir` as isok.json (the family),
// front_K.csv and critical_front.csv; returns the summary the report reads back (isok_report.json).
nlohmann::json compute_isok(const Specimen&            s,
                  const ParameterSet&        fp,
                  const ParameterSet&        mp,
                  const std::vector<double>& alphas,
                  const std::string&         dir)
{
  const auto t0    = std::chrono::steady_clock::now();
  const auto setup = fem::curved_front_setup(s, fp, mp, dir + "/meshes");
  const auto fam   = fem::compute_isok_family(setup, fem::isok_options(fp), alphas, false);
  if (fam.members.empty())
    throw std::runtime_error("the iso-K family has no member");
  const auto& b = fam.members[fam.lowest_member()];
  // Y*_min,iso: the fitted minimum over alpha_eq where it lies inside the sampled areas, else
  // the smallest sampled Y* (flagged).
  const bool     fitted = fam.iso_min.interior && fam.iso_min.ymin > 0;
  const double   ymin   = fitted ? fam.iso_min.ymin : b.result.Y_energy;
  nlohmann::json flags  = nlohmann::json::array();
  if (!fitted)
    flags.push_back({{"flag", "alpha_m at range edge"},
                     {"reason",
                      "the smallest iso-K Y* is at the edge of the sampled areas "
                      "(alpha_eq " +
                          format_g(b.alpha_equivalent, 4) + "), not fitted"}});
  for (const auto& m : fam.members)
    if (!m.front.converged)
      flags.push_back(
          {{"flag", "iso-K not converged"},
           {"reason",
            "alpha_eq " + format_g(m.alpha_equivalent, 4) + ": K non-uniformity " +
                format_g(100 * m.front.residual_fit, 4) + " % after " + std::to_string(m.front.iterations) +
                " solves (tolerance " + format_g(100 * fp.real("isok.tolerance"), 4) + " %)" +
                (m.front.stalled ? ", stalled" : "")}});
  for (const auto& [a, why] : fam.skipped)
    flags.push_back({{"flag", "iso-K area not reached"},
                     {"reason", "alpha_eq " + format_g(a, 4) + " left out of the fit: " + why}});
  for (const auto& w : b.result.flags)
    flags.push_back({{"flag", w.substr(0, w.find(':'))},
                     {"reason", "alpha_eq " + format_g(b.alpha_equivalent, 4) + ": " + w}});
  std::vector<std::array<double, 2>> front;
  for (const auto& p : b.result.front)
    front.push_back({p[0], p[1]});
  nlohmann::json j = {{"status", "computed"},
                      {"ymin", ymin},
                      {"fitted", fitted},
                      {"alpha_equivalent_m", fitted ? fam.iso_min.alpha_m : b.alpha_equivalent},
                      {"alphas", alphas},
                      {"best_member",
                       {{"alpha_equivalent", b.alpha_equivalent},
                        {"Y_energy", b.result.Y_energy},
                        {"Y_mid", b.result.Y_mid},
                        {"K_nonuniformity", b.result.K_nonuniformity}}},
                      {"solves", fam.solves},
                      {"not_converged", fam.not_converged},
                      {"flags", flags},
                      {"wall_s", seconds_since(t0)}};
  write_json_summary(dir + "/isok.json", fem::to_json(fam), "ccnbd report");
  write_file_atomic(dir + "/front_K.csv", fem::front_K_csv({b.result}, setup.scale));
  write_file_atomic(dir + "/critical_front.csv", polyline_csv(front));
  return j;
}

// Reads a stage's cached summary: status "computed" (flags, numbers) or "failed" (message).
nlohmann::json read_summary(const std::string& path)
{
  return nlohmann::json::parse(read_text_file(path, "report stage result"));
}

// The "compute, or cache the failure" step of the FEM stages: unless `summary` exists, writes
// `parameters` into `dir`/parameters.toml and runs `compute`, which writes its files into `dir`
// and returns the summary; a failure is deterministic, so it is kept as {"status": "failed",
// "message"} and a rerun does not repeat it (bad input, InputError, is rethrown unless
// `keep_input_errors`). The summary gets the stage's wall time unless it has one. Returns
// whether the summary was there (cached).
bool compute_or_cache_failure(const std::string&                    dir,
                              const std::string&                    summary,
                              const std::string&                    parameters,
                              const std::string&                    what,
                              const std::function<nlohmann::json()>& compute,
                              bool                                  keep_input_errors = false)
{
  if (fs::exists(summary))
  {
    log::info("report: " + what + " reused from " + dir);
    return true;
  }
  log::info("report: " + what);
  fem::ensure_mpi();
  fs::create_directories(dir);
  write_file_atomic(dir + "/parameters.toml", parameters);
  const auto     t0 = std::chrono::steady_clock::now();
  nlohmann::json j;
  try
  {
    j = compute();
  }
  catch (const InputError& e)
  {
    if (!keep_input_errors)
      throw;
    j = {{"status", "failed"}, {"message", e.what()}};
  }
  catch (const std::exception& e)
  {
    j = {{"status", "failed"}, {"message", e.what()}};
  }
  if (!j.contains("wall_s"))
    j["wall_s"] = seconds_since(t0);
  write_json_summary(summary, j, "ccnbd report");
  return false;
}

void add_flags(compare::MethodResult& r, const nlohmann::json& j, const std::string& file)
{
  for (const auto& f : j.value("flags", nlohmann::json::array()))
    r.flag(f.at("flag").get<std::string>(), file + ": " + f.at("reason").get<std::string>());
}

void artifact_if(compare::MethodResult& r, const std::string& role, const std::string& path)
{
  if (fs::exists(path))
    r.artifacts[role] = path;
}
// Y*_energy of the STCA sweep at alpha: the quadratic through the three sweep points nearest
// to it (the sweep's spacing is 0.033 in alpha; the curve is smooth there). NaN outside it.
double stca_ystar_at(const nlohmann::json& ystar_json, double alpha)
{
  std::vector<std::pair<double, double>> c;
  for (const auto& p : ystar_json.at("curve"))
    c.emplace_back(p.at("alpha").get<double>(), p.at("Y_energy").get<double>());
  if (c.size() < 3 || alpha < c.front().first || alpha > c.back().first)
    return std::nan("");
  std::size_t k = 1;
  while (k + 2 < c.size() && c[k].first < alpha)
    ++k;
  const auto [x0, y0] = c[k - 1];
  const auto [x1, y1] = c[k];
  const auto [x2, y2] = c[k + 1];
  return y0 * (alpha - x1) * (alpha - x2) / ((x0 - x1) * (x0 - x2)) +
         y1 * (alpha - x0) * (alpha - x2) / ((x1 - x0) * (x1 - x2)) +
         y2 * (alpha - x0) * (alpha - x1) / ((x2 - x0) * (x2 - x1));
}

// Issue 26, item 5, over every seed of the cell: LEFM on each run with its own P_max and the Y*
// of its own critical front, taken as the STCA Y* at that front's equivalent crack length times
// the curvature ratio this stage measured on the first seed's front (one FEM solve per specimen
// instead of one per seed); the difference G-method/LEFM - 1 per seed, its mean and 95 % interval
// (compare::mean_interval, the seeds' scatter and each run's regression), and the parts the runs
// measure (the damping work, off-plane breaks, the R-curve).
nlohmann::json consistency_over_seeds(const Specimen&              s,
                                      const compare::MethodResult& dem,
                                      const compare::MethodResult& stca,
                                      double                       y_front,
                                      double                       alpha_front)
{
  const std::string ypath = stca.details.value("run_dir", std::string()) + "/ystar.json";
  if (!fs::exists(ypath))
    return nullptr;
  const auto   yj    = nlohmann::json::parse(read_text_file(ypath, "STCA Y* sweep"));
  const double y_ref = stca_ystar_at(yj, alpha_front);
  if (!(y_ref > 0))
    return nullptr;
  const double        curvature = y_front / y_ref - 1;
  nlohmann::json      rows      = nlohmann::json::array();
  std::vector<double> d, u, damp, off, rc, gg;
  std::vector<std::vector<double>> windows; // each seed's dE_s/dA in its four growth steps
  std::vector<int>                 peak_windows;
  for (const auto& run : dem.details["seeds"])
  {
    const double a = run.value("peak_alpha_equivalent", 0.0), P = run.value("peak_force_N", 0.0);
    const double kg = run.value("kic_plane_strain_Pa_sqrt_m", 0.0);
    const double y  = stca_ystar_at(yj, a) * (1 + curvature);
    if (!(y > 0) || !(kg > 0))
      continue;
    const double kl = compare::kic_from_ystar(P, s.B, s.D(), y);
    d.push_back(kg / kl - 1);
    u.push_back(run.value("kic_regression_uncertainty_Pa_sqrt_m", 0.0) / kl);
    nlohmann::json row = {{"seed", run.value("seed", -1L)},
                          {"peak_force_N", P},
                          {"alpha_equivalent", a},
                          {"ystar", y},
                          {"kic_lefm_Pa_sqrt_m", kl},
                          {"kic_gmethod_Pa_sqrt_m", kg},
                          {"gmethod_over_lefm_minus_1", d.back()}};
    const double kgd = run.value("kic_with_damping_work_Pa_sqrt_m", 0.0);
    if (kgd > 0)
    {
      damp.push_back(kgd / kl - 1);
      row["gmethod_with_damping_work_over_lefm_minus_1"] = damp.back();
    }
    if (run.contains("parts") && run["parts"].is_object())
    {
      off.push_back(run["parts"].value("off_plane_energy_fraction", 0.0));
      if (run["parts"].value("r_curve_ratio_last_over_first", 0.0) > 0)
        rc.push_back(run["parts"]["r_curve_ratio_last_over_first"].get<double>());
      const auto wg = run["parts"].value("r_curve_window_G_J_per_m2", std::vector<double>());
      if (wg.size() == 4)
      {
        windows.push_back(wg);
        peak_windows.push_back(run["parts"].value("r_curve_peak_window", -1));
      }
      gg.push_back(run["parts"].value("G_J_per_m2", 0.0));
    }
    rows.push_back(row);
  }
  if (d.empty())
    return nullptr;
  const auto iv   = compare::mean_interval(d, u);
  const auto mean = [](const std::vector<double>& v)
  {
    double m = 0;
    for (double x : v)
      m += x / double(v.size());
    return v.empty() ? std::nan("") : m;
  };
  const auto range = [](const std::vector<double>& v)
  {
    return v.empty() ? nlohmann::json()
                     : nlohmann::json{*std::min_element(v.begin(), v.end()),
                                      *std::max_element(v.begin(), v.end())};
  };
  nlohmann::json window_mean;
  if (!windows.empty())
    for (std::size_t k = 0; k < 4; ++k)
    {
      double m = 0;
      for (const auto& w : windows)
        m += w[k] / double(windows.size());
      window_mean.push_back(m);
    }
  const auto ivd = damp.size() >= 2 ? compare::mean_interval(damp, std::vector<double>(damp.size(), 0.0))
                                    : compare::MeanInterval{};
  return {{"per_seed", rows},
          {"n_seeds", iv.n},
          {"mean_gmethod_over_lefm_minus_1", iv.mean},
          {"half_width_95", iv.half_width},
          {"with_damping_work_mean", damp.empty() ? nlohmann::json() : nlohmann::json(mean(damp))},
          {"with_damping_work_half_width_95",
           damp.size() >= 2 ? nlohmann::json(ivd.half_width) : nlohmann::json()},
          {"off_plane_energy_fraction_mean", off.empty() ? nlohmann::json() : nlohmann::json(mean(off))},
          {"off_plane_energy_fraction_range", range(off)},
          {"r_curve_ratio_mean", rc.empty() ? nlohmann::json() : nlohmann::json(mean(rc))},
          {"r_curve_ratio_range", range(rc)},
          {"r_curve_window_G_mean_J_per_m2", window_mean},
          {"r_curve_windows_seeds", windows.size()},
          {"r_curve_peak_window_per_seed", peak_windows},
          {"G_mean_J_per_m2", gg.empty() ? nlohmann::json() : nlohmann::json(mean(gg))},
          {"curvature_ratio_first_seed", curvature},
          {"rule", "per seed: K_LEFM = P_max Y*_STCA(alpha_eq of the run's critical front) (1 + c) "
                   "/ (B sqrt(D)), c = Y*(first seed's front)/Y*_STCA(its alpha_eq) - 1; the "
                   "difference K_G/K_LEFM - 1, mean and 95 % interval over the seeds with each "
                   "run's regression uncertainty (compare::mean_interval)"}};
}
} // namespace

void check_levels(const std::vector<std::string>& curved,
                  const IsoKLevel&                isok,
                  const CohesiveLevel&            cohesive)
{
  ParameterSet cf = fem::curved_front_parameters(), cfm = fem::ystar_mesh_parameters();
  apply_key_values(curved, cf, cfm, "--curved-set");
  ParameterSet fp = fem::isok_parameters(), mp = fem::ystar_mesh_parameters();
  apply_key_values(isok.sets, fp, mp, "--isok-set");
  ParameterSet cp = fem::cohesive_parameters(), cm = meshes::ccnbd_mesh_parameters();
  apply_key_values(cohesive.sets, cp, cm, "--cohesive-set");
}

// Our FEM with the DEM's curved critical front (docs/fem-curved.md): Y* of the G-method's
// critical front at peak (energy-averaged along the front), then Eq. 1 with it. Needs g_method
// to have run before on the same specimen; cached like fem_stca, plus the front file's text.
compare::Method fem_curved_stage(const std::vector<std::string>& sets)
{
  compare::Method m;
  m.key    = "fem_curved";
  m.label  = "our FEM, DEM critical front";
  m.source = "ccnbd front ystar on the G-method's critical front at peak (P2, 1/8 or 1/4 model, "
             "energy-averaged Y*), then Eq. 1";
  m.run    = [sets](const Specimen& s, const compare::MethodContext& ctx)
  {
    const auto* dem = ctx.earlier("g_method");
    if (!dem || !dem->computed || !dem->artifacts.count("critical_front_csv"))
      return compare::MethodResult::not_computed(
          "no DEM critical front (list g_method before fem_curved; it did not run or failed)");
    const std::string front_csv = dem->artifacts.at("critical_front_csv");
    if (!fs::exists(front_csv))
      return compare::MethodResult::not_computed("the G-method left no " + front_csv);
    // An empty front at the peak (the outline rule found no front across the ligament; the
    // coarse DEM's C-1 and C-12, 2026-12-14) is nothing to compute Y* on: not computed, with the
    // reason, so it is listed in the stability table and stays out of the method's mean.
    if (const auto n = read_csv_table(front_csv).rows.size(); n < 2)
      return compare::MethodResult::not_computed(
          "the DEM front at the peak is empty: " + front_csv + " holds " + std::to_string(n) +
          " point" + (n == 1 ? "" : "s") + " (a front needs at least 2)");
    fem::ensure_mpi();
    ParameterSet fp = fem::curved_front_parameters();
    ParameterSet mp = fem::ystar_mesh_parameters();
    apply_key_values(sets, fp, mp, "--curved-set");
    const std::string key =
        fnv1a(fp.to_string() + mp.to_string() + specimen_row(s) +
              read_text_file(front_csv, "DEM critical front") + version_string());
    const std::string dir    = ctx.cache_dir + "/curved-" + s.name + "-" + key;
    const auto        t0     = std::chrono::steady_clock::now();
    const bool        cached = compute_or_cache_failure(
        dir, dir + "/front_ystar.json", fp.to_string() + "\n" + mp.to_string(),
        "FEM Y* of the DEM critical front of " + s.name,
        [&]
        {
          const auto setup = fem::curved_front_setup(s, fp, mp, dir + "/meshes");
          const auto f =
              fem::curved_front_ystar(setup, meshes::read_front_csv(front_csv), s.name, front_csv);
          write_file_atomic(dir + "/front_K.csv", fem::front_K_csv({f}, setup.scale));
          return fem::to_json(f);
        },
        true); // a front the mesher cannot use (InputError) is as deterministic as the rest
    const auto j =
        nlohmann::json::parse(read_text_file(dir + "/front_ystar.json", "curved-front result"));
    if (j.value("status", "") == "failed")
      return compare::MethodResult::not_computed("failed: " + j.value("message", std::string()));
    compare::MethodResult r;
    r.computed = true;
    r.cached   = cached;
    r.ystar    = j.at("Y_energy").get<double>();
    r.kic      = compare::kic_from_ystar(s.Pmax, s.B, s.D(), r.ystar);
    if (j.contains("flags"))
      for (const auto& w : j.at("flags"))
      {
        const std::string t = w.get<std::string>();
        r.flag(t.substr(0, t.find(':')), "front_ystar.json: " + t);
      }
    r.details        = j;
    // The toolkit's consistency check (issue 26): LEFM on the same DEM run, its own peak force
    // with the FEM Y* of its own critical front (Eq. 1), against that run's G-method K_IC.
    if (dem->details.contains("seeds") && !dem->details["seeds"].empty())
    {
      const auto&  run   = dem->details["seeds"][0];
      const double p_run = run.value("peak_force_N", 0.0), k_g = run.value("kic_plane_strain_Pa_sqrt_m", 0.0);
      const double k_lefm = compare::kic_from_ystar(p_run, s.B, s.D(), r.ystar);
      r.details["same_run_check"] = {
          {"seed", run.value("seed", -1L)},
          {"dem_peak_force_N", p_run},
          {"kic_lefm_Pa_sqrt_m", k_lefm},
          {"kic_gmethod_Pa_sqrt_m", k_g},
          {"kic_gmethod_regression_u_Pa_sqrt_m", run.value("kic_regression_uncertainty_Pa_sqrt_m", 0.0)},
          {"kic_gmethod_with_damping_work_Pa_sqrt_m", run.value("kic_with_damping_work_Pa_sqrt_m", 0.0)},
          {"gmethod_over_lefm_minus_1", k_lefm > 0 ? k_g / k_lefm - 1 : 0.0},
          {"rule", "K_LEFM = P_max(run) Y*(the run's critical front) / (B sqrt(D)), the same DEM "
                   "run as the G-method's K_IC (the first seed, whose front this stage meshes)"}};
      if (const auto* stca = ctx.earlier("fem_stca"); stca && stca->computed)
        r.details["consistency_over_seeds"] =
          consistency_over_seeds(s, *dem, *stca, r.ystar, j.value("alpha_equivalent", 0.0));
    }
    r.compute_wall_s = seconds_since(t0);
    r.artifacts["front_K_csv"] = dir + "/front_K.csv";
    r.artifacts["parameters"]  = dir + "/parameters.toml";
    r.artifacts["run_dir"]     = dir;
    return r;
  };
  return m;
}

// Our FEM, iso-K front (docs/fem-curved.md, fem/isok.hpp): the iso-K family at a few crack
// areas bracketing the STCA alpha_m, Y*_min,iso of the family (energy-averaged along each
// front), then Eq. 1 with it. Cached by the used parameters, the areas, the specimen row and the
// toolkit version.
compare::Method fem_isok_stage(const IsoKLevel& level)
{
  compare::Method m;
  m.key    = "fem_isok";
  m.label  = "our FEM, iso-K front";
  m.source = "iso-K family (ccnbd front isok, P2, 1/8 model, default front mesh) at " +
             std::to_string(level.n_areas) + " crack areas " + format_g(level.spacing, 4) +
             " apart in alpha centred on the STCA alpha_m; Y*_min,iso (fitted over the areas), "
             "then Eq. 1";
  if (!level.sets.empty())
  {
    m.source += "; set:";
    for (const auto& s : level.sets)
      m.source += " " + s;
  }
  m.run = [level](const Specimen& s, const compare::MethodContext& ctx)
  {
    ParameterSet fp = fem::isok_parameters();
    ParameterSet mp = fem::ystar_mesh_parameters();
    apply_key_values(level.sets, fp, mp, "--isok-set");
    double centre = 0.5 * (fp.real("isok.alpha_min") + fp.real("isok.alpha_max"));
    if (const auto* st = ctx.earlier("fem_stca");
        st && st->computed && st->details.contains("alpha_m"))
      centre = st->details["alpha_m"].get<double>();
    std::vector<double> alphas;
    for (int k = 0; k < level.n_areas; ++k)
      alphas.push_back(centre + level.spacing * (k - 0.5 * (level.n_areas - 1)));
    const double lo = s.alpha0 + 0.02, hi = 0.95;
    if (alphas.front() < lo || alphas.back() > hi)
      return compare::MethodResult::not_computed("the iso-K areas (alpha " + format_g(alphas.front(), 4) +
                                                 " .. " + format_g(alphas.back(), 4) +
                                                 ") leave the range alpha0 + 0.02 .. 0.95");
    std::ostringstream akey;
    akey.precision(17);
    for (double a : alphas)
      akey << a << ",";
    const std::string key =
        fnv1a(fp.to_string() + mp.to_string() + akey.str() + specimen_row(s) + version_string());
    const std::string     dir     = ctx.cache_dir + "/isok-" + s.name + "-" + key;
    const std::string     summary = dir + "/isok_report.json";
    compare::MethodResult r;
    r.cached = compute_or_cache_failure(
        dir, summary, fp.to_string() + "\n" + mp.to_string(),
        "iso-K family of " + s.name + " at alpha " + format_g(alphas.front(), 4) + " .. " +
            format_g(alphas.back(), 4) + " (" + std::to_string(alphas.size()) + " areas)",
        [&] { return compute_isok(s, fp, mp, alphas, dir); });
    const auto j     = read_summary(summary);
    r.compute_wall_s = j.value("wall_s", 0.0);
    artifact_if(r, "parameters", dir + "/parameters.toml");
    r.artifacts["run_dir"] = dir;
    if (j.value("status", "") != "computed")
    {
      r.reason = "failed: " + j.value("message", std::string("(no message)"));
      return r;
    }
    r.computed = true;
    r.ystar    = j.at("ymin").get<double>();
    r.kic      = compare::kic_from_ystar(s.Pmax, s.B, s.D(), r.ystar);
    add_flags(r, j, summary);
    r.details            = j;
    r.details["alpha_m"] = j.value("alpha_equivalent_m", 0.0);
    artifact_if(r, "critical_front_csv", dir + "/critical_front.csv");
    artifact_if(r, "front_K_csv", dir + "/front_K.csv");
    return r;
  };
  return m;
}

// The cohesive-crack model (docs/cohesive.md, fem/cohesive_ccnbd.hpp): the G_c whose model P_max
// equals the test's (inverse problem at the assumed sigma_t), K_IC,CZM = sqrt(G_c E/(1 - nu^2)).
// Cached by the used parameters, the specimen row and the toolkit version.
compare::Method cohesive_stage(const CohesiveLevel& level)
{
  compare::Method m;
  m.key    = "cohesive";
  m.label  = "cohesive-crack model";
  m.source = "ccnbd cohesive --target-pmax (bilinear law, P2, opening control, 1/8 model, mesh "
             "h_front 3 mm, h_global 10 mm, 3 layers; docs/cohesive.md Sect. 8): G_c whose P_max "
             "is the test's at the tensile strength sigma_t = " +
             format_g(level.sigma_t_Pa / 1e6, 4) + " MPa, " +
             (level.sigma_t_assumed
                  ? "ASSUMED (no sourced sigma_t of Dazhou sandstone)"
                  : "the " + level.sigma_t_source) +
             " (K_IC,CZM falls as sigma_t rises, towards the LEFM value: C-8 0.851 / 0.795 / "
             "0.773 MPa m^0.5 at 6 / 8 / 10 MPa, docs/cohesive.md Sect. 9), "
             "K_IC = sqrt(G_c E/(1 - nu^2))" +
             (level.elastic_source.empty() ? "" : ", E and nu: " + level.elastic_source);
  if (!level.sets.empty())
  {
    m.source += "; set:";
    for (const auto& s : level.sets)
      m.source += " " + s;
  }
  m.run = [level](const Specimen& s, const compare::MethodContext& ctx)
  {
    ParameterSet cp = fem::cohesive_parameters();
    ParameterSet mp = meshes::ccnbd_mesh_parameters();
    // docs/cohesive.md Sect. 8 (C-8, sigma_t 8 MPa): P2 on the 3 mm notch mesh gives P_max and
    // K_IC,CZM within 0.1 % of the finer P2 meshes (l_cz/h 5.7 node spacings, not flagged); P1
    // lies 1.5-6 % low in K
    mp.set("mesh.h_front", "3e-3");
    mp.set("mesh.h_global", "10e-3");
    mp.set("mesh.refine_layers", "3");
    cp.set("fem.degree", "2", "ccnbd report");
    cp.set("cohesive.G_c", "160", "ccnbd report: start of the inverse iteration only");
    cp.set("control.mode", "opening", "ccnbd report");
    cp.set("cohesive.sigma_t", std::to_string(level.sigma_t_Pa),
           level.sigma_t_assumed ? "--cohesive-sigma-t-MPa" : level.sigma_t_source);
    if (level.E > 0)
      cp.set("material.E", std::to_string(level.E), level.elastic_source);
    if (level.nu > 0)
      cp.set("material.nu", std::to_string(level.nu), level.elastic_source);
    apply_key_values(level.sets, cp, mp, "--cohesive-set");
    const std::string key =
        fnv1a(cp.to_string() + mp.to_string() + specimen_row(s) + version_string());
    const std::string     dir     = ctx.cache_dir + "/cohesive-" + s.name + "-" + key;
    const std::string     summary = dir + "/cohesive_kic.json";
    compare::MethodResult r;
    r.cached = compute_or_cache_failure(
        dir, summary, cp.to_string() + "\n" + mp.to_string(),
        "cohesive model of " + s.name + ": G_c for P_max " + format_g(s.Pmax, 4) + " N at sigma_t " +
            format_g(level.sigma_t_Pa / 1e6, 4) + " MPa",
        [&]
        {
          const auto     k     = fem::cohesive_kic(s, cp, mp, dir + "/mesh");
          nlohmann::json flags = nlohmann::json::array();
          for (const auto& w : k.flags)
          {
            const auto c = w.find(':');
            flags.push_back({{"flag", c == std::string::npos || c > 40 ? "cohesive" : w.substr(0, c)},
                             {"reason", w}});
          }
          const std::string message =
              k.G_c > 0 ? ""
                        : "no G_c reproduces the test's P_max" +
                              (k.flags.empty() ? std::string() : ": " + k.flags.back());
          nlohmann::json j = {{"status", k.G_c > 0 ? "computed" : "failed"},
                              {"message", message},
                              {"P_target_N", k.P_target},
                              {"P_max_N", k.P_max},
                              {"G_c_J_per_m2", k.G_c},
                              {"K_IC_Pa_sqrt_m", k.K_IC},
                              {"sigma_t_Pa", k.sigma_t},
                              {"E_Pa", k.E},
                              {"nu", k.nu},
                              {"l_cz_m", k.l_cz},
                              {"min_elements_per_zone", k.min_elements_per_zone},
                              {"converged", k.converged},
                              {"evaluations", k.evaluations},
                              {"flags", flags}};
          if (k.front_at_peak.xz.size() >= 2)
            write_file_atomic(dir + "/critical_front.csv", fem::front_polyline_csv(k.front_at_peak));
          return j;
        });
    const auto j     = read_summary(summary);
    r.compute_wall_s = j.value("wall_s", 0.0);
    artifact_if(r, "parameters", dir + "/parameters.toml");
    r.artifacts["run_dir"] = dir;
    r.details              = j;
    if (!level.sigma_t_run.is_null())
      r.details["sigma_t_from_dem"] = level.sigma_t_run;
    if (level.sigma_t_assumed)
      r.flag("assumed sigma_t",
             summary + ": sigma_t = " + format_g(j.value("sigma_t_Pa", level.sigma_t_Pa) / 1e6, 4) +
                 " MPa is an assumption (no sourced tensile strength); K_IC,CZM depends on it");
    if (j.value("status", "") != "computed")
    {
      r.reason = "failed: " + j.value("message", std::string("(no message)"));
      return r;
    }
    r.computed = true;
    r.kic      = j.at("K_IC_Pa_sqrt_m").get<double>();
    add_flags(r, j, summary);
    artifact_if(r, "critical_front_csv", dir + "/critical_front.csv");
    return r;
  };
  return m;
}
} // namespace ccnbd::pipeline::report_stage
