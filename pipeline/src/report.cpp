// The comparison report as a library (report.hpp): the fem_stca stage, the given runs, and
// run_report() in the order the report happens (issue 9, docs/report.md):
//   1. read_inputs: specimens, reference values, E and nu, the open Y* table, the given runs;
//   2. choose_methods: the methods these inputs support (without --methods);
//   3. check_studies and the levels' key=value sets: bad input stops before anything is written;
//   4. build_methods: every method's stage, in the requested order;
//   5. measure_sigma_t: the cohesive model's tensile strength from one DEM Brazilian run;
//   6. run_stages: the specimens' stages into the cache (this process, --jobs workers, or MPI);
//   7. assemble: the report from the cache, its figures and files.
#include "ccnbd/pipeline/report.hpp"

#include "ccnbd/compare/figures.hpp"
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/compare/ystar_table.hpp"
#include "ccnbd/core/dem_run_contract.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/fem/contact.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/pipeline/ensemble.hpp"

#include <algorithm>
#include <filesystem>

namespace ccnbd::pipeline
{
namespace fs = std::filesystem;

using report_stage::add_artifacts;
using report_stage::DemMaterial;
using report_stage::fnv1a;
using report_stage::specimen_row;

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
               path + ": alpha " + format_g(a, 4) + ": the linear solver did not converge");
    for (const auto& f : p.value("flags", std::vector<std::string>{}))
      res.flag(f.substr(0, f.find(':')), path + ": alpha " + format_g(a, 4) + ": " + f);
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
    (void)set.find(name, opt);
    if (!fs::exists(dir + "/" + needed_file))
      throw InputError(opt + ": " + dir + "/" + needed_file + " does not exist");
    m[name] = dir;
  }
  return m;
}

