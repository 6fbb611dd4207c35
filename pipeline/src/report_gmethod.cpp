// The DEM G-method stage of `ccnbd report` (issues 4, 6 and 26; docs/report.md "The DEM
// material and the seeds"): the material (calibrated or the scene's own), the runs of the
// packing seeds, the G-method on each, the cell's mean K_IC with its 95 % interval, and the flags.
#include "ccnbd/pipeline/dem_resolution.hpp"
#include "ccnbd/core/dem_run_contract.hpp"
#include "ccnbd/pipeline/report_stages.hpp"

#include "ccnbd/compare/gmethod_decomposition.hpp"
#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/compare/stats.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/scene.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace ccnbd::pipeline::report_stage
{
namespace
{
namespace fs = std::filesystem;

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
           tag + path + ": energy books close only to " + format_g(100 * imb, 4) +
               " % of the boundary work (> 2 %)");
  const double dt  = summary.value(dem_run::key::time_step, 0.0),
               dtc = summary.value(dem_run::key::critical_time_step, 0.0);
  if (dt > 0 && dtc > 0 && dt > dtc)
    r.flag("unstable DEM step",
           tag + path + ": time step " + format_g(dt, 4) + " s above the critical " + format_g(dtc, 4) + " s");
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
                           (n > 1 ? "s" : "") + ") " + format_g(pmean, 4) + " N";
  if (!mat.calibrated)
  {
    r.flag("uncalibrated material",
           path + ": the scene's own micro-parameters, not calibrated to this rock: " + mean +
               " against the test's " + format_g(s.Pmax, 4) + " N");
    return;
  }
  const auto& c       = *mat.calibrated;
  const bool  own     = s.name == c.specimen;
  const double limit  = own ? 0.02 : 0.10;
  if (pmean > 0 && std::abs(pmean / s.Pmax - 1) > limit)
    r.flag(own ? "calibration not reproduced" : "P_max off the test",
           path + ": " + mean + " differs from the test's " + format_g(s.Pmax, 4) + " N by " +
               format_g(100 * (pmean / s.Pmax - 1), 4) + " % (> " + format_g(100 * limit, 4) + " %" +
               (own ? ", the calibration target" : ", a prediction of the calibrated material") +
               ")");
}

// The G-method warning's kind, for the stability table's flag column.
// (gmethod.cpp, gmethod_run.cpp): "the outline area fell ... as events arrived" is about the
// area, not the count of events, so the count is matched by its own words.
std::string gmethod_flag(const std::string& w)
{
  return w.find("R^2") != std::string::npos                 ? "poor R^2"
         : w.find("too few AE events") != std::string::npos ? "too few AE events"
         : w.find("area") != std::string::npos              ? "fracture area"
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
  double                 kic_other_damping = 0, G_other_damping = 0; ///< the other E_d choice
  /// the parts against LEFM (compare/gmethod_decomposition.hpp); has_parts false without the
  /// run's particle radius
  compare::GMethodDecomposition parts;
  bool                          has_parts = false;
};

// The measured parts of one run (null without them): off-plane breaks, the R-curve windows, the
// bond energy per area, the clean-cut G of the packing.
nlohmann::json parts_json(const SeedRun& x)
{
  if (!x.has_parts)
    return nullptr;
  const auto& p = x.parts;
  return {{"off_plane_distance_m", p.off_plane_distance},
          {"up_to_step", p.up_to_step},
          {"events", p.events},
          {"events_off_plane", p.events_off_plane},
          {"off_plane_count_fraction", p.off_plane_count_fraction},
          {"off_plane_energy_fraction", p.off_plane_energy_fraction},
          {"bond_energy_J", p.bond_energy},
          {"bond_energy_per_area_J_per_m2", p.bond_energy_per_area},
          {"r_curve_window_area_m2", p.window_area},
          {"r_curve_window_G_J_per_m2", p.window_G},
          {"r_curve_ratio_last_over_first", p.r_curve_ratio},
          {"r_curve_peak_window", p.peak_window},
          {"G_J_per_m2", x.gm.regression.G_mean},
          {"G_with_damping_work_J_per_m2", x.G_other_damping},
          {"rule", "events and bond energy up to the widest regression group's last sample; "
                   "off-plane: |y| beyond two mean particle diameters; R-curve: least-squares "
                   "dE_s/dA in 4 windows of equal area growth from the first crack to the run's "
                   "end (compare/gmethod_decomposition.hpp)"}};
}

