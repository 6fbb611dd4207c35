// ccnbd gmethod-study: the G-method resolution study of issue 6 (docs/gmethod-study.md). Runs the
// DEM scene of each level (several seeds at the coarsest levels), the G-method on each run, and
// writes study_runs.csv, study_levels.csv, study.json and study.svg/.png (K_IC +- sd against
// wall time). The runs are an ensemble over MPI ranks (pipeline/ensemble.hpp): one result file
// per run in members/, so an interrupted study continues where it stopped.
#include "commands.hpp"

#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/core/dem_run_contract.hpp"
#include "ccnbd/compare/gmethod_study.hpp"
#include "ccnbd/core/png.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/scene.hpp"
#include "ccnbd/core/hash.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/pipeline/ensemble.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ccnbd::cli
{
namespace
{
namespace fs = std::filesystem;

struct StudyArgs
{
  std::vector<std::string> levels;
  std::string              out;
  int                      seeds = 5, seeded_levels = 2, threads = 1;
  double                   E_GPa = 0, nu = -2, tolerance = 0.03;
};

/// The scene of one run: the level's scene with its seed, snapshots off and an absolute specimen
/// file (the copy lives in the run folder).
std::string scene_text(const std::string& level_path, long seed)
{
  ParameterSet p = dem::scene_parameters();
  p.parse_file(level_path);
  fs::path sp = p.text("scene.specimens");
  if (sp.is_relative())
    sp = fs::absolute(fs::path(level_path).parent_path() / sp).lexically_normal();
  p.set("scene.specimens", sp.string(), "gmethod-study");
  p.set("scene.seed", std::to_string(seed), "gmethod-study");
  p.set("run.snapshots", "no", "gmethod-study");
  return p.to_string();
}

/// A run's record (the ensemble member's result) as a StudyRun; `cost` holds its wall time.
compare::StudyRun study_run(const nlohmann::json& j, const nlohmann::json& cost)
{
  compare::StudyRun r;
  r.level        = j.at("level");
  r.radius_mean  = j.at("radius_mean_m");
  r.seed         = j.at("seed");
  r.particles    = j.at("particles");
  r.steps        = j.at("steps");
  r.ae_events    = j.at("ae_events");
  r.peak_force   = j.at(dem_run::key::peak_force);
  r.G            = j.at("G_J_per_m2");
  r.kic          = j.at("kic_plane_strain_Pa_sqrt_m");
  r.r2_min       = j.at("r2_min");
  r.r2_mean      = j.at("r2_mean");
  r.warnings     = j.at("warnings");
  r.wall_seconds = cost.value("wall_s", 0.0);
  return r;
}

/// One DEM run of the study and its G-method (an ensemble member: one rank, a.threads threads).
/// Returns {"result": the record, "cost": {"wall_s", "threads"}}; the record is the same for
/// any thread or rank count (the DEM is bit-identical over threads).
nlohmann::json run_one(const StudyArgs& a,
                       const std::string& level_path,
                       long               seed,
                       const std::string& command_line)
{
  const std::string level = fs::path(level_path).stem().string();
  const fs::path    dir   = fs::path(a.out) / "runs" / (level + "-seed" + std::to_string(seed));
  const std::string text  = scene_text(level_path, seed);
  write_file_atomic((dir / "scene.toml").string(), text);
  const auto scene = dem::read_scene((dir / "scene.toml").string());
  if (!scene.chevron)
    throw InputError(level_path + ": key 'scene.shape': the G-method needs a ccnbd scene");
  log::info("gmethod study: " + level + " seed " + std::to_string(seed) + " ...");
  const auto      t0 = std::chrono::steady_clock::now();
  dem::RunOptions o;
  o.out_dir      = (dir / "dem").string();
  o.threads      = a.threads;
  o.command_line = command_line;
  const auto dem = dem::run_scene((dir / "scene.toml").string(), o);
  compare::GMethodOptions g;
  g.E              = 1e9 * a.E_GPa;
  g.nu             = a.nu;
  g.elastic_source = "given on the command line (--E, --nu)";
  auto ev          = compare::read_ae_events(dem_run::path(o.out_dir, dem_run::ae_events_csv));
  auto en          = compare::read_energy_samples(
      dem_run::path(o.out_dir, dem_run::energy_csv), dem_run::path(o.out_dir, dem_run::force_displacement_csv), g.subtract_damping);
  const auto gm = compare::run_gmethod(std::move(ev), std::move(en), *scene.chevron, g);
  compare::write_gmethod_outputs(gm, g, *scene.chevron, (dir / "gmethod").string(), command_line);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double r2_min = gm.regression.groups.empty() ? 0 : 1, r2_mean = 0;
  for (const auto& grp : gm.regression.groups)
  {
    r2_min = std::min(r2_min, grp.fit.r2);
    r2_mean += grp.fit.r2 / static_cast<double>(gm.regression.groups.size());
  }
  nlohmann::json j{{"level", level},
                   {"radius_mean_m", 0.5 * (scene.material.radius_min + scene.material.radius_max)},
                   {"seed", seed},
                   {"particles", dem.summary.at("particles")},
                   {"steps", dem.summary.at("steps")},
                   {"ae_events", static_cast<long>(gm.n_events)},
                   {"peak_force_N", dem.summary.at(dem_run::key::peak_force)},
                   {"G_J_per_m2", gm.regression.G_mean},
                   {"kic_plane_strain_Pa_sqrt_m", gm.kic_plane_strain},
                   {"r2_min", r2_min},
                   {"r2_mean", r2_mean},
                   {"warnings", static_cast<int>(gm.warnings.size())},
                   {"warning_texts", gm.warnings}};
  nlohmann::json rec = j;
  rec["wall_s"]      = wall;
  rec["threads"]     = a.threads;
  write_json_summary((dir / "record.json").string(), rec, command_line);
  const auto r = study_run(j, {{"wall_s", wall}});
  char       buf[256];
  std::snprintf(buf,
                sizeof buf,
                "%s seed %ld: %ld particles, peak %.1f N, G %.2f J/m^2, K_IC %.4f MPa m^0.5, "
                "R^2 >= %.4f, %ld AE events, %.0f s",
                level.c_str(),
                seed,
                r.particles,
                r.peak_force,
                r.G,
                r.kic / 1e6,
                r.r2_min,
                r.ae_events,
                wall);
  log::info(std::string("gmethod study: ") + buf);
  return {{"result", j}, {"cost", {{"wall_s", wall}, {"threads", a.threads}}}};
}

void add_study(CLI::App& app, Common& common)
{
  auto  a   = std::make_shared<StudyArgs>();
  auto* cmd = app.add_subcommand(
      "gmethod-study",
      "G-method resolution study: runs the DEM scene of every level (--seeds seeds at "
      "the --seeded-levels coarsest levels, the scene's own seed at the others; seed k is the "
      "scene seed + k), the G-method on each run, and writes study_runs.csv, study_levels.csv, "
      "study.json (the cheapest level within --tolerance of the finest) and study.svg and .png (K_IC +- "
      "sd against wall time). Finished runs are reused.");
  cmd->add_option("levels", a->levels, "scene files of the levels (ccnbd scenes)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", a->out, "output folder")->required();
  cmd->add_option("--E", a->E_GPa, "Young's modulus of the bonded material [GPa]")
      ->required()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--nu", a->nu, "Poisson's ratio of the bonded material")
      ->required()
      ->check(CLI::Range(-0.999, 0.499));
  cmd->add_option("--seeds", a->seeds, "seeds at the coarsest levels")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seeded-levels", a->seeded_levels, "how many of the coarsest levels get --seeds")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--tolerance", a->tolerance, "relative K_IC tolerance against the finest level")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  cmd->add_option("-t,--threads", a->threads, "OpenMP threads of each DEM run")
      ->check(CLI::Range(1, 1024));
  cmd->callback(
      [a, &common]
      {
        // Coarsest level first (largest mean radius), so that a study cut short has the cheap
        // levels complete.
        std::vector<std::pair<double, std::string>> lv;
        for (const auto& l : a->levels)
        {
          const auto s = dem::read_scene(l);
          if (!s.chevron)
            throw InputError(l + ": key 'scene.shape': value '" + dem::to_string(s.shape) +
                             "' (the G-method study needs ccnbd scenes)");
          lv.push_back({-(s.material.radius_min + s.material.radius_max), l});
        }
        std::stable_sort(lv.begin(), lv.end());
        // The runs as an ensemble (pipeline/ensemble.hpp): under mpirun the ranks share them,
        // each run on one rank with --threads threads; one file per run in members/, so a
        // killed study resumes without rerunning a finished one.
        std::vector<pipeline::EnsembleMember> members;
        std::vector<std::pair<std::string, long>> jobs;
        for (std::size_t i = 0; i < lv.size(); ++i)
        {
          const long base =
              dem::read_scene(lv[i].second).params.integer("scene.seed");
          const int n = static_cast<int>(i) < a->seeded_levels ? a->seeds : 1;
          for (int k = 0; k < n; ++k)
          {
            const std::string level = fs::path(lv[i].second).stem().string();
            jobs.push_back({lv[i].second, base + k});
            members.push_back({level + "-seed" + std::to_string(base + k),
                               "gmethod-study run 1; E " + std::to_string(a->E_GPa) + " GPa, nu " +
                                   std::to_string(a->nu) + "; scene " +
                                   fnv1a(scene_text(lv[i].second, base + k))});
          }
        }
        pipeline::EnsembleOptions eo;
        eo.folder = (fs::path(a->out) / "members").string();
        eo.label  = "gmethod study";
        const auto rep = pipeline::run_ensemble(
            members,
            [&](std::size_t i)
            { return run_one(*a, jobs[i].first, jobs[i].second, common.command_line); },
            eo);
        if (!rep.complete)
        {
          std::string f;
          for (const auto& x : rep.failed)
            f += "\n  " + x;
          throw std::runtime_error("gmethod study: " + std::to_string(rep.failed.size()) +
                                   " runs failed (run the same command to retry them):" + f);
        }
        if (fem::mpi_rank() != 0)
          return;
        std::vector<compare::StudyRun> runs;
        for (const auto& m : members)
          runs.push_back(study_run(*pipeline::read_member(eo.folder, m),
                                   pipeline::read_member_cost(eo.folder, m)));
        {
          const auto s = compare::summarize_study(runs, a->tolerance);
          write_file_atomic(a->out + "/study_runs.csv", compare::runs_csv(runs));
          write_file_atomic(a->out + "/study_levels.csv", compare::levels_csv(s));
          write_file_atomic(a->out + "/study.svg", compare::study_svg(s));
          if (have_svg_to_png())
            png_from_svg(a->out + "/study.svg");
          auto j       = compare::to_json(s);
          j["E_Pa"]    = 1e9 * a->E_GPa;
          j["nu"]      = a->nu;
          j["threads"] = a->threads;
          j["mpi_ranks"] = fem::mpi_size();
          write_json_summary(a->out + "/study.json", j, common.command_line);
        }
        const auto s = compare::summarize_study(runs, a->tolerance);
        for (const auto& L : s.levels)
          std::printf("%-20s r = %.3f mm, %d runs, %.0f particles, K_IC = %.4f +- %.4f MPa m^0.5 "
                      "(%+.2f %% vs finest), R^2 >= %.4f, %.0f AE events, %.0f s per run\n",
                      L.level.c_str(),
                      L.radius_mean * 1e3,
                      L.runs,
                      L.particles,
                      L.kic_mean / 1e6,
                      L.kic_sd / 1e6,
                      100 * L.kic_rel_to_finest,
                      L.r2_min,
                      L.ae_events,
                      L.wall_mean);
        std::printf("%s\n", s.note.c_str());
        log::info("wrote " + a->out + "/study.json");
      });
}
} // namespace

static const Registrar registrar("61-gmethod-study", add_study);
} // namespace ccnbd::cli
