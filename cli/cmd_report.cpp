// ccnbd report: the comparison report for a set of CCNBD specimens (issue 9, docs/report.md).
#include "commands.hpp"
#include "dem_resolution.hpp"
#include "report_stages.hpp"

#include "ccnbd/compare/figures.hpp"
#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/compare/report.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/compare/stats.hpp"
#include "ccnbd/dem/calibrated_material.hpp"
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/scene.hpp"
#include "ccnbd/fem/contact.hpp"
#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/crack_front.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ccnbd::cli
{
namespace
{
namespace fs = std::filesystem;

using report_stage::fnv1a;
using report_stage::num;
using report_stage::specimen_row;

// The DEM material of the report's G-method: the scene's own micro-parameters, or a calibrated
// material file (checked against the scene before anything runs).
struct DemMaterial
{
  std::string                              file; ///< empty: the scene's own (uncalibrated)
  std::optional<dem::CalibratedMaterial>   calibrated;
  double                                   E = 0, nu = 0; ///< elastic constants for Eq. 3
  std::string                              elastic_source;
};

// Existing files of a run folder, by the roles the report's figures read (report.hpp).
void add_artifacts(compare::MethodResult&                                  r,
                   const std::string&                                      dir,
                   const std::vector<std::pair<std::string, std::string>>& roles)
{
  for (const auto& [role, file] : roles)
    if (fs::exists(dir + "/" + file))
      r.artifacts[role] = dir + "/" + file;
}

// The checks of a DEM run's summary.json that the stability section reports (`tag` names the
// seed when the cell has several).
void dem_run_flags(compare::MethodResult& r,
                   const nlohmann::json&  summary,
                   const std::string&     path,
                   const std::string&     tag)
{
  const double imb =
      summary.value("energy", nlohmann::json::object()).value("imbalance_over_E_w_worst", 0.0);
  if (imb > 0.02)
    r.flag("energy imbalance",
           tag + path + ": energy books close only to " + num(100 * imb) +
               " % of the boundary work (> 2 %)");
  const double dt  = summary.value("time_step_s", 0.0),
               dtc = summary.value("critical_time_step_s", 0.0);
  if (dt > 0 && dtc > 0 && dt > dtc)
    r.flag("unstable DEM step",
           tag + path + ": time step " + num(dt) + " s above the critical " + num(dtc) + " s");
  const std::string stop = summary.value("stop_reason", std::string());
  if (!stop.empty() && stop.find("post-peak") == std::string::npos)
    r.flag("DEM stop", tag + path + ": the run stopped before the post-peak criterion: " + stop);
  const long events = summary.value("ae", nlohmann::json::object()).value("events_up_to_peak", -1L);
  if (events >= 0 && events < 50)
    r.flag("too few AE events",
           tag + path + ": " + std::to_string(events) + " AE events up to the peak (< 50)");
}

// The material's checks: an uncalibrated material always; a calibrated one when the seeds' mean
// peak force misses the calibration target (the calibration's own specimen, 2 %) or the test's
// peak force of another specimen by more than 10 % (a prediction of the calibrated model).
void material_flags(compare::MethodResult& r,
                    const DemMaterial&     mat,
                    const Specimen&        s,
                    double                 pmean,
                    int                    n,
                    const std::string&     path)
{
  const std::string mean = "the DEM peak force (mean of " + std::to_string(n) + " seed" +
                           (n > 1 ? "s" : "") + ") " + num(pmean) + " N";
  if (!mat.calibrated)
  {
    r.flag("uncalibrated material",
           path + ": the scene's own micro-parameters, not calibrated to this rock: " + mean +
               " against the test's " + num(s.Pmax) + " N");
    return;
  }
  const auto& c       = *mat.calibrated;
  const bool  own     = s.name == c.specimen;
  const double limit  = own ? 0.02 : 0.10;
  if (pmean > 0 && std::abs(pmean / s.Pmax - 1) > limit)
    r.flag(own ? "calibration not reproduced" : "P_max off the test",
           path + ": " + mean + " differs from the test's " + num(s.Pmax) + " N by " +
               num(100 * (pmean / s.Pmax - 1)) + " % (> " + num(100 * limit) + " %" +
               (own ? ", the calibration target" : ", a prediction of the calibrated material") +
               ")");
}

// The G-method warning's kind, for the stability table's flag column.
std::string gmethod_flag(const std::string& w)
{
  return w.find("R^2") != std::string::npos      ? "poor R^2"
         : w.find("events") != std::string::npos ? "too few AE events"
         : w.find("area") != std::string::npos   ? "fracture area"
                                                 : "G-method";
}

// One DEM run of the G-method stage and the G-method on it.
struct SeedRun
{
  long                   seed = -1;
  std::string            dir, gdir, summary_path, scene_file;
  nlohmann::json         summary;
  compare::GMethodReport gm;
  bool                   cached = false;
  double                 kic = 0, kic_u = 0; ///< plane strain, and its regression uncertainty
};

// The DEM run of one seed (the scene with the specimen, the material and the seed swapped in),
// reused from the cache when its inputs did not change, then the G-method on it.
SeedRun run_seed(const Specimen&               s,
                 const compare::MethodContext& ctx,
                 const std::string&            scene_path,
                 const std::string&            specimens_path,
                 const DemMaterial&            mat,
                 long                          seed,
                 const std::string&            given_dir)
{
  SeedRun run;
  run.seed = seed;
  if (!given_dir.empty())
  {
    run.dir    = given_dir;
    run.cached = true;
    log::info("report: DEM run of " + s.name + " given: " + given_dir);
  }
  else
  {
    const std::string scene_text =
        read_text_file(scene_path, "DEM scene") +
        (mat.calibrated ? mat.calibrated->scene_overrides() : std::string()) +
        "\n[scene]\nspecimen = " + s.name + "\nspecimens = " +
        fs::absolute(specimens_path).string() + "\nseed = " + std::to_string(seed) + "\n";
    const std::string key = fnv1a(scene_text + specimen_row(s) + version_string());
    const std::string tag = s.name + "-s" + std::to_string(seed) + "-" + key;
    run.dir               = ctx.cache_dir + "/dem-" + tag;
    run.scene_file        = ctx.cache_dir + "/scene-" + tag + ".toml";
    run.cached            = fs::exists(run.dir + "/summary.json");
    if (!run.cached)
    {
      fs::create_directories(ctx.cache_dir);
      write_file_atomic(run.scene_file, scene_text);
      log::info("report: DEM run of " + s.name + ", seed " + std::to_string(seed) + " (" +
                scene_path + ")");
      dem::RunOptions o;
      o.out_dir = run.dir;
      o.threads = ctx.threads;
      dem::run_scene(run.scene_file, o);
    }
    else
      log::info("report: DEM run of " + s.name + ", seed " + std::to_string(seed) +
                " reused from " + run.dir);
  }
  run.summary_path = run.dir + "/summary.json";
  run.summary      = nlohmann::json::parse(read_text_file(run.summary_path, "DEM summary"));
  run.seed         = run.summary.value("seed", seed);
  const auto g     = meshes::ChevronGeometry::from_notch(s.R, s.B, s.a0(), s.a1());
  compare::GMethodOptions go;
  go.E              = mat.E;
  go.nu             = mat.nu;
  go.elastic_source = mat.elastic_source;
  go.resolution     = resolution_of_run(run.dir);
  run.gm            = compare::run_gmethod(
      compare::read_ae_events(run.dir + "/ae_events.csv"),
      compare::read_energy_samples(
          run.dir + "/energy.csv", run.dir + "/force_displacement.csv", go.subtract_damping),
      g,
      go);
  // The G-method's files of a given run go to the report's folder, never into that run.
  run.gdir = given_dir.empty() ? run.dir + "/gmethod" : ctx.out_dir + "/gmethod-" + s.name;
  compare::write_gmethod_outputs(run.gm, go, g, run.gdir, "ccnbd report");
  // K = sqrt(G E'), so u_K / K = u_G / (2 G).
  const double G = run.gm.regression.G_mean;
  run.kic        = run.gm.kic_plane_strain;
  run.kic_u      = G > 0 ? 0.5 * run.kic * run.gm.regression.G_se / G : 0.0;
  return run;
}

// The DEM G-method (issues 4, 6 and 26): `seeds` packings of the scene with the specimen and
// the material swapped in, each run to post-peak and put through `ccnbd gmethod`; the cell is
// the mean K_IC over the seeds with a 95 % interval that carries the seeds' scatter and each
// run's regression uncertainty (compare::mean_interval). --dem-run NAME=DIR takes one existing
// run instead (the interval then holds its regression alone). The figures and the critical front
// of `fem_curved` come from the first seed, the scene's own.
compare::Method dem_gmethod(const std::string&                 scene_path,
                            const std::string&                 specimens_path,
                            const DemMaterial&                 mat,
                            int                                seeds,
                            std::map<std::string, std::string> given_runs)
{
  compare::Method m;
  m.key       = "g_method";
  m.label     = "DEM G-method";
  m.paper_key = "g_method";
  long base_seed = 0; // the scene is read only when some specimen runs it (not all given)
  if (fs::exists(scene_path))
  {
    ParameterSet sp = dem::scene_parameters();
    sp.parse_file(scene_path);
    base_seed = sp.integer("scene.seed");
  }
  m.source = "ccnbd dem run " + scene_path + " (specimen swapped in) with " +
             (mat.calibrated ? "the calibrated material " + mat.file
                             : std::string("the scene's own (uncalibrated) micro-parameters")) +
             ", seeds " + std::to_string(base_seed) + "-" + std::to_string(base_seed + seeds - 1) +
             ", then ccnbd gmethod with E = " + num(mat.E / 1e9) + " GPa, nu = " + num(mat.nu) +
             " (" + mat.elastic_source + "); mean over the seeds, 95 % interval";
  for (const auto& [name, dir] : given_runs)
    m.source += "; " + name + ": the given run " + dir;
  m.run = [=](const Specimen& s, const compare::MethodContext& ctx)
  {
    compare::MethodResult r;
    std::vector<SeedRun>  runs;
    const auto            given = given_runs.find(s.name);
    const int             n     = given != given_runs.end() ? 1 : seeds;
    for (int k = 0; k < n; ++k)
      runs.push_back(run_seed(s, ctx, scene_path, specimens_path, mat, base_seed + k,
                              given != given_runs.end() ? given->second : ""));
    const SeedRun& first = runs.front();
    r.cached             = std::all_of(runs.begin(), runs.end(), [](auto& x) { return x.cached; });
    r.seed               = first.seed;
    for (const auto& x : runs)
      r.compute_wall_s += x.summary.value("wall_seconds", 0.0);
    if (!first.scene_file.empty())
      r.artifacts["scene"] = first.scene_file;
    add_artifacts(r,
                  first.dir,
                  {{"parameters", "used_parameters.toml"},
                   {"summary_json", "summary.json"},
                   {"energy_csv", "energy.csv"},
                   {"ae_events_csv", "ae_events.csv"},
                   {"force_displacement_csv", "force_displacement.csv"}});
    r.artifacts["run_dir"] = first.dir;
    add_artifacts(r,
                  first.gdir,
                  {{"gmethod_json", "gmethod.json"},
                   {"fronts_csv", "fronts.csv"},
                   {"energy_area_csv", "energy_area.csv"},
                   {"critical_front_csv", "critical_front.csv"}});
    nlohmann::json      per_seed = nlohmann::json::array();
    std::vector<double> kv, ku, pv;
    for (const auto& x : runs)
    {
      const std::string tag = n > 1 ? "seed " + std::to_string(x.seed) + ": " : "";
      for (const auto& w : x.gm.warnings)
        r.flag(gmethod_flag(w), tag + x.gdir + "/gmethod.json: " + w);
      dem_run_flags(r, x.summary, x.summary_path, tag);
      const auto& reg = x.gm.regression;
      per_seed.push_back(
          {{"seed", x.seed},
           {"run_dir", x.dir},
           {"peak_force_N", x.summary.value("peak_force_N", 0.0)},
           {"G_J_per_m2", reg.G_mean},
           {"G_standard_uncertainty_J_per_m2", reg.G_se},
           {"G_sd_over_groups_J_per_m2", reg.G_sd},
           {"kic_plane_strain_Pa_sqrt_m", x.kic},
           {"kic_regression_uncertainty_Pa_sqrt_m", x.kic_u},
           {"regression_groups", reg.groups.size()},
           {"ae_events_up_to_peak",
            x.summary.value("ae", nlohmann::json::object()).value("events_up_to_peak", -1L)},
           {"ae_fraction_near_platens_at_peak",
            x.summary.value("ae", nlohmann::json::object())
                .value("fraction_near_platens_at_peak", -1.0)},
           {"wall_s", x.summary.value("wall_seconds", 0.0)},
           {"cached", x.cached}});
      pv.push_back(x.summary.value("peak_force_N", 0.0));
      if (!reg.groups.empty())
        kv.push_back(x.kic), ku.push_back(x.kic_u);
    }
    double pmean = 0;
    for (double p : pv)
      pmean += p / pv.size();
    material_flags(r, mat, s, pmean, static_cast<int>(pv.size()), first.summary_path);
    r.details = {{"run_dir", first.dir},
                 {"figures_from_seed", first.seed},
                 {"seeds", per_seed},
                 {"dem_peak_force_mean_N", pmean},
                 {"material", mat.calibrated ? mat.file : "the scene's own (uncalibrated)"},
                 {"E_Pa", mat.E},
                 {"nu", mat.nu},
                 {"dem_summary", first.summary}};
    if (kv.empty())
    {
      r.reason = "G-method regression impossible in every seed: " +
                 (first.gm.warnings.empty() ? std::string("no groups")
                                            : first.gm.warnings.front());
      return r;
    }
    const auto iv             = compare::mean_interval(kv, ku);
    r.computed                = true;
    r.kic                     = iv.mean;
    r.kic_half_width          = iv.half_width;
    r.details["kic_interval"] = {{"n_seeds", iv.n},
                                 {"level", iv.level},
                                 {"lo_Pa_sqrt_m", iv.lo()},
                                 {"hi_Pa_sqrt_m", iv.hi()},
                                 {"half_width_Pa_sqrt_m", iv.half_width},
                                 {"sd_over_seeds_Pa_sqrt_m", iv.sd},
                                 {"u_seed_Pa_sqrt_m", iv.u_seed},
                                 {"u_regression_Pa_sqrt_m", iv.u_reg},
                                 {"u_Pa_sqrt_m", iv.u},
                                 {"effective_dof", std::isinf(iv.dof) ? -1.0 : iv.dof},
                                 {"rule", "mean of the seeds' plane-strain K_IC; u^2 = s^2/n + "
                                          "sum u_i^2/n^2 (u_i: each run's regression, nested "
                                          "groups fully correlated); t with Welch-Satterthwaite "
                                          "degrees of freedom (compare/stats.hpp)"}};
    if (static_cast<int>(kv.size()) < n)
      r.flag("seed without regression", std::to_string(n - kv.size()) + " of " +
                                            std::to_string(n) +
                                            " seeds gave no G-method regression (per seed in "
                                            "results.json); the mean is over the others");
    return r;
  };
  return m;
}

// The STCA result of a `ccnbd ystar` output folder (ystar.json, front_K.csv): Y*_min of the
// energy definition, Eq. 1, and the flags of the crack lengths near alpha_m.
compare::MethodResult stca_from_dir(const Specimen& s, const std::string& dir)
{
  const std::string     path = dir + "/ystar.json";
  const auto            j    = nlohmann::json::parse(read_text_file(path, "FEM Y* result"));
  const auto&           e    = j.at("minima").at("energy");
  compare::MethodResult res;
  res.computed       = true;
  res.ystar          = e.at("ymin").get<double>();
  res.kic            = compare::kic_from_ystar(s.Pmax, s.B, s.D(), res.ystar);
  res.compute_wall_s = j.value("wall_s", 0.0);
  const double am    = e.at("alpha_m").get<double>();
  if (!e.value("fitted", false))
    res.flag("alpha_m at range edge",
             path + ": the minimum of Y*(alpha) is at the edge of the sampled alpha range");
  for (const auto& p : j.value("curve", nlohmann::json::array()))
  {
    const double a = p.value("alpha", 0.0);
    if (std::abs(a - am) >= 0.05)
      continue;
    if (!p.value("converged", true))
      res.flag("unconverged solve",
               path + ": alpha " + num(a) + ": the linear solver did not converge");
    for (const auto& f : p.value("flags", std::vector<std::string>{}))
      res.flag(f.substr(0, f.find(':')), path + ": alpha " + num(a) + ": " + f);
  }
  res.details = {{"ymin", res.ystar}, {"alpha_m", am}, {"definition", "energy"}, {"run_dir", dir}};
  for (const char* d : {"mid", "meanK", "compliance"})
    if (j["minima"].contains(d))
      res.details[std::string("ymin_") + d] = j["minima"][d].value("ymin", 0.0);
  add_artifacts(res,
                dir,
                {{"ystar_json", "ystar.json"},
                 {"front_K_csv", "front_K.csv"},
                 {"parameters", "parameters.toml"}});
  res.artifacts["run_dir"] = dir;
  return res;
}

// Our FEM under the straight-through crack assumption (issue 10): Y*(alpha) at the default level,
// Y*_min (energy-averaged, the definition of STCA calibrations) from the fitted minimum, Eq. 1.
// Cached by the used parameters, the specimen row and the toolkit version; --fem-run NAME=DIR
// takes a `ccnbd ystar` output instead.
compare::Method fem_stca(std::map<std::string, std::string> given_runs)
{
  compare::Method m;
  m.key    = "fem_stca";
  m.label  = "our FEM, STCA Y*_min";
  m.source = "ccnbd ystar at the default level (P2, 1/8 model, Hertz load patch, energy-averaged "
             "Y* along the front, fitted minimum), then Eq. 1";
  m.run    = [=](const Specimen& s, const compare::MethodContext& ctx)
  {
    if (const auto it = given_runs.find(s.name); it != given_runs.end())
    {
      log::info("report: FEM Y* of " + s.name + " given: " + it->second);
      auto r   = stca_from_dir(s, it->second);
      r.cached = true;
      return r;
    }
    fem::ensure_mpi();
    ParameterSet      fp = fem::ystar_parameters();
    ParameterSet      mp = fem::ystar_mesh_parameters();
    const std::string key =
        fnv1a(fp.to_string() + mp.to_string() + specimen_row(s) + version_string());
    const std::string dir    = ctx.cache_dir + "/ystar-" + s.name + "-" + key;
    const bool        cached = fs::exists(dir + "/ystar.json") && fs::exists(dir + "/front_K.csv");
    if (cached)
      log::info("report: FEM Y* of " + s.name + " reused from " + dir);
    else
    {
      log::info("report: FEM Y*(alpha) of " + s.name);
      const auto r = fem::compute_ystar(s, fp, mp, dir + "/meshes");
      write_file_atomic(dir + "/front_K.csv", fem::front_csv(r));
      write_json_summary(dir + "/ystar.json", fem::to_json(r), "ccnbd report");
    }
    if (!fs::exists(dir + "/parameters.toml")) // the key covers them: same key, same text
      write_file_atomic(dir + "/parameters.toml", fp.to_string() + "\n" + mp.to_string());
    auto r   = stca_from_dir(s, dir);
    r.cached = cached;
    return r;
  };
  return m;
}

// NAME=DIR pairs of --dem-run / --fem-run: every NAME a specimen of the file, every DIR a folder.
std::map<std::string, std::string> runs_by_specimen(const std::vector<std::string>& pairs,
                                                    const SpecimenSet&              set,
                                                    const std::string&              opt,
                                                    const std::string&              needed_file)
{
  std::map<std::string, std::string> m;
  for (const auto& p : pairs)
  {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size())
      throw InputError(opt + ": '" + p + "': expected SPECIMEN=DIR");
    const std::string name = p.substr(0, eq), dir = p.substr(eq + 1);
    const bool        known = std::any_of(set.specimens.begin(),
                                   set.specimens.end(),
                                   [&](const Specimen& s) { return s.name == name; });
    if (!known)
      throw InputError(opt + ": specimen '" + name + "' is not in " + set.path);
    if (!fs::exists(dir + "/" + needed_file))
      throw InputError(opt + ": " + dir + "/" + needed_file + " does not exist");
    m[name] = dir;
  }
  return m;
}

// The G-method's material: "none" keeps the scene's own micro-parameters, with the paper's UCS
// E and nu for Eq. 3 (as the report did before calibration); a calibrated material must have
// been calibrated on the scene (InputError naming both otherwise) and brings its own E and nu,
// those its UCS run reached (the calibration's targets when they were targets).
DemMaterial dem_material(const std::string&    file,
                         const std::string&    scene,
                         const ReferenceValue& E,
                         const ReferenceValue& nu)
{
  DemMaterial m;
  if (file == "none")
  {
    m.E              = E.value;
    m.nu             = nu.value;
    m.elastic_source = "the paper's UCS values, " + E.source;
    return m;
  }
  if (!fs::exists(file))
    throw InputError("--dem-material: " + file + " does not exist (give a file written by "
                     "`ccnbd dem calibrate --material-out`, or 'none')");
  m.file       = file;
  m.calibrated = dem::read_calibrated_material(file);
  dem::check_material_fits_scene(*m.calibrated, scene);
  const auto& c = *m.calibrated;
  if (!(c.youngs_modulus > 0) || !(c.poisson_ratio > 0 && c.poisson_ratio < 0.5))
    throw InputError(file + ": the calibration's UCS run gave no E and nu (reached_youngs_modulus "
                     "= " + num(c.youngs_modulus) + ", reached_poisson_ratio = " +
                     num(c.poisson_ratio) + "): calibrate with a modulus scene");
  m.E              = c.youngs_modulus;
  m.nu             = c.poisson_ratio;
  m.elastic_source = "the calibrated material's own UCS run (" + c.modulus_scene + "): E " +
                     (c.target_youngs_modulus > 0 ? "calibrated to " + num(c.target_youngs_modulus / 1e9) + " GPa" : "not a target") +
                     ", nu " + (c.target_poisson_ratio > 0 ? "calibrated to " + num(c.target_poisson_ratio) : "not a target");
  return m;
}

void add_report(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string              specimens, out = "out/report", reference, isrm_validity;
    std::string              dem_scene    = "data/scenes/ccnbd-c8-coarse-jaws.toml";
    std::string              dem_material = "data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml";
    int                      dem_seeds    = 5;
    std::vector<std::string> methods   = {
          "isrm", "wang2013", "fem_stca", "g_method", "fem_curved", "fem_isok", "cohesive"};
    std::vector<std::string> dem_runs, fem_runs;
    std::string              fem_convergence, dem_resolution;
    int                      threads = 1, jobs = 2;
    bool                     no_png  = false;
    std::string              worker;
    std::vector<std::string>    curved_sets;
    report_stage::IsoKLevel     isok;
    report_stage::CohesiveLevel cohesive;
    double                      sigma_t_MPa = 8;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "report",
      "The comparison report: K_IC of every specimen by every method (ISRM and Wang et al. Y* from "
      "the specimen file, our FEM under STCA and with curved fronts, the DEM G-method, the "
      "cohesive model) against the SCB reference; writes report.html, report.md, results.json, "
      "the figures (SVG, PNG with rsvg-convert) and the CSV behind every figure.");
  cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file (lengths in mm, load in N)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "output directory")->capture_default_str();
  cmd->add_option("--reference",
                  opt->reference,
                  "reference values (quantity,value,unit,source); default: data/reference-kic.csv "
                  "next to the specimen file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--isrm-validity",
                  opt->isrm_validity,
                  "geometric validity range of the ISRM Y* table (docs/report.md); default: "
                  "isrm-ccnbd-validity.csv next to the specimen file, if there")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-scene",
                  opt->dem_scene,
                  "DEM scene for the G-method (the specimen is swapped in per row)")
      ->capture_default_str()
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-material",
                  opt->dem_material,
                  "calibrated DEM material (`ccnbd dem calibrate --material-out`), refused unless "
                  "it was calibrated on --dem-scene; 'none': the scene's own micro-parameters "
                  "(uncalibrated, flagged)")
      ->capture_default_str();
  cmd->add_option("--dem-seeds",
                  opt->dem_seeds,
                  "packing seeds of the G-method per specimen (the scene's seed and the next "
                  "ones): the cell is their mean K_IC with a 95 % interval")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--methods",
                  opt->methods,
                  "methods to run, in this order (a method may use the results of earlier ones): "
                  "the Y* columns of the file (isrm, wang2013, ...), fem_stca, g_method, "
                  "fem_curved, fem_isok, cohesive")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--dem-run",
                  opt->dem_runs,
                  "SPECIMEN=DIR: use this `ccnbd dem run` output instead of running the scene")
      ->delimiter(',');
  cmd->add_option("--fem-run",
                  opt->fem_runs,
                  "SPECIMEN=DIR: use this `ccnbd ystar` output (ystar.json, front_K.csv) instead "
                  "of computing Y*")
      ->delimiter(',');
  cmd->add_option("--fem-convergence",
                  opt->fem_convergence,
                  "convergence.csv of `ccnbd ystar --convergence` (speed-accuracy chart)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-resolution",
                  opt->dem_resolution,
                  "study_runs.csv (or study_levels.csv) of `ccnbd gmethod study` (DEM "
                  "speed-accuracy chart: K_IC +- SD against wall time per level)")
      ->check(CLI::ExistingFile);
  cmd->add_flag(
      "--no-png", opt->no_png, "no PNG copies of the figures (default: with rsvg-convert)");
  cmd->add_option("--threads", opt->threads, "threads of each DEM run")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--jobs",
                  opt->jobs,
                  "specimens whose stages run at the same time, each in its own process (same "
                  "results whatever the number)")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--worker", opt->worker, "internal (--jobs): run the stages of this specimen "
                                           "into the cache and write nothing else")
      ->group("");
  cmd->add_option("--curved-set", opt->curved_sets,
                  "fem_curved stage: key=value of `ccnbd front ystar` (front.*, mesh.*)");
  cmd->add_option("--isok-areas", opt->isok.n_areas, "iso-K stage: crack areas of the family")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  cmd->add_option("--isok-spacing",
                  opt->isok.spacing,
                  "iso-K stage: spacing of the areas in alpha of the equal-area straight front, "
                  "centred on the STCA alpha_m")
      ->capture_default_str()
      ->check(CLI::Range(0.005, 0.2));
  cmd->add_option("--isok-set", opt->isok.sets,
                  "iso-K stage: key=value of `ccnbd front isok` (isok.*, front.*, mesh.*)");
  cmd->add_option("--cohesive-sigma-t-MPa",
                  opt->sigma_t_MPa,
                  "cohesive stage: the ASSUMED tensile strength of the rock (no sourced value; "
                  "K_IC,CZM depends on it, docs/report.md)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 100.0));
  cmd->add_option("--cohesive-set", opt->cohesive.sets,
                  "cohesive stage: key=value of `ccnbd cohesive` (cohesive.*, control.*, mesh.*)");
  cmd->callback(
      [opt, &common]
      {
        // Everything that can be wrong with the input is checked before anything is written.
        const auto set = read_specimens(opt->specimens);
        const auto ref_path =
            opt->reference.empty()
                ? (fs::path(opt->specimens).parent_path() / "reference-kic.csv").string()
                : opt->reference;
        const auto refs = read_reference_values(ref_path);
        const auto it   = refs.find("kic_scb_dazhou_mean");
        if (it == refs.end())
          throw InputError(ref_path +
                           ": no quantity 'kic_scb_dazhou_mean' (the SCB reference K_IC)");
        // E and nu of the DEM material: our UCS scene is not calibrated yet, so the paper's UCS
        // values (Sect. 4.1) are used, and the report says so.
        const auto E_ref = refs.find("dem_E_ucs"), nu_ref = refs.find("dem_nu_ucs");
        if (E_ref == refs.end() || nu_ref == refs.end())
          throw InputError(ref_path + ": no quantities 'dem_E_ucs' and 'dem_nu_ucs'");
        const auto dem_runs = runs_by_specimen(opt->dem_runs, set, "--dem-run", "summary.json");
        const auto fem_runs = runs_by_specimen(opt->fem_runs, set, "--fem-run", "ystar.json");
        // The study files of the speed-accuracy charts: a bad one stops here, not after the runs.
        auto check_study = [](const std::string& file, const char* option, auto figure)
        {
          if (file.empty())
            return;
          try
          {
            (void)figure(file);
          }
          catch (const InputError& e)
          {
            throw InputError(std::string(option) + ": " + e.what());
          }
        };
        check_study(opt->fem_convergence, "--fem-convergence", compare::fem_convergence_figure);
        check_study(opt->dem_resolution,
                    "--dem-resolution",
                    [](const std::string& f) { return compare::dem_resolution_figure(f); });

        // The ISRM table's validity range: specimens outside it are flagged, not refused.
        std::map<std::string, compare::ValidityRange> validity;
        const auto validity_path =
            opt->isrm_validity.empty()
                ? (fs::path(opt->specimens).parent_path() / "isrm-ccnbd-validity.csv").string()
                : opt->isrm_validity;
        if (!opt->isrm_validity.empty() || fs::exists(validity_path))
          validity["isrm"] = compare::read_validity_range(validity_path);
        // The DEM scene and material are read (and checked) only when a G-method run is due.
        const bool needs_dem =
            std::find(opt->methods.begin(), opt->methods.end(), "g_method") !=
                opt->methods.end() &&
            dem_runs.size() < set.specimens.size();
        if (needs_dem && !fs::exists(opt->dem_scene))
          throw InputError("--dem-scene: " + opt->dem_scene + " does not exist");
        if (!needs_dem)
          opt->dem_material = "none"; // given runs: their own material, the paper's E and nu
        std::vector<compare::Method> all = compare::file_ystar_methods(set, validity);
        all.push_back(fem_stca(fem_runs));
        all.push_back(dem_gmethod(opt->dem_scene,
                                  opt->specimens,
                                  dem_material(opt->dem_material,
                                               opt->dem_scene, E_ref->second, nu_ref->second),
                                  opt->dem_seeds,
                                  dem_runs));
        // Plug points (docs/report.md): replace a pending method by its run function.
        all.push_back(report_stage::fem_curved_stage(opt->curved_sets));
        opt->cohesive.sigma_t_Pa = 1e6 * opt->sigma_t_MPa;
        report_stage::check_levels(opt->curved_sets, opt->isok, opt->cohesive); // bad --*-set: error, nothing written
        all.push_back(report_stage::fem_isok_stage(opt->isok));
        opt->cohesive.E              = E_ref->second.value;
        opt->cohesive.nu             = nu_ref->second.value;
        opt->cohesive.elastic_source = "the paper's UCS values, " + E_ref->second.source;
        all.push_back(report_stage::cohesive_stage(opt->cohesive));
        std::vector<compare::Method> methods;
        for (const auto& key : opt->methods)
        {
          const auto m =
              std::find_if(all.begin(), all.end(), [&](auto& x) { return x.key == key; });
          if (m == all.end())
          {
            std::string valid;
            for (const auto& x : all)
              valid += (valid.empty() ? "" : ", ") + x.key;
            throw InputError("--methods: unknown method '" + key + "' (valid: " + valid + ")");
          }
          methods.push_back(*m);
        }
        compare::MethodContext ctx;
        ctx.out_dir   = opt->out;
        ctx.cache_dir = opt->out + "/cache";
        ctx.threads   = opt->threads;
        if (!opt->worker.empty()) // one specimen's stages into the cache (--jobs), nothing else
        {
          SpecimenSet one = set;
          one.specimens.clear();
          for (const auto& s : set.specimens)
            if (s.name == opt->worker)
              one.specimens.push_back(s);
          if (one.specimens.empty())
            throw InputError("--worker: specimen '" + opt->worker + "' is not in " + set.path);
          compare::build_report(one, methods, it->second.value, it->second.source, ctx);
          return;
        }
        if (opt->jobs > 1 && set.specimens.size() > 1)
        {
          std::vector<std::string> names;
          for (const auto& s : set.specimens)
            names.push_back(s.name);
          log::info("report: the stages of " + std::to_string(names.size()) + " specimens in " +
                    std::to_string(opt->jobs) + " worker processes");
          for (const auto& f : report_stage::run_report_workers(names, opt->jobs))
            log::warning("report: the worker of " + f +
                         " failed; its missing stages run again in this process");
        }
        auto report = compare::build_report(set, methods, it->second.value, it->second.source, ctx);
        report.machine = compare::this_machine(fem::backend_versions());
        report.inputs  = {{"specimen file", fs::absolute(opt->specimens).string()},
                          {"reference values", fs::absolute(ref_path).string()}};
        if (validity.count("isrm"))
          report.inputs.push_back(
              {"ISRM validity range", fs::absolute(validity["isrm"].path).string()});
        if (std::find(opt->methods.begin(), opt->methods.end(), "g_method") != opt->methods.end())
        {
          report.inputs.push_back({"DEM scene", fs::absolute(opt->dem_scene).string()});
          if (opt->dem_material != "none")
            report.inputs.push_back({"DEM material", fs::absolute(opt->dem_material).string()});
        }
        if (!opt->fem_convergence.empty())
          report.inputs.push_back({"FEM convergence study", fs::absolute(opt->fem_convergence).string()});
        if (!opt->dem_resolution.empty())
          report.inputs.push_back({"DEM resolution study", fs::absolute(opt->dem_resolution).string()});
        log::info("report: figures");
        report.figures =
            compare::report_figures(report, {opt->fem_convergence, opt->dem_resolution});
        compare::write_report(report, opt->out, common.command_line, !opt->no_png);
        log::info("wrote " + opt->out + "/report.html, report.md, results.json");
      });
}
} // namespace

static const Registrar registrar("90-report", add_report);
} // namespace ccnbd::cli