// A DEM run of the report's cache: the scene text in cache/scene-<tag>.toml, its run in
// cache/dem-<tag>, run only when that folder holds no summary.json (`what` names it in the log).
struct CachedRun
{
  std::string dir, scene_file;
  bool        cached = false;
};

CachedRun cached_dem_run(const std::string& scene_text,
                         const std::string& cache_dir,
                         const std::string& tag,
                         int                threads,
                         const std::string& what)
{
  CachedRun run{cache_dir + "/dem-" + tag, cache_dir + "/scene-" + tag + ".toml"};
  run.cached = fs::exists(dem_run::path(run.dir, dem_run::summary_json));
  if (run.cached)
  {
    log::info("report: " + what + " reused from " + run.dir);
    return run;
  }
  fs::create_directories(cache_dir);
  write_file_atomic(run.scene_file, scene_text);
  log::info("report: " + what + " (" + run.scene_file + ")");
  dem::RunOptions o;
  o.out_dir = run.dir;
  o.threads = threads;
  dem::run_scene(run.scene_file, o);
  return run;
}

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
    const auto        c   = cached_dem_run(scene_text, ctx.cache_dir,
                                  s.name + "-s" + std::to_string(seed) + "-" + key, ctx.threads,
                                  "DEM run of " + s.name + ", seed " + std::to_string(seed));
    run.dir               = c.dir;
    run.scene_file        = c.scene_file;
    run.cached            = c.cached;
  }
  run.summary_path = dem_run::path(run.dir, dem_run::summary_json);
  run.summary      = nlohmann::json::parse(read_text_file(run.summary_path, "DEM summary"));
  run.seed         = run.summary.value("seed", seed);
  const auto g     = meshes::ChevronGeometry::of(s);
  compare::GMethodOptions go;
  go.E              = mat.E;
  go.nu             = mat.nu;
  go.elastic_source = mat.elastic_source;
  go.resolution     = resolution_of_run(run.dir);
  const auto events = compare::read_ae_events(dem_run::path(run.dir, dem_run::ae_events_csv));
  const auto energy = [&](bool subtract_damping) {
    return compare::read_energy_samples(
        dem_run::path(run.dir, dem_run::energy_csv), dem_run::path(run.dir, dem_run::force_displacement_csv), subtract_damping);
  };
  run.gm = compare::run_gmethod(events, energy(go.subtract_damping), g, go);
  // The modelling choice the G-method's K_IC depends on most: whether the work of the DEM's
  // numerical damping counts as fracture energy (the paper's Eq. 8 has no damping term). The
  // cell uses E_s without it; the other choice is kept beside it (docs/gmethod.md).
  compare::GMethodOptions other = go;
  other.subtract_damping        = !go.subtract_damping;
  const auto alt                = compare::run_gmethod(events, energy(other.subtract_damping), g, other);
  run.kic_other_damping         = alt.kic_plane_strain;
  run.G_other_damping           = alt.regression.G_mean;
  // Issue 26, item 5: the parts of the difference to LEFM that the run itself measures. A break
  // is off the crack plane beyond two mean particle diameters (the main crack meanders by about
  // one).
  if (go.resolution.is_object() && go.resolution.value("radius_mean_m", 0.0) > 0)
  {
    run.parts = compare::decompose_gmethod(events, run.gm, 4 * go.resolution["radius_mean_m"].get<double>());
    run.has_parts = true;
  }
  // The G-method's files of a given run go to the report's folder, never into that run.
  run.gdir = given_dir.empty() ? run.dir + "/gmethod" : ctx.out_dir + "/gmethod-" + s.name;
  compare::write_gmethod_outputs(run.gm, go, g, run.gdir, "ccnbd report");
  // K = sqrt(G E'), so u_K / K = u_G / (2 G).
  const double G = run.gm.regression.G_mean;
  run.kic        = run.gm.kic_plane_strain;
  run.kic_u      = G > 0 ? 0.5 * run.kic * run.gm.regression.G_se / G : 0.0;
  return run;
}

} // namespace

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
                     "= " + format_g(c.youngs_modulus, 4) + ", reached_poisson_ratio = " +
                     format_g(c.poisson_ratio, 4) + "): calibrate with a modulus scene");
  m.E              = c.youngs_modulus;
  m.nu             = c.poisson_ratio;
  m.elastic_source = "the calibrated material's own UCS run (" + c.modulus_scene + "): E " +
                     (c.target_youngs_modulus > 0 ? "calibrated to " + format_g(c.target_youngs_modulus / 1e9, 4) + " GPa" : "not a target") +
                     ", nu " + (c.target_poisson_ratio > 0 ? "calibrated to " + format_g(c.target_poisson_ratio, 4) : "not a target");
  return m;
}

