#include "ccnbd/dem/calibrate.hpp"
#include "ccnbd/core/dem_run_contract.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/dem/calibrated_material.hpp"
#include "ccnbd/dem/scene.hpp"

#include "ccnbd/core/format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace ccnbd::dem
{
namespace fs = std::filesystem;

namespace
{

void scale(ParameterSet& p, const std::string& key, double f)
{
  p.set(key, format_g(p.real(key) * f, 9), "calibration");
}

nlohmann::json to_json(const CalibrationIteration& it)
{
  return {{"iteration", it.iteration},
          {"strength_factor", it.factors.strength},
          {"modulus_factor", it.factors.modulus},
          {"stiffness_ratio_factor", it.factors.ratio},
          {"peak_force_N", it.response.peak_force},
          {"peak_force_per_seed_N", it.response.peak_forces},
          {"youngs_modulus_Pa", it.response.youngs_modulus},
          {"poisson_ratio", it.response.poisson_ratio},
          {"youngs_modulus_source", it.response.modulus_source},
          {"error_peak_force", it.error_peak_force},
          {"error_youngs_modulus", it.error_modulus},
          {"error_poisson_ratio", it.error_poisson},
          {"wall_s", it.response.wall_seconds}};
}

std::string csv_of(const std::vector<CalibrationIteration>& its)
{
  std::ostringstream os;
  os << "iteration,strength_factor,modulus_factor,stiffness_ratio_factor,peak_force_N,"
        "youngs_modulus_Pa,poisson_ratio,error_peak_force,error_youngs_modulus,"
        "error_poisson_ratio,wall_s\n";
  for (const auto& it : its)
    os << it.iteration << ',' << format_g(it.factors.strength, 9) << ',' << format_g(it.factors.modulus, 9) << ','
       << format_g(it.factors.ratio, 9) << ',' << format_g(it.response.peak_force, 9) << ','
       << format_g(it.response.youngs_modulus, 9) << ',' << format_g(it.response.poisson_ratio, 9) << ','
       << format_g(it.error_peak_force, 9) << ',' << format_g(it.error_modulus, 9) << ','
       << format_g(it.error_poisson, 9) << ',' << format_g(it.response.wall_seconds, 9) << '\n';
  return os.str();
}

// One diagonal secant update in log space (see calibrate.hpp): x = log factor, y = log response.
double update(double x, double y, double y_target, double x_prev, double y_prev, bool have_prev,
              double& slope)
{
  if (have_prev && std::fabs(x - x_prev) > 1e-9)
  {
    const double b = (y - y_prev) / (x - x_prev);
    if (b >= 0.1 && b <= 10)
      slope = b;
  }
  const double step = std::clamp((y_target - y) / slope, -std::log(4.0), std::log(4.0));
  return x + step;
}
} // namespace

// Paper Sect. 4.1: E is the slope of the UCS stress-strain curve (elastic part).
double youngs_modulus_from_curve(const std::vector<Sample>& s, double area, double length,
                                 double lo, double hi)
{
  std::size_t ipk = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i].force > s[ipk].force)
      ipk = i;
  const double        fmax = s.empty() ? 0.0 : s[ipk].force;
  std::vector<double> x, y;
  for (std::size_t i = 0; i <= ipk && i < s.size(); ++i)
    if (s[i].force >= lo * fmax && s[i].force <= hi * fmax)
    {
      x.push_back(s[i].displacement / length);
      y.push_back(s[i].force / area);
    }
  if (x.size() < 3 || !(fmax > 0))
    throw std::invalid_argument("youngs_modulus_from_curve: fewer than 3 samples between " +
                                format_g(lo, 9) + " and " + format_g(hi, 9) + " of the peak force");
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    mx += x[i];
    my += y[i];
  }
  mx /= x.size();
  my /= y.size();
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  if (!(sxx > 0))
    throw std::invalid_argument("youngs_modulus_from_curve: no strain range to fit");
  return sxy / sxx;
}

