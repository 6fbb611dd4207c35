// ccnbd report: the comparison report for a set of CCNBD specimens (issue 9, docs/report.md).
#include "commands.hpp"
#include "dem_resolution.hpp"
#include "report_stages.hpp"

#include "ccnbd/compare/figures.hpp"
#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/compare/report.hpp"
#include "ccnbd/compare/ystar_table.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/fem/contact.hpp"
#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/crack_front.hpp"
#include "ccnbd/pipeline/ensemble.hpp"

#include <algorithm>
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
using report_stage::add_artifacts;
using report_stage::specimen_row;
using report_stage::DemMaterial;
using report_stage::dem_gmethod;
using report_stage::dem_material;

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

void add_report(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string              specimens, out = "out/report", reference, isrm_validity;
    std::string              dem_scene, dem_material; ///< "": next to the specimen file
    int                      dem_seeds    = 5;
    std::vector<std::string> methods   = {"isrm",     "wang2013",   "table",    "fem_stca",
                                          "g_method", "fem_curved", "fem_isok", "cohesive"};
    bool                     methods_given = false;
    std::string              ystar_table; ///< "": ccnbd-ystar-table.csv next to the specimens
    double                   E_GPa = 0, nu = -1; ///< from the command line (0, -1: not given)
    std::vector<std::string> dem_runs, fem_runs;
    std::string              fem_convergence, dem_resolution;
    int                      threads = 1, jobs = 2;
    bool                     no_png  = false;
    std::string              worker;
    std::vector<std::string>    curved_sets;
    report_stage::IsoKLevel     isok;
    report_stage::CohesiveLevel cohesive;
    double                      sigma_t_MPa = 0; ///< 0: the DEM material's Brazilian strength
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
  cmd->add_option("--ystar-table",
                  opt->ystar_table,
                  "the open Y*_min table of `ccnbd ystar-table` for method 'table'; default: "
                  "ccnbd-ystar-table.csv next to the specimen file, if there")
      ->check(CLI::ExistingFile);
  cmd->add_option("--E-GPa", opt->E_GPa,
                  "Young's modulus of the rock [GPa] for the FEM and cohesive stages; default: "
                  "dem_E_ucs of the reference file, else the calibrated DEM material's")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--nu", opt->nu, "Poisson's ratio of the rock (with --E-GPa)")
      ->check(CLI::Range(0.0, 0.49));
  cmd->add_option("--isrm-validity",
                  opt->isrm_validity,
                  "geometric validity range of the ISRM Y* table (docs/report.md); default: "
                  "isrm-ccnbd-validity.csv next to the specimen file, if there")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-scene",
                  opt->dem_scene,
                  "DEM scene for the G-method (the specimen is swapped in per row); default: "
                  "scenes/ccnbd-c8-coarse-jaws.toml next to the specimen file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-material",
                  opt->dem_material,
                  "calibrated DEM material (`ccnbd dem calibrate --material-out`), refused unless "
                  "it was calibrated on --dem-scene; 'none': the scene's own micro-parameters "
                  "(uncalibrated, flagged); default: "
                  "materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml next to the "
                  "specimen file");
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
      ->capture_default_str()
      ->each([opt](const std::string&) { opt->methods_given = true; });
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
                  "results whatever the number); under mpirun the ranks share out the specimens "
                  "instead")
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
                  "cohesive stage: an ASSUMED tensile strength of the rock (flagged; K_IC,CZM "
                  "depends on it). Default: the Brazilian strength of the calibrated DEM material "
                  "at the report's resolution (the DEM scene without its notch); 8 MPa, assumed, "
                  "with --dem-material none (docs/report.md)")
      ->check(CLI::Range(0.1, 100.0));
  cmd->add_option("--cohesive-set", opt->cohesive.sets,
                  "cohesive stage: key=value of `ccnbd cohesive` (cohesive.*, control.*, mesh.*)");
  cmd->callback(
      [opt, &common]
      {
        // Everything that can be wrong with the input is checked before anything is written.
        auto       set = read_specimens(opt->specimens);
        const fs::path data_dir = fs::path(opt->specimens).parent_path();
        // The reference file (SCB K_IC, the paper's E and nu): optional. Without one (a lab's own
        // specimens) the report compares the methods with each other and says so.
        const auto ref_path =
            opt->reference.empty() ? (data_dir / "reference-kic.csv").string() : opt->reference;
        const bool have_refs = !opt->reference.empty() || fs::exists(ref_path);
        const auto refs = have_refs ? read_reference_values(ref_path)
                                    : std::map<std::string, ReferenceValue>{};
        ReferenceValue scb;
        scb.source = "no reference file: " + ref_path + " does not exist";
        if (have_refs)
        {
          const auto it = refs.find("kic_scb_dazhou_mean");
          if (it == refs.end())
            throw InputError(ref_path + ": no quantity 'kic_scb_dazhou_mean' (the SCB reference "
                             "K_IC; docs/report.md lists what a reference file holds)");
          scb = it->second;
        }
        // E and nu: from the command line, else the reference file's (the paper's UCS values,
        // Sect. 4.1), else the calibrated DEM material's own UCS run (below).
        if ((opt->E_GPa > 0) != (opt->nu >= 0))
          throw InputError("--E-GPa and --nu: give both or neither");
        ReferenceValue E_val, nu_val;
        if (opt->E_GPa > 0)
        {
          E_val  = {opt->E_GPa * 1e9, "Pa", "given on the command line (--E-GPa, --nu)"};
          nu_val = {opt->nu, "-", "given on the command line (--nu)"};
        }
        else if (refs.count("dem_E_ucs") && refs.count("dem_nu_ucs"))
        {
          E_val  = refs.at("dem_E_ucs");
          nu_val = refs.at("dem_nu_ucs");
        }
        else if (have_refs)
          throw InputError(ref_path + ": no quantities 'dem_E_ucs' and 'dem_nu_ucs' (or give "
                           "--E-GPa and --nu)");
        // The open Y* table: method 'table' for every specimen inside its range.
        const auto table_path = opt->ystar_table.empty()
                                    ? (data_dir / "ccnbd-ystar-table.csv").string()
                                    : opt->ystar_table;
        const auto validity_path0 =
            opt->isrm_validity.empty() ? (data_dir / "isrm-ccnbd-validity.csv").string()
                                       : opt->isrm_validity;
        if (!opt->ystar_table.empty() && !fs::exists(validity_path0))
          throw InputError("--ystar-table: needs the validity range the table was built on; "
                           "give --isrm-validity (data/isrm-ccnbd-validity.csv): " +
                           validity_path0 + " does not exist");
        if (fs::exists(table_path) && fs::exists(validity_path0))
          for (const auto& f : compare::add_table_ystar(
                   set,
                   compare::read_ystar_table(table_path,
                                             compare::read_validity_range(validity_path0)),
                   false))
            log::warning("report: " + f);
        // Without --methods: the methods this file and folder support, in the default order.
        if (!opt->methods_given)
        {
          std::vector<std::string> supported, left;
          const bool has_scene = fs::exists(opt->dem_scene.empty()
                                                ? (data_dir / "scenes" / "ccnbd-c8-coarse-jaws.toml")
                                                : fs::path(opt->dem_scene));
          for (const auto& m : opt->methods)
          {
            const bool file_column = m == "isrm" || m == "wang2013" || m == "table";
            const bool ok = file_column ? std::find(set.ymin_methods.begin(), set.ymin_methods.end(),
                                                    m) != set.ymin_methods.end()
                            : m == "g_method" || m == "fem_curved" // the DEM's front
                                ? has_scene || !opt->dem_runs.empty()
                            : m == "cohesive" ? has_scene || opt->sigma_t_MPa > 0
                                              : true;
            (ok ? supported : left).push_back(m);
          }
          if (!left.empty() && opt->worker.empty() && fem::mpi_rank() == 0) // once
          {
            std::string l;
            for (const auto& m : left)
              l += (l.empty() ? "" : ", ") + m;
            log::info("report: methods left out, as " + set.path + " and its folder do not "
                      "support them (no Y* column, no Y* table, no DEM scene for the G-method "
                      "and its critical front): " + l);
          }
          opt->methods = supported;
        }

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
        const auto& validity_path = validity_path0; // the same file the Y* table was read with
        if (!opt->isrm_validity.empty() || fs::exists(validity_path))
          validity["isrm"] = compare::read_validity_range(validity_path);
        opt->cohesive.sigma_t_Pa = 1e6 * (opt->sigma_t_MPa > 0 ? opt->sigma_t_MPa : 8.0);
        report_stage::check_levels(opt->curved_sets, opt->isok, opt->cohesive); // bad --*-set: error, nothing written
        // The DEM scene and material: by default next to the specimen file (data/scenes/,
        // data/materials/), read and checked only when a DEM run is due: a G-method run, or the
        // Brazilian test that gives the cohesive model its sigma_t (none is assumed).
        const auto selected = [&](const char* key)
        { return std::find(opt->methods.begin(), opt->methods.end(), key) != opt->methods.end(); };
        if (opt->dem_scene.empty())
          opt->dem_scene = (data_dir / "scenes" / "ccnbd-c8-coarse-jaws.toml").string();
        if (opt->dem_material.empty())
          opt->dem_material =
              (data_dir / "materials" / "dazhou-sandstone-calibrated-c8-coarse-jaws.toml").string();
        const bool g_runs     = selected("g_method") && dem_runs.size() < set.specimens.size();
        const bool brazilian  = selected("cohesive") && !(opt->sigma_t_MPa > 0);
        if (!g_runs && !brazilian)
          opt->dem_material = "none"; // given runs: their own material, the paper's E and nu
        if ((g_runs || (brazilian && opt->dem_material != "none")) && !fs::exists(opt->dem_scene))
          throw InputError("--dem-scene: " + opt->dem_scene + " does not exist");
        std::vector<compare::Method> all = compare::file_ystar_methods(set, validity);
        all.push_back(fem_stca(fem_runs));
        const DemMaterial material =
            dem_material(opt->dem_material, opt->dem_scene, E_val, nu_val);
        if (!(E_val.value > 0) && material.E > 0) // the calibrated material's own E and nu
        {
          E_val  = {material.E, "Pa", material.elastic_source};
          nu_val = {material.nu, "-", material.elastic_source};
        }
        if (!(E_val.value > 0) && (selected("cohesive") || selected("g_method")))
          throw InputError("E and nu: no reference file with dem_E_ucs and dem_nu_ucs and no "
                           "calibrated DEM material: give --E-GPa and --nu");
        all.push_back(
            dem_gmethod(opt->dem_scene, opt->specimens, material, opt->dem_seeds, dem_runs));
        // Plug points (docs/report.md): replace a pending method by its run function.
        all.push_back(report_stage::fem_curved_stage(opt->curved_sets));
        all.push_back(report_stage::fem_isok_stage(opt->isok));
        opt->cohesive.E              = E_val.value;
        opt->cohesive.nu             = nu_val.value;
        opt->cohesive.elastic_source = opt->E_GPa > 0 ? E_val.source
                                                      : "the paper's UCS values, " + E_val.source;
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
        for (auto& m : methods)
          if (m.key == "table")
            m.source = "Eq. 1 with Y*_min interpolated in the open Y* table " + table_path +
                       " (ccnbd ystar-table: FEM, STCA, energy-averaged; docs/fem-ystar-table.md)";
        compare::MethodContext ctx;
        ctx.out_dir   = opt->out;
        ctx.cache_dir = opt->out + "/cache";
        // The cohesive model's sigma_t: the Brazilian strength of the calibrated DEM material
        // (one DEM run before the stages, cached; the workers find it) unless one is assumed.
        const auto coh = std::find_if(methods.begin(), methods.end(),
                                      [](auto& x) { return x.key == "cohesive"; });
        if (coh != methods.end() && brazilian && material.calibrated)
        {
          report_stage::BrazilianStrength b;
          pipeline::root_first( // under mpirun: rank 0 runs it, the others find it in the cache
              [&]
              {
                b = report_stage::dem_brazilian_strength(opt->dem_scene, material, ctx.cache_dir,
                                                         opt->threads);
              });
          opt->cohesive.sigma_t_Pa      = b.sigma_t;
          opt->cohesive.sigma_t_assumed = false;
          opt->cohesive.sigma_t_run     = {{"run_dir", b.run_dir},
                                           {"seed", b.seed},
                                           {"peak_force_N", b.peak_force},
                                           {"D_m", b.D},
                                           {"B_m", b.B},
                                           {"sigma_t_Pa", b.sigma_t},
                                           {"rule", "2 P_max / (pi D B), ISRM 1978"}};
          opt->cohesive.sigma_t_source =
              "Brazilian strength 2 P/(pi D B) of the calibrated DEM material " + material.file +
              " (its scene " + opt->dem_scene + " without the notch, D = " + num(1e3 * b.D) +
              " mm, B = " + num(1e3 * b.B) + " mm, seed " + std::to_string(b.seed) + ": P_max " +
              num(b.peak_force) + " N; " + b.run_dir + ")";
          *coh = report_stage::cohesive_stage(opt->cohesive);
        }
        ctx.threads   = opt->threads;
        // The stages of one specimen into the cache (a --jobs worker, an MPI rank's member).
        const auto stages_of = [&](const std::string& name)
        {
          SpecimenSet one = set;
          one.specimens.clear();
          for (const auto& s : set.specimens)
            if (s.name == name)
              one.specimens.push_back(s);
          if (one.specimens.empty())
            throw InputError("--worker: specimen '" + name + "' is not in " + set.path);
          fem::RankLocalScope local; // its FEM on this process's rank alone
          compare::build_report(one, methods, scb.value, scb.source, ctx);
        };
        if (!opt->worker.empty()) // one specimen's stages into the cache (--jobs), nothing else
          return stages_of(opt->worker);
        std::vector<std::string> names;
        for (const auto& s : set.specimens)
          names.push_back(s.name);
        const int ranks = fem::mpi_size(), rank = fem::mpi_rank();
        if (ranks > 1)
        {
          // Under mpirun the specimens are the members of an ensemble: rank r runs the stages of
          // specimens r, r + N, ... into the cache (FEM on its rank alone, DEM on its --threads),
          // then rank 0 assembles the report from the cache. A stage's result depends only on its
          // inputs (its cache key), so the report is the same for any N.
          if (rank == 0)
            log::info("report: the stages of " + std::to_string(names.size()) +
                      " specimens shared out over " + std::to_string(ranks) + " MPI ranks" +
                      (opt->jobs > 1 ? " (--jobs is not used under mpirun)" : ""));
          const auto outcomes = pipeline::share_out(
              names.size(),
              [&](std::size_t i) -> nlohmann::json
              {
                stages_of(names[i]);
                return nullptr;
              },
              "report stages");
          if (rank != 0)
            return;
          for (std::size_t i = 0; i < names.size(); ++i)
            if (outcomes[i].failed())
              log::warning("report: the stages of " + names[i] + " failed on their rank (" +
                           outcomes[i].error + "); its missing stages run again on rank 0");
        }
        else if (opt->jobs > 1 && set.specimens.size() > 1)
        {
          log::info("report: the stages of " + std::to_string(names.size()) + " specimens in " +
                    std::to_string(opt->jobs) + " worker processes");
          for (const auto& f : report_stage::run_report_workers(names, opt->jobs))
            log::warning("report: the worker of " + f +
                         " failed; its missing stages run again in this process");
        }
        compare::Report report;
        {
          fem::RankLocalScope local; // rank 0 alone (the cache holds the other ranks' stages)
          report = compare::build_report(set, methods, scb.value, scb.source, ctx);
        }
        report.machine = compare::this_machine(fem::backend_versions());
        report.inputs  = {{"specimen file", fs::absolute(opt->specimens).string()},
                          {"reference values", have_refs ? fs::absolute(ref_path).string()
                                                         : std::string("none")}};
        if (std::find(opt->methods.begin(), opt->methods.end(), "table") != opt->methods.end())
          report.inputs.push_back({"Y* table", fs::absolute(table_path).string()});
        if (validity.count("isrm"))
          report.inputs.push_back(
              {"ISRM validity range", fs::absolute(validity["isrm"].path).string()});
        if (selected("g_method"))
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
