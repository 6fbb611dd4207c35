// ccnbd dem: the bonded-particle DEM engine: material parameters, and runs of scene files.
#include "commands.hpp"

#include "ccnbd/core/dem_run_contract.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/dem/material.hpp"
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/scene.hpp"

#include <iostream>

namespace ccnbd::cli
{
namespace
{
void add_dem(CLI::App& app, Common& common)
{
  auto* dem = app.add_subcommand("dem", "Bonded-particle DEM of rock specimens.");
  dem->require_subcommand(1);

  struct Options
  {
    std::string material, out;
  };
  auto  opt = std::make_shared<Options>();
  auto* mat = dem->add_subcommand(
      "material",
      "Check a DEM material file and print every micro-parameter with its unit, range and meaning "
      "(defaults: Table 2 of the paper). The output is itself a valid material file.");
  mat->add_option("-m,--material",
                  opt->material,
                  "material file (TOML, SI units); omitted: the defaults")
      ->check(CLI::ExistingFile);
  mat->add_option("-o,--out", opt->out, "write the used parameters here instead of stdout");
  mat->callback(
      [opt]
      {
        ParameterSet used = dem::material_parameters();
        dem::read_material(opt->material, &used);
        if (opt->out.empty())
          std::cout << used.to_string();
        else
        {
          write_file_atomic(opt->out, used.to_string());
          log::info("wrote " + opt->out);
        }
      });

  struct RunArgs
  {
    std::string scene, out, resume;
    int         threads   = 1;
    long        max_steps = -1;
  };
  auto  ra  = std::make_shared<RunArgs>();
  auto* run = dem->add_subcommand(
      "run",
      "Pack, bond and load the specimen of a scene file (data/scenes/*.toml) to failure. Writes "
      "force_displacement.csv, energy.csv, ae_events.csv, summary.json, used_parameters.toml, "
      "VTU/PVD snapshots (60, 75, 90, 95, 100 % of the peak, post-peak 95 %) and checkpoints into "
      "DIR. Results do not depend on --threads.");
  run->add_option("scene", ra->scene, "scene file (TOML, SI units)")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("-o,--out", ra->out, "output folder")->required();
  run->add_option("-t,--threads", ra->threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  run->add_option("--resume", ra->resume, "continue from a checkpoint of the same scene")
      ->check(CLI::ExistingFile);
  run->add_option("--max-steps",
                  ra->max_steps,
                  "stop after this many steps (overrides "
                  "run.max_steps)")
      ->check(CLI::NonNegativeNumber);
  run->callback(
      [ra, &common]
      {
        dem::RunOptions o;
        o.out_dir      = ra->out;
        o.threads      = ra->threads;
        o.resume       = ra->resume;
        o.max_steps    = ra->max_steps;
        o.command_line = common.command_line;
        const auto  r  = dem::run_scene(ra->scene, o);
        const auto& j  = r.summary;
        std::cout << "peak force " << j[dem_run::key::peak_force].get<double>() << " N at displacement "
                  << j[dem_run::key::displacement_at_peak].get<double>() << " m; " << j["particles"]
                  << " particles, " << j["bonds"] << " bonds, " << j["broken_bonds"] << " broken; "
                  << j["steps"] << " steps; " << j["particle_steps_per_second"].get<double>()
                  << " particle-steps/s; energy imbalance "
                  << j["energy"]["imbalance_over_E_w_final"].get<double>() * 100 << " % of E_w\n"
                  << "wrote " << ra->out << "/summary.json\n";
      });

  add_subcommands(*dem, "dem", common); // e.g. `dem calibrate` (cmd_dem_*.cpp)
}
} // namespace

static const Registrar registrar("40-dem", add_dem);
} // namespace ccnbd::cli