std::string calibrated_scene_text(const std::string&        scene_path,
                                  const CalibrationFactors& f,
                                  double                    stop_force_fraction)
{
  ParameterSet p = scene_parameters();
  p.parse_file(scene_path);
  fs::path sp = p.text("scene.specimens");
  if (sp.is_relative())
    sp = fs::absolute(fs::path(scene_path).parent_path() / sp).lexically_normal();
  p.set("scene.specimens", sp.string(), "calibration");
  if (stop_force_fraction > 0)
  {
    p.set("run.snapshots", "no", "calibration");
    p.set("run.checkpoint_interval", "1000000000000", "calibration");
    p.set("run.stop_force_fraction", format_g(stop_force_fraction, 9), "calibration");
  }
  for (const char* k : {"bond.tensile_strength",
                        "bond.tensile_strength_sd",
                        "bond.shear_strength",
                        "bond.shear_strength_sd"})
    scale(p, k, f.strength);
  for (const char* k : {"bond.youngs_modulus", "particle.youngs_modulus"})
    scale(p, k, f.modulus);
  for (const char* k : {"bond.stiffness_ratio", "particle.stiffness_ratio"})
    scale(p, k, f.ratio);
  return p.to_string();
}

// One iteration's runs (the strength scene at each of its seeds, then the modulus scene), through
// o.map when given (MPI ranks), each returning the response it measures as JSON.
CalibrationResponse evaluate(const CalibrationOptions& o,
                             const CalibrationFactors& f,
                             const std::string&        dir)
{
  struct Run
  {
    std::string dir, scene_text;
    bool        modulus = false;
  };
  std::vector<Run> runs;
  if (o.targets.peak_force > 0)
  {
    ParameterSet sp = scene_parameters();
    sp.parse_file(o.strength_scene);
    const long seed0 = sp.integer("scene.seed");
    for (int k = 0; k < o.seeds; ++k) // the scene's own seed in dir/strength, the others beside it
      runs.push_back({dir + "/strength" + (k ? "-s" + std::to_string(seed0 + k) : ""),
                      calibrated_scene_text(o.strength_scene, f, o.stop_force_fraction) +
                          (k ? "\n[scene]\nseed = " + std::to_string(seed0 + k) + "\n" : ""),
                      false});
  }
  if (o.targets.youngs_modulus > 0 || o.targets.poisson_ratio > 0)
    runs.push_back({dir + "/modulus",
                    calibrated_scene_text(o.modulus_scene, f, o.stop_force_fraction),
                    true});
  const auto run_one = [&](std::size_t i) -> nlohmann::json
  {
    const Run&        run   = runs[i];
    const std::string scene = run.dir + "/scene.toml";
    // A finished run keeps its response beside it, keyed by its scene and the toolkit version:
    // a killed or repeated calibration reuses it instead of running it again.
    const std::string done = run.dir + "/calibration_response.json";
    const std::string key  = run.scene_text + "\n# " + version_string();
    if (std::filesystem::exists(done))
    {
      const auto j =
          nlohmann::json::parse(read_text_file(done, "calibration run response"), nullptr, false);
      if (j.is_object() && j.value("key", "") == key && j.contains("response"))
      {
        log::info("calibration: " + run.dir + " reused (same scene, same version)");
        return j["response"];
      }
    }
    write_file_atomic(scene, run.scene_text);
    RunOptions ro;
    ro.threads      = o.threads;
    ro.command_line = o.command_line;
    ro.out_dir      = run.dir;
    const auto s    = run_scene(scene, ro);
    nlohmann::json j;
    if (!run.modulus)
      j[dem_run::key::peak_force] = s.summary.at(dem_run::key::peak_force).get<double>();
    else if (s.summary.contains("youngs_modulus_Pa"))
    {
      j["youngs_modulus_Pa"] = s.summary["youngs_modulus_Pa"].get<double>();
      j["source"]            = "summary.json youngs_modulus_Pa";
    }
    else
    {
      const Scene sc = read_scene(scene);
      if (sc.shape != dem::SceneShape::ucs)
        throw InputError(o.modulus_scene + ": key 'scene.shape': value '" + to_string(sc.shape) +
                         "' (the modulus scene must be 'ucs')");
      j["youngs_modulus_Pa"] = youngs_modulus_from_curve(s.samples, M_PI * sc.R * sc.R, sc.L);
      j["source"]            = "fit of force_displacement, 20-60 % of the peak";
    }
    if (run.modulus)
      j["poisson_ratio"] = s.summary.value("poisson_ratio", -1.0);
    write_file_atomic(done, nlohmann::json{{"key", key}, {"response", j}}.dump(1) + "\n");
    return j;
  };
  const auto                  t0 = std::chrono::steady_clock::now();
  std::vector<nlohmann::json> out;
  if (o.map)
    out = o.map(runs.size(), run_one);
  else
    for (std::size_t i = 0; i < runs.size(); ++i)
      out.push_back(run_one(i));
  CalibrationResponse r;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!runs[i].modulus)
    {
      r.peak_forces.push_back(out.at(i).at(dem_run::key::peak_force).get<double>());
      r.peak_force += r.peak_forces.back() / o.seeds;
    }
    else
    {
      r.youngs_modulus = out.at(i).at("youngs_modulus_Pa").get<double>();
      r.modulus_source = out.at(i).at("source").get<std::string>();
      r.poisson_ratio  = out.at(i).at("poisson_ratio").get<double>();
    }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

