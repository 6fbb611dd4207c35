// ccnbd report: the comparison report for a set of CCNBD specimens.
#include "commands.hpp"

#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/compare/report.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/dem/run.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/reference.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ccnbd::cli
{
namespace
{
// A method of the comparison that this build cannot run yet: its cells say so, with the reason.
compare::Method pending(const std::string& key, const std::string& label, const std::string& why,
                        const std::string& paper_key = "")
{
  compare::Method m;
  m.key       = key;
  m.label     = label;
  m.source    = why;
  m.paper_key = paper_key;
  m.run       = [why](const Specimen&) {
    compare::MethodResult r;
    r.reason = why;
    return r;
  };
  return m;
}

// FNV-1a, for cache keys: the same inputs give the same folder name.
std::string fnv1a(const std::string& text)
{
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text)
    h = (h ^ c) * 1099511628211ull;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// The DEM G-method (issues 4 and 6): the scene of the specimen (the given scene with the
// specimen swapped in), run to post-peak, then `ccnbd gmethod` on its output. A run whose
// inputs (scene text, specimen row, toolkit version) did not change is reused from the cache.
compare::Method dem_gmethod(const std::string& scene_path, const std::string& specimens_path,
                            const std::string& cache_dir, double E, double nu,
                            const std::string& elastic_source, int threads)
{
  compare::Method m;
  m.key       = "g_method";
  m.label     = "DEM G-method";
  m.paper_key = "g_method";
  m.source    = "ccnbd dem run " + scene_path + " (specimen swapped in), then ccnbd gmethod with E = " +
             std::to_string(E / 1e9) + " GPa, nu = " + std::to_string(nu) + " (" + elastic_source +
             ")";
  m.run = [=](const Specimen& s) {
    const std::string scene_text = read_text_file(scene_path, "DEM scene") + "\n[scene]\nspecimen = " + s.name +
                                   "\nspecimens = " +
                                   std::filesystem::absolute(specimens_path).string() + "\n";
    std::ostringstream row;
    row.precision(17);
    row << s.R << s.B << s.alpha0 << s.alpha1 << s.Pmax;
    const std::string key = fnv1a(scene_text + row.str() + version_string());
    const std::string dir = cache_dir + "/dem-" + s.name + "-" + key;
    const std::string summary_path = dir + "/summary.json";
    compare::MethodResult r;
    if (!std::filesystem::exists(summary_path))
    {
      std::filesystem::create_directories(cache_dir);
      const std::string scene_file = cache_dir + "/scene-" + s.name + "-" + key + ".toml";
      write_file_atomic(scene_file, scene_text);
      log::info("report: DEM run of " + s.name + " (" + scene_path + ")");
      dem::RunOptions o;
      o.out_dir = dir;
      o.threads = threads;
      dem::run_scene(scene_file, o);
    }
    else
      log::info("report: DEM run of " + s.name + " reused from " + dir);
    const auto g = meshes::ChevronGeometry::from_notch(s.R, s.B, s.a0(), s.a1());
    compare::GMethodOptions go;
    go.E              = E;
    go.nu             = nu;
    go.elastic_source = elastic_source;
    const auto gm = compare::run_gmethod(
      compare::read_ae_events(dir + "/ae_events.csv"),
      compare::read_energy_samples(dir + "/energy.csv", dir + "/force_displacement.csv", go.subtract_damping), g, go);
    compare::write_gmethod_outputs(gm, go, g, dir + "/gmethod", "ccnbd report");
    if (gm.regression.groups.empty())
    {
      r.reason = "G-method regression impossible: " +
                 (gm.warnings.empty() ? std::string("no groups") : gm.warnings.front());
      return r;
    }
    std::ifstream in(summary_path);
    const auto    summary = nlohmann::json::parse(in);
    r.computed            = true;
    r.kic                 = gm.kic_plane_strain;
    r.flags               = gm.warnings;
    const double pmax     = summary.value("peak_force_N", 0.0);
    if (pmax > 0 && std::abs(pmax / s.Pmax - 1) > 0.1)
      r.flags.push_back("DEM peak force " + std::to_string(pmax) + " N differs from the test's " +
                        std::to_string(s.Pmax) + " N by more than 10 % (material not calibrated)");
    r.details = {{"run_dir", dir},
                 {"G_J_per_m2", gm.regression.G_mean},
                 {"G_sd_J_per_m2", gm.regression.G_sd},
                 {"kic_plane_stress_Pa_sqrt_m", gm.kic_plane_stress},
                 {"dem_peak_force_N", pmax},
                 {"dem_summary", summary}};
    return r;
  };
  return m;
}

// Our FEM under the straight-through crack assumption (issue 10): Y*(alpha) at the default level,
// Y*_min (energy-averaged, the definition of STCA calibrations) from the fitted minimum, Eq. 1.
// Cached by the used parameters, the specimen row and the toolkit version.
compare::Method fem_stca(const std::string& cache_dir)
{
  compare::Method m;
  m.key    = "fem_stca";
  m.label  = "our FEM, STCA Y*_min";
  m.source = "ccnbd ystar at the default level (P2, 1/8 model, Hertz load patch, energy-averaged "
             "Y* along the front, fitted minimum), then Eq. 1";
  m.run    = [=](const Specimen& s) {
    fem::ensure_mpi();
    ParameterSet       fp = fem::ystar_parameters();
    ParameterSet       mp = meshes::ccnbd_mesh_parameters();
    std::ostringstream row;
    row.precision(17);
    row << s.R << s.B << s.alpha0 << s.alpha1 << s.Pmax;
    const std::string key  = fnv1a(fp.to_string() + mp.to_string() + row.str() + version_string());
    const std::string dir  = cache_dir + "/ystar-" + s.name + "-" + key;
    const std::string done = dir + "/report-ystar.json";
    nlohmann::json    j;
    if (std::filesystem::exists(done))
    {
      log::info("report: FEM Y* of " + s.name + " reused from " + dir);
      j = nlohmann::json::parse(read_text_file(done, "cached FEM result"));
    }
    else
    {
      log::info("report: FEM Y*(alpha) of " + s.name);
      const auto r = fem::compute_ystar(s, fp, mp, dir + "/meshes");
      write_json_summary(dir + "/ystar.json", fem::to_json(r), "ccnbd report");
      write_file_atomic(dir + "/front_K.csv", fem::front_csv(r));
      const auto& e = r.minima.at(0);
      std::vector<std::string> flags;
      if (!e.interior)
        flags.push_back("fitted minimum at the edge of the sampled alpha range");
      for (const auto& p : r.curve)
        for (const auto& f : p.flags)
          if (std::abs(p.alpha - e.alpha_m) < 0.05)
            flags.push_back("alpha " + std::to_string(p.alpha) + ": " + f);
      j = {{"ymin", e.ymin},
           {"alpha_m", e.alpha_m},
           {"definition", e.definition},
           {"ymin_mid", r.minima.at(1).ymin},
           {"ymin_meanK", r.minima.at(2).ymin},
           {"load_patch_half_width_m", r.patch_half_width},
           {"wall_s", r.wall_s},
           {"flags", flags}};
      write_json_summary(done, j, "ccnbd report");
    }
    compare::MethodResult res;
    res.computed = true;
    res.ystar    = j["ymin"].get<double>();
    res.kic      = compare::kic_from_ystar(s.Pmax, s.B, s.D(), res.ystar);
    res.flags    = j["flags"].get<std::vector<std::string>>();
    j.erase("provenance");
    res.details = j;
    res.details["run_dir"] = dir;
    return res;
  };
  return m;
}

void add_report(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string specimens, out = "out/report", reference;
    std::string dem_scene = "data/scenes/ccnbd-c8-coarse.toml";
    std::vector<std::string> methods = {"isrm", "wang2013", "fem_stca", "fem_curved", "fem_isok",
                                        "g_method", "cohesive"};
    int threads = 1;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
    "report",
    "The comparison report: K_IC of every specimen by every method (ISRM and Wang et al. Y* from "
    "the specimen file, our FEM under STCA and with curved fronts, the DEM G-method, the "
    "cohesive model) against the SCB reference; writes report.html, report.md, results.json, "
    "the CSVs behind every figure and the figures.");
  cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file (lengths in mm, load in N)")
    ->required()
    ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "output directory")->capture_default_str();
  cmd->add_option("--reference", opt->reference,
                  "reference values (quantity,value,unit,source); default: data/reference-kic.csv "
                  "next to the specimen file")
    ->check(CLI::ExistingFile);
  cmd->add_option("--dem-scene", opt->dem_scene,
                  "DEM scene for the G-method (the specimen is swapped in per row)")
    ->capture_default_str()
    ->check(CLI::ExistingFile);
  cmd->add_option("--methods", opt->methods,
                  "methods to run: the Y* columns of the file (isrm, wang2013, ...), fem_stca, "
                  "fem_curved, fem_isok, g_method, cohesive")
    ->delimiter(',')
    ->capture_default_str();
  cmd->add_option("--threads", opt->threads, "threads of the DEM runs")->check(CLI::Range(1, 256));
  cmd->callback([opt, &common] {
    const auto set = read_specimens(opt->specimens);
    const auto ref_path =
      opt->reference.empty()
        ? (std::filesystem::path(opt->specimens).parent_path() / "reference-kic.csv").string()
        : opt->reference;
    const auto  refs = read_reference_values(ref_path);
    const auto  it   = refs.find("kic_scb_dazhou_mean");
    if (it == refs.end())
      throw InputError(ref_path + ": no quantity 'kic_scb_dazhou_mean' (the SCB reference K_IC)");
    // E and nu of the DEM material: our UCS scene is not calibrated yet, so the paper's UCS
    // values (Sect. 4.1) are used, and the report says so.
    const auto E_ref = refs.find("dem_E_ucs"), nu_ref = refs.find("dem_nu_ucs");
    if (E_ref == refs.end() || nu_ref == refs.end())
      throw InputError(ref_path + ": no quantities 'dem_E_ucs' and 'dem_nu_ucs'");
    std::vector<compare::Method> all = compare::file_ystar_methods(set);
    all.push_back(fem_stca(opt->out + "/cache"));
    all.push_back(pending("fem_curved", "our FEM, DEM critical front",
                          "not available in this build yet (issue 7: curved-front Y*)"));
    all.push_back(pending("fem_isok", "our FEM, iso-K front",
                          "not available in this build yet (issue 7: iso-K front)"));
    all.push_back(dem_gmethod(opt->dem_scene, opt->specimens, opt->out + "/cache",
                              E_ref->second.value, nu_ref->second.value,
                              "the paper's UCS values, " + E_ref->second.source, opt->threads));
    all.push_back(pending("cohesive", "cohesive-crack model",
                          "not available in this build yet (issue 8: ccnbd cohesive)"));
    std::vector<compare::Method> methods;
    for (const auto& key : opt->methods)
    {
      const auto it = std::find_if(all.begin(), all.end(), [&](auto& m) { return m.key == key; });
      if (it == all.end())
      {
        std::string valid;
        for (const auto& m : all)
          valid += (valid.empty() ? "" : ", ") + m.key;
        throw InputError("--methods: unknown method '" + key + "' (valid: " + valid + ")");
      }
      methods.push_back(*it);
    }
    auto report = compare::build_report(set, methods, it->second.value, it->second.source);
    compare::write_report(report, opt->out, common.command_line);
    log::info("wrote " + opt->out + "/report.html, report.md, results.json");
  });
}
} // namespace

static const Registrar registrar("90-report", add_report);
} // namespace ccnbd::cli