// Issue 26, item 8: the cohesive model's tensile strength from the DEM material itself. The
// Brazilian disc is the report's scene with the notch left out (shape = brazilian), so it has
// the particle sizes, band, jaws and calibrated micro-parameters of the G-method's runs.
BrazilianStrength dem_brazilian_strength(const std::string& scene_path,
                                         const DemMaterial& mat,
                                         const std::string& cache_dir,
                                         int                threads)
{
  ParameterSet p = dem::scene_parameters();
  p.parse_file(scene_path);
  fs::path sp = p.text("scene.specimens"); // relative to the scene's folder, as read_scene takes it
  if (sp.is_relative())
    sp = fs::absolute(fs::path(scene_path).parent_path() / sp).lexically_normal();
  const std::string text = read_text_file(scene_path, "DEM scene") +
                           (mat.calibrated ? mat.calibrated->scene_overrides() : std::string()) +
                           "\n[scene]\nshape = brazilian\nspecimens = " + sp.string() +
                           "\n[run]\nsnapshots = no\n";
  const auto run = cached_dem_run(text, cache_dir, "brazilian-" + fnv1a(text + version_string()),
                                  threads, "DEM Brazilian test of the material");
  BrazilianStrength b;
  b.run_dir     = run.dir;
  const auto sc = dem::read_scene(run.scene_file);
  const auto j  = nlohmann::json::parse(read_text_file(dem_run::path(b.run_dir, dem_run::summary_json), "DEM summary"));
  b.peak_force  = j.at(dem_run::key::peak_force).get<double>();
  b.seed        = j.value("seed", -1L);
  b.D           = 2 * sc.R;
  b.B           = sc.B;
  b.sigma_t     = 2 * b.peak_force / (M_PI * b.D * b.B);
  return b;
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
  long        base_seed = 0; // the scene is read only when some specimen runs it (not all given)
  std::string load_model;
  if (fs::exists(scene_path))
  {
    ParameterSet sp = dem::scene_parameters();
    sp.parse_file(scene_path);
    base_seed       = sp.integer("scene.seed");
    const double jr = sp.real("platen.jaw_radius_ratio"), fw = sp.real("platen.flat_width");
    load_model      = jr > 1 ? "curved jaws of " + format_g(jr, 4) +
                                   " R (not the ISRM method's flat platens; chosen by "
                                   "measurement, docs/dem-calibration.md \"The load model\")"
                    : fw > 0 ? "rigid flat walls on loading flats " + format_g(1e3 * fw, 4) + " mm wide"
                             : "rigid flat walls on the round disc";
  }
  std::string material = "the scene's own (uncalibrated) micro-parameters";
  if (mat.calibrated)
  {
    const auto& c = *mat.calibrated;
    const auto  target = [](const char* what, double t, double v, double e, const char* unit,
                           double scale)
    {
      return t > 0 ? std::string(what) + " " + format_g(t / scale, 4) + unit + " reached " +
                         format_g(v / scale, 4) + unit + " (" + format_g(100 * e, 4) + " %)"
                   : std::string(what) + " not a target";
    };
    material = "the calibrated material " + mat.file + " (" +
               target("P_max of ", c.target_peak_force, c.peak_force, c.error_peak_force, " N",
                      1) +
               " for " + c.specimen + ", the mean of " + std::to_string(c.seeds_strength) +
               " seed" + (c.seeds_strength > 1 ? "s" : "") + "; " +
               target("E", c.target_youngs_modulus, c.youngs_modulus, c.error_youngs_modulus,
                      " GPa", 1e9) +
               "; " +
               target("nu", c.target_poisson_ratio, c.poisson_ratio, c.error_poisson_ratio, "",
                      1) +
               "; tolerance " + format_g(100 * c.tolerance, 4) + " %, " + std::to_string(c.iterations) +
               " iteration" + (c.iterations > 1 ? "s" : "") + ")";
  }
  m.source = "ccnbd dem run " + scene_path + " (specimen swapped in; load model: " +
             (load_model.empty() ? std::string("not read") : load_model) + ") with " + material +
             ", seeds " + std::to_string(base_seed) + "-" + std::to_string(base_seed + seeds - 1) +
             ", then ccnbd gmethod with E = " + format_g(mat.E / 1e9, 4) + " GPa, nu = " + format_g(mat.nu, 4) +
             " (" + mat.elastic_source + "), E_s without the damping work; mean over the "
             "seeds, 95 % interval";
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
                  {{"parameters", dem_run::used_parameters},
                   {"summary_json", dem_run::summary_json},
                   {"energy_csv", dem_run::energy_csv},
                   {"ae_events_csv", dem_run::ae_events_csv},
                   {"force_displacement_csv", dem_run::force_displacement_csv}});
    r.artifacts["run_dir"] = first.dir;
    add_artifacts(r,
                  first.gdir,
                  {{"gmethod_json", dem_run::gmethod_json},
                   {"fronts_csv", dem_run::fronts_csv},
                   {"energy_area_csv", dem_run::energy_area_csv},
                   {"critical_front_csv", dem_run::critical_front_csv}});
    nlohmann::json      per_seed = nlohmann::json::array();
    std::vector<double> kv, ku, pv, kd;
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
           {"peak_force_N", x.summary.value(dem_run::key::peak_force, 0.0)},
           {"G_J_per_m2", reg.G_mean},
           {"G_standard_uncertainty_J_per_m2", reg.G_se},
           {"G_sd_over_groups_J_per_m2", reg.G_sd},
           {"kic_plane_strain_Pa_sqrt_m", x.kic},
           {"kic_regression_uncertainty_Pa_sqrt_m", x.kic_u},
           {"damping_work_in_E_s", false},
           {"G_with_damping_work_J_per_m2", x.G_other_damping},
           {"kic_with_damping_work_Pa_sqrt_m", x.kic_other_damping},
           {"regression_groups", reg.groups.size()},
           {"ae_events_up_to_peak",
            x.summary.value("ae", nlohmann::json::object()).value("events_up_to_peak", -1L)},
           {"ae_fraction_near_platens_at_peak",
            x.summary.value("ae", nlohmann::json::object())
                .value("fraction_near_platens_at_peak", -1.0)},
           {"peak_alpha_equivalent", x.gm.peak_alpha_equivalent},
           {"parts", parts_json(x)},
           {"wall_s", x.summary.value("wall_seconds", 0.0)},
           {"cached", x.cached}});
      pv.push_back(x.summary.value(dem_run::key::peak_force, 0.0));
      if (!reg.groups.empty())
        kv.push_back(x.kic), ku.push_back(x.kic_u), kd.push_back(x.kic_other_damping);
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
    // The same mean and interval with the damping work counted in E_s (the other choice).
    const auto ivd = compare::mean_interval(kd, std::vector<double>(kd.size(), 0.0));
    r.details["kic_with_damping_work"] = {{"mean_Pa_sqrt_m", ivd.mean},
                                          {"half_width_Pa_sqrt_m", ivd.half_width},
                                          {"note", "E_s with the damping work E_d counted as "
                                                   "fracture energy; t interval over the seeds "
                                                   "only"}};
    if (static_cast<int>(kv.size()) < n)
      r.flag("seed without regression", std::to_string(n - kv.size()) + " of " +
                                            std::to_string(n) +
                                            " seeds gave no G-method regression (per seed in "
                                            "results.json); the mean is over the others");
    return r;
  };
  return m;
}
} // namespace ccnbd::pipeline::report_stage