CalibrationResult calibrate(const CalibrationOptions& o)
{
  const auto& t = o.targets;
  if (!(t.peak_force > 0) && !(t.youngs_modulus > 0) && !(t.poisson_ratio > 0))
    throw InputError("calibration: no target (give a peak force, a Young's modulus or a "
                     "Poisson's ratio > 0)");
  if (t.peak_force > 0 && o.strength_scene.empty())
    throw InputError("calibration: a peak-force target needs the strength scene");
  if ((t.youngs_modulus > 0 || t.poisson_ratio > 0) && o.modulus_scene.empty())
    throw InputError("calibration: a modulus or Poisson's ratio target needs the modulus scene");
  if (t.poisson_ratio >= 0.5)
    throw InputError("calibration: Poisson's ratio target " + format_g(t.poisson_ratio, 9) +
                     " (valid range (0, 0.5))");
  if (!(o.tolerance > 0 && o.tolerance < 1))
    throw InputError("calibration: tolerance " + format_g(o.tolerance, 9) + " (valid range (0, 1))");
  if (o.seeds < 1 || o.seeds > 1000)
    throw InputError("calibration: seeds " + std::to_string(o.seeds) + " (valid range [1, 1000])");
  if (o.max_iterations < 1 || o.max_iterations > 100)
    throw InputError("calibration: max_iterations " + std::to_string(o.max_iterations) +
                     " (valid range [1, 100])");
  CalibrationResult  res;
  CalibrationFactors f = o.start;
  double             bs = 1, bm = 1, br = 0.5; // initial log-log slopes (see calibrate.hpp)
  nlohmann::json     j;
  j["method"] = "diagonal secant on log(factor) vs log(response): strengths for P_max, moduli "
                "for E, stiffness ratios for nu (docs/dem-calibration.md)";
  j["strength_scene"] = o.strength_scene;
  j["modulus_scene"]  = o.modulus_scene;
  j["targets"]        = {{"peak_force_N", t.peak_force},
                         {"youngs_modulus_Pa", t.youngs_modulus},
                         {"poisson_ratio", t.poisson_ratio}};
  j["tolerance"]      = o.tolerance;
  j["seeds"]          = o.seeds;
  j["max_iterations"] = o.max_iterations;
  auto write_logs     = [&]
  {
    if (!o.primary)
      return;
    j["iterations"] = nlohmann::json::array();
    for (const auto& it : res.iterations)
      j["iterations"].push_back(to_json(it));
    j["converged"] = res.converged;
    write_file_atomic(o.out_dir + "/calibration.csv", csv_of(res.iterations));
    write_json_summary(o.out_dir + "/calibration.json", j, o.command_line);
  };
  for (int k = 1; k <= o.max_iterations; ++k)
  {
    CalibrationIteration it;
    it.iteration = k;
    it.factors   = f;
    it.response  = evaluate(o, f, o.out_dir + "/iter_" + std::to_string(k));
    const auto& r = it.response;
    if (t.poisson_ratio > 0 && r.poisson_ratio < 0)
      throw InputError(o.modulus_scene + ": the run reports no 'poisson_ratio' in summary.json; "
                                         "calibrate without a Poisson's ratio target");
    it.error_peak_force = t.peak_force > 0 ? r.peak_force / t.peak_force - 1 : 0;
    it.error_modulus    = t.youngs_modulus > 0 ? r.youngs_modulus / t.youngs_modulus - 1 : 0;
    it.error_poisson    = t.poisson_ratio > 0 ? r.poisson_ratio / t.poisson_ratio - 1 : 0;
    res.iterations.push_back(it);
    res.factors = f;
    char line[256];
    std::snprintf(line, sizeof line,
                  "calibration %d: factors strength %.5g, modulus %.5g, ratio %.5g -> P_max %.5g N "
                  "(%+.2f %%), E %.5g Pa (%+.2f %%), nu %.4g (%+.2f %%)",
                  k, f.strength, f.modulus, f.ratio, r.peak_force, 100 * it.error_peak_force,
                  r.youngs_modulus, 100 * it.error_modulus, r.poisson_ratio,
                  100 * it.error_poisson);
    if (o.primary)
      log::info(line);
    if (std::max({std::fabs(it.error_peak_force), std::fabs(it.error_modulus),
                  std::fabs(it.error_poisson)}) <= o.tolerance)
    {
      res.converged = true;
      break;
    }
    if (k == o.max_iterations)
      break;
    const CalibrationIteration* prev = k > 1 ? &res.iterations[k - 2] : nullptr;
    CalibrationFactors          g    = f;
    if (t.peak_force > 0)
      g.strength = std::exp(update(std::log(f.strength), std::log(r.peak_force),
                                   std::log(t.peak_force),
                                   prev ? std::log(prev->factors.strength) : 0,
                                   prev ? std::log(prev->response.peak_force) : 0, prev, bs));
    if (t.youngs_modulus > 0)
      g.modulus = std::exp(update(std::log(f.modulus), std::log(r.youngs_modulus),
                                  std::log(t.youngs_modulus),
                                  prev ? std::log(prev->factors.modulus) : 0,
                                  prev ? std::log(prev->response.youngs_modulus) : 0, prev, bm));
    if (t.poisson_ratio > 0)
      g.ratio = std::exp(update(std::log(f.ratio), std::log(r.poisson_ratio),
                                std::log(t.poisson_ratio),
                                prev ? std::log(prev->factors.ratio) : 0,
                                prev ? std::log(prev->response.poisson_ratio) : 0, prev, br));
    f = g;
    write_logs();
  }
  write_logs();
  if (!res.converged)
  {
    const auto& L = res.iterations.back();
    throw CalibrationError(
        "calibration did not converge in " + std::to_string(o.max_iterations) +
        " iterations (tolerance " + format_g(100 * o.tolerance, 9) + " %): last errors P_max " +
        format_g(100 * L.error_peak_force, 9) + " %, E " + format_g(100 * L.error_modulus, 9) + " %, nu " +
        format_g(100 * L.error_poisson, 9) + " %; see " + o.out_dir + "/calibration.csv");
  }
  if (!o.primary)
    return res;
  if (t.peak_force > 0)
    write_file_atomic(o.out_dir + "/calibrated_scene_strength.toml",
                      calibrated_scene_text(o.strength_scene, res.factors, 0));
  if (t.youngs_modulus > 0 || t.poisson_ratio > 0)
    write_file_atomic(o.out_dir + "/calibrated_scene_modulus.toml",
                      calibrated_scene_text(o.modulus_scene, res.factors, 0));
  if (!o.material_out.empty())
    write_file_atomic(o.material_out, calibrated_material_text(o, res));
  return res;
}
} // namespace ccnbd::dem