namespace
{
/// What every later phase reads: the specimens, the reference values, E and nu, the ISRM
/// validity range and the given runs.
struct ReportInputs
{
  SpecimenSet                                   set;
  fs::path                                      data_dir;
  std::string                                   ref_path, table_path, validity_path;
  bool                                          have_refs = false;
  ReferenceValue                                scb, E, nu;
  std::map<std::string, compare::ValidityRange> validity;
  std::map<std::string, std::string>            dem_runs, fem_runs;
};

// Step 1: the specimen file, the reference file (SCB K_IC, the paper's E and nu: optional; a
// lab's own specimens are compared with each other), E and nu, and the open Y* table.
ReportInputs read_inputs(const ReportOptions& opt)
{
  ReportInputs in;
  in.set      = read_specimens(opt.specimens);
  in.data_dir = fs::path(opt.specimens).parent_path();
  in.ref_path =
      opt.reference.empty() ? (in.data_dir / "reference-kic.csv").string() : opt.reference;
  in.have_refs    = !opt.reference.empty() || fs::exists(in.ref_path);
  const auto refs = in.have_refs ? read_reference_values(in.ref_path)
                                 : std::map<std::string, ReferenceValue>{};
  in.scb.source = "no reference file: " + in.ref_path + " does not exist";
  if (in.have_refs)
  {
    const auto it = refs.find("kic_scb_dazhou_mean");
    if (it == refs.end())
      throw InputError(in.ref_path + ": no quantity 'kic_scb_dazhou_mean' (the SCB reference "
                       "K_IC; docs/report.md lists what a reference file holds)");
    in.scb = it->second;
  }
  // E and nu: from the command line, else the reference file's (the paper's UCS values,
  // Sect. 4.1), else the calibrated DEM material's own UCS run (build_methods).
  if ((opt.E_GPa > 0) != (opt.nu >= 0))
    throw InputError("--E-GPa and --nu: give both or neither");
  if (opt.E_GPa > 0)
  {
    in.E  = {opt.E_GPa * 1e9, "Pa", "given on the command line (--E-GPa, --nu)"};
    in.nu = {opt.nu, "-", "given on the command line (--nu)"};
  }
  else if (refs.count("dem_E_ucs") && refs.count("dem_nu_ucs"))
  {
    in.E  = refs.at("dem_E_ucs");
    in.nu = refs.at("dem_nu_ucs");
  }
  else if (in.have_refs)
    throw InputError(in.ref_path + ": no quantities 'dem_E_ucs' and 'dem_nu_ucs' (or give "
                     "--E-GPa and --nu)");
  // The open Y* table: method 'table' for every specimen inside its range.
  in.table_path    = opt.ystar_table.empty() ? (in.data_dir / "ccnbd-ystar-table.csv").string()
                                             : opt.ystar_table;
  in.validity_path = opt.isrm_validity.empty()
                         ? (in.data_dir / "isrm-ccnbd-validity.csv").string()
                         : opt.isrm_validity;
  if (!opt.ystar_table.empty() && !fs::exists(in.validity_path))
    throw InputError("--ystar-table: needs the validity range the table was built on; "
                     "give --isrm-validity (data/isrm-ccnbd-validity.csv): " +
                     in.validity_path + " does not exist");
  if (fs::exists(in.table_path) && fs::exists(in.validity_path))
    for (const auto& f : compare::add_table_ystar(
             in.set,
             compare::read_ystar_table(in.table_path,
                                       compare::read_validity_range(in.validity_path)),
             false))
      log::warning("report: " + f);
  return in;
}

// Step 2 (without --methods): the methods this file and folder support, in the default order.
void choose_methods(ReportOptions& opt, const ReportInputs& in)
{
  if (opt.methods_given)
    return;
  std::vector<std::string> supported, left;
  const bool has_scene = fs::exists(opt.dem_scene.empty()
                                        ? (in.data_dir / "scenes" / "ccnbd-c8-coarse-jaws.toml")
                                        : fs::path(opt.dem_scene));
  for (const auto& m : opt.methods)
  {
    const bool file_column = m == "isrm" || m == "wang2013" || m == "table";
    const bool ok =
        file_column ? std::find(in.set.ymin_methods.begin(), in.set.ymin_methods.end(), m) !=
                          in.set.ymin_methods.end()
        : m == "g_method" || m == "fem_curved" // the DEM's front
            ? has_scene || !opt.dem_runs.empty()
        : m == "cohesive" ? has_scene || opt.sigma_t_MPa > 0
                          : true;
    (ok ? supported : left).push_back(m);
  }
  if (!left.empty() && opt.worker.empty() && fem::mpi_rank() == 0) // once
  {
    std::string l;
    for (const auto& m : left)
      l += (l.empty() ? "" : ", ") + m;
    log::info("report: methods left out, as " + in.set.path + " and its folder do not "
              "support them (no Y* column, no Y* table, no DEM scene for the G-method "
              "and its critical front): " + l);
  }
  opt.methods = supported;
}

// Step 3: the study files of the speed-accuracy charts (a bad one stops here, not after the
// runs), the ISRM validity range, and the levels' key=value sets.
void check_studies(ReportOptions& opt, ReportInputs& in)
{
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
  check_study(opt.fem_convergence, "--fem-convergence", compare::fem_convergence_figure);
  check_study(opt.dem_resolution,
              "--dem-resolution",
              [](const std::string& f) { return compare::dem_resolution_figure(f); });
  // The ISRM table's validity range: specimens outside it are flagged, not refused (the same
  // file the Y* table was read with).
  if (!opt.isrm_validity.empty() || fs::exists(in.validity_path))
    in.validity["isrm"] = compare::read_validity_range(in.validity_path);
  opt.cohesive.sigma_t_Pa = 1e6 * (opt.sigma_t_MPa > 0 ? opt.sigma_t_MPa : 8.0);
  report_stage::check_levels(opt.curved_sets, opt.isok, opt.cohesive);
}

bool selected(const ReportOptions& opt, const char* key)
{
  return std::find(opt.methods.begin(), opt.methods.end(), key) != opt.methods.end();
}

/// The methods in the requested order, and what the later phases need of the DEM material.
struct ReportMethods
{
  std::vector<compare::Method> methods;
  DemMaterial                  material;
  bool                         brazilian = false; ///< sigma_t from a DEM Brazilian run
};

// Step 4: every method's stage. The DEM scene and material: by default next to the specimen
// file (data/scenes/, data/materials/), read and checked only when a DEM run is due: a
// G-method run, or the Brazilian test that gives the cohesive model its sigma_t.
ReportMethods build_methods(ReportOptions& opt, ReportInputs& in)
{
  if (opt.dem_scene.empty())
    opt.dem_scene = (in.data_dir / "scenes" / "ccnbd-c8-coarse-jaws.toml").string();
  if (opt.dem_material.empty())
    opt.dem_material =
        (in.data_dir / "materials" / "dazhou-sandstone-calibrated-c8-coarse-jaws.toml").string();
  ReportMethods rm;
  const bool    g_runs = selected(opt, "g_method") && in.dem_runs.size() < in.set.specimens.size();
  rm.brazilian         = selected(opt, "cohesive") && !(opt.sigma_t_MPa > 0);
  if (!g_runs && !rm.brazilian)
    opt.dem_material = "none"; // given runs: their own material, the paper's E and nu
  if ((g_runs || (rm.brazilian && opt.dem_material != "none")) && !fs::exists(opt.dem_scene))
    throw InputError("--dem-scene: " + opt.dem_scene + " does not exist");
  std::vector<compare::Method> all = compare::file_ystar_methods(in.set, in.validity);
  all.push_back(fem_stca(in.fem_runs));
  rm.material = report_stage::dem_material(opt.dem_material, opt.dem_scene, in.E, in.nu);
  if (!(in.E.value > 0) && rm.material.E > 0) // the calibrated material's own E and nu
  {
    in.E  = {rm.material.E, "Pa", rm.material.elastic_source};
    in.nu = {rm.material.nu, "-", rm.material.elastic_source};
  }
  if (!(in.E.value > 0) && (selected(opt, "cohesive") || selected(opt, "g_method")))
    throw InputError("E and nu: no reference file with dem_E_ucs and dem_nu_ucs and no "
                     "calibrated DEM material: give --E-GPa and --nu");
  all.push_back(report_stage::dem_gmethod(
      opt.dem_scene, opt.specimens, rm.material, opt.dem_seeds, in.dem_runs));
  // Plug points (docs/report.md): replace a pending method by its run function.
  all.push_back(report_stage::fem_curved_stage(opt.curved_sets));
  all.push_back(report_stage::fem_isok_stage(opt.isok));
  opt.cohesive.E              = in.E.value;
  opt.cohesive.nu             = in.nu.value;
  opt.cohesive.elastic_source =
      opt.E_GPa > 0 ? in.E.source : "the paper's UCS values, " + in.E.source;
  all.push_back(report_stage::cohesive_stage(opt.cohesive));
  for (const auto& key : opt.methods)
  {
    const auto m = std::find_if(all.begin(), all.end(), [&](auto& x) { return x.key == key; });
    if (m == all.end())
    {
      std::string valid;
      for (const auto& x : all)
        valid += (valid.empty() ? "" : ", ") + x.key;
      throw InputError("--methods: unknown method '" + key + "' (valid: " + valid + ")");
    }
    rm.methods.push_back(*m);
  }
  for (auto& m : rm.methods)
    if (m.key == "table")
      m.source = "Eq. 1 with Y*_min interpolated in the open Y* table " + in.table_path +
                 " (ccnbd ystar-table: FEM, STCA, energy-averaged; docs/fem-ystar-table.md)";
  return rm;
}

// Step 5: the cohesive model's sigma_t, the Brazilian strength of the calibrated DEM material
// (one DEM run before the stages, cached; the workers find it) unless one is assumed.
void measure_sigma_t(ReportOptions& opt, ReportMethods& rm, const compare::MethodContext& ctx)
{
  const auto coh = std::find_if(
      rm.methods.begin(), rm.methods.end(), [](auto& x) { return x.key == "cohesive"; });
  if (coh == rm.methods.end() || !rm.brazilian || !rm.material.calibrated)
    return;
  report_stage::BrazilianStrength b;
  root_first( // under mpirun: rank 0 runs it, the others find it in the cache
      [&]
      {
        b = report_stage::dem_brazilian_strength(
            opt.dem_scene, rm.material, ctx.cache_dir, opt.threads);
      });
  opt.cohesive.sigma_t_Pa      = b.sigma_t;
  opt.cohesive.sigma_t_assumed = false;
  opt.cohesive.sigma_t_run     = {{"run_dir", b.run_dir},
                                  {"seed", b.seed},
                                  {"peak_force_N", b.peak_force},
                                  {"D_m", b.D},
                                  {"B_m", b.B},
                                  {"sigma_t_Pa", b.sigma_t},
                                  {"rule", "2 P_max / (pi D B), ISRM 1978"}};
  opt.cohesive.sigma_t_source =
      "Brazilian strength 2 P/(pi D B) of the calibrated DEM material " + rm.material.file +
      " (its scene " + opt.dem_scene + " without the notch, D = " + format_g(1e3 * b.D, 4) +
      " mm, B = " + format_g(1e3 * b.B, 4) + " mm, seed " + std::to_string(b.seed) + ": P_max " +
      format_g(b.peak_force, 4) + " N; " + b.run_dir + ")";
  *coh = report_stage::cohesive_stage(opt.cohesive);
}

// Step 6: the stages of every specimen into the cache. Under mpirun the specimens are the
// members of an ensemble: rank r runs the stages of specimens r, r + N, ... (FEM on its rank
// alone, DEM on its --threads), then rank 0 assembles the report from the cache. A stage's
// result depends only on its inputs (its cache key), so the report is the same for any N and
// any --jobs. Returns false where this process assembles nothing (a worker, a rank > 0).
bool run_stages(const ReportOptions&                opt,
                const ReportInputs&                 in,
                const std::vector<compare::Method>& methods,
                const compare::MethodContext&       ctx)
{
  // The stages of one specimen into the cache (a --jobs worker, an MPI rank's member).
  const auto stages_of = [&](const std::string& name)
  {
    SpecimenSet one = in.set;
    one.specimens   = {in.set.find(name, "--worker")};
    fem::RankLocalScope local; // its FEM on this process's rank alone
    compare::build_report(one, methods, in.scb.value, in.scb.source, ctx);
  };
  if (!opt.worker.empty()) // one specimen's stages into the cache (--jobs), nothing else
  {
    stages_of(opt.worker);
    return false;
  }
  std::vector<std::string> names;
  for (const auto& s : in.set.specimens)
    names.push_back(s.name);
  const int ranks = fem::mpi_size(), rank = fem::mpi_rank();
  if (ranks > 1)
  {
    if (rank == 0)
      log::info("report: the stages of " + std::to_string(names.size()) +
                " specimens shared out over " + std::to_string(ranks) + " MPI ranks" +
                (opt.jobs > 1 ? " (--jobs is not used under mpirun)" : ""));
    const auto outcomes = share_out(
        names.size(),
        [&](std::size_t i) -> nlohmann::json
        {
          stages_of(names[i]);
          return nullptr;
        },
        "report stages");
    if (rank != 0)
      return false;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (outcomes[i].failed())
        log::warning("report: the stages of " + names[i] + " failed on their rank (" +
                     outcomes[i].error + "); its missing stages run again on rank 0");
  }
  else if (opt.jobs > 1 && in.set.specimens.size() > 1)
  {
    log::info("report: the stages of " + std::to_string(names.size()) + " specimens in " +
              std::to_string(opt.jobs) + " worker processes");
    for (const auto& f : report_stage::run_report_workers(names, opt.jobs))
      log::warning("report: the worker of " + f +
                   " failed; its missing stages run again in this process");
  }
  return true;
}

// Step 7: the report from the cache (rank 0 alone), the inputs it names, its figures and files.
void assemble(const ReportOptions&                opt,
              const ReportInputs&                 in,
              const std::vector<compare::Method>& methods,
              const compare::MethodContext&       ctx,
              const std::string&                  command_line)
{
  compare::Report report;
  {
    fem::RankLocalScope local; // rank 0 alone (the cache holds the other ranks' stages)
    report = compare::build_report(in.set, methods, in.scb.value, in.scb.source, ctx);
  }
  report.machine = compare::this_machine(fem::backend_versions());
  report.inputs  = {{"specimen file", fs::absolute(opt.specimens).string()},
                    {"reference values",
                     in.have_refs ? fs::absolute(in.ref_path).string() : std::string("none")}};
  if (selected(opt, "table"))
    report.inputs.push_back({"Y* table", fs::absolute(in.table_path).string()});
  if (in.validity.count("isrm"))
    report.inputs.push_back(
        {"ISRM validity range", fs::absolute(in.validity.at("isrm").path).string()});
  if (selected(opt, "g_method"))
  {
    report.inputs.push_back({"DEM scene", fs::absolute(opt.dem_scene).string()});
    if (opt.dem_material != "none")
      report.inputs.push_back({"DEM material", fs::absolute(opt.dem_material).string()});
  }
  if (!opt.fem_convergence.empty())
    report.inputs.push_back(
        {"FEM convergence study", fs::absolute(opt.fem_convergence).string()});
  if (!opt.dem_resolution.empty())
    report.inputs.push_back({"DEM resolution study", fs::absolute(opt.dem_resolution).string()});
  log::info("report: figures");
  report.figures = compare::report_figures(report, {opt.fem_convergence, opt.dem_resolution});
  compare::write_report(report, opt.out, command_line, !opt.no_png);
  log::info("wrote " + opt.out + "/report.html, report.md, results.json");
}
} // namespace

void run_report(ReportOptions opt, const std::string& command_line)
{
  // Everything that can be wrong with the input is checked before anything is written.
  ReportInputs in = read_inputs(opt);
  choose_methods(opt, in);
  in.dem_runs = runs_by_specimen(opt.dem_runs, in.set, "--dem-run", dem_run::summary_json);
  in.fem_runs = runs_by_specimen(opt.fem_runs, in.set, "--fem-run", "ystar.json");
  check_studies(opt, in);
  ReportMethods rm = build_methods(opt, in);
  compare::MethodContext ctx;
  ctx.out_dir   = opt.out;
  ctx.cache_dir = opt.out + "/cache";
  measure_sigma_t(opt, rm, ctx);
  ctx.threads = opt.threads;
  if (run_stages(opt, in, rm.methods, ctx))
    assemble(opt, in, rm.methods, ctx, command_line);
}
} // namespace ccnbd::pipeline
