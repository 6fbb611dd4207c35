// ccnbd ystar-table: Y*_min over the validity range of the CCNBD as an MPI ensemble
// (pipeline/ystar_table_run.hpp), with the closed forms and the held-out check.
#include "commands.hpp"

#include "ccnbd/compare/validity.hpp"
#include "ccnbd/compare/ystar_table.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/core/version.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/pipeline/ystar_table_output.hpp"

#include <filesystem>
#include <iostream>

namespace ccnbd::cli
{
namespace
{
void add_ystar_table(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string              out, params, mesh_params, table_params;
    std::string              validity = "data/isrm-ccnbd-validity.csv";
    std::string              references = "data/dazhou-ccnbd.csv";
    std::vector<std::string> sets;
    long                     max_members = -1;
    int                      held_out = 24, smooth_degree = 4;
    unsigned                 seed = 1;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "ystar-table",
      "Y*_min of the CCNBD (ccnbd ystar: STCA, energy-averaged, with the mid-thickness and mean-K "
      "values) on a grid covering the ISRM validity range, the closed forms Y*_min = u exp(v "
      "alpha1) per (alpha0, alphaB) and one smooth fit, and a held-out check on random "
      "geometries off the grid. An ensemble: under mpirun -np N (or srun) the ranks share the "
      "geometries, each geometry on one rank; one result file per geometry (members/), so a "
      "killed run resumes where it stopped when given the same command. Writes ystar_table.csv, "
      "uv_table.csv, held_out.csv, references.csv, ystar_table.json, charts and parameters.toml. "
      "Exit status 3: stopped by --max-members before the table was complete.");
  cmd->add_option("-o,--out", opt->out, "output folder (resumes what it holds)")->required();
  cmd->add_option("--params", opt->params, "FEM parameter file of ccnbd ystar (TOML)");
  cmd->add_option("--mesh-params", opt->mesh_params, "mesh parameter file (section [mesh])");
  cmd->add_option("--table-params", opt->table_params, "grid parameter file (section [table])");
  cmd->add_option("--set", opt->sets,
                  "override one parameter: key=value (table.*, mesh.* or a FEM key; repeatable)");
  cmd->add_option("--validity", opt->validity, "validity range file (relative to the current folder)")
      ->capture_default_str();
  cmd->add_option("--references", opt->references,
                  "specimen file computed directly and marked on the charts (its Ymin_wang2013 "
                  "too); 'none' for none")
      ->capture_default_str();
  cmd->add_option("--held-out", opt->held_out, "random off-grid geometries of the held-out check")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "seed of the held-out geometries")->capture_default_str();
  cmd->add_option("--smooth-degree", opt->smooth_degree, "total degree of the smooth fit")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--max-members", opt->max_members,
                  "compute at most this many new geometries, then stop (exit 3); the same command "
                  "resumes (cluster jobs with a wall-time limit)")
      ->check(CLI::Range(0L, 1000000L));
  cmd->callback(
      [opt, &common]
      {
        fem::ensure_mpi();
        pipeline::TableRunOptions o;
        o.fem_params  = fem::ystar_parameters();
        o.mesh_params = fem::ystar_mesh_parameters();
        ParameterSet tp = compare::ystar_table_parameters();
        if (!opt->params.empty())
          o.fem_params.parse_file(opt->params);
        if (!opt->mesh_params.empty())
          o.mesh_params.parse_file(opt->mesh_params);
        if (!opt->table_params.empty())
          tp.parse_file(opt->table_params);
        pipeline::table_member_defaults(o.fem_params);
        for (const auto& kv : opt->sets)
        {
          const auto eq = kv.find('=');
          if (eq == std::string::npos)
            throw InputError("--set '" + kv + "': expected key=value (e.g. table.n_alpha0=4)");
          const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
          if (key == "ystar.mpi_mode")
            throw InputError("--set ystar.mpi_mode: fixed to 'serial' in ccnbd ystar-table (each "
                             "geometry on one rank)");
          (key.rfind("table.", 0) == 0  ? tp
           : key.rfind("mesh.", 0) == 0 ? o.mesh_params
                                        : o.fem_params)
              .set(key, value, "--set");
        }
        o.grid  = compare::table_grid(tp);
        o.range = compare::read_validity_range(opt->validity);
        compare::table_members(o.grid, o.range); // a grid with no valid geometry: refused now
        if (opt->references != "none")
          o.references = read_specimens(opt->references).specimens;
        o.out           = opt->out;
        o.max_new       = opt->max_members;
        o.held_out      = opt->held_out;
        o.seed          = opt->seed;
        o.smooth_degree = opt->smooth_degree;
        o.command_line  = common.command_line;
        const bool root = fem::mpi_rank() == 0;
        if (root)
          write_file_atomic((std::filesystem::path(o.out) / "parameters.toml").string(),
                            tp.to_string() + "\n" + o.fem_params.to_string() + "\n" +
                                o.mesh_params.to_string());
        const auto r = pipeline::run_ystar_table(o);
        for (const auto& f : r.grid_report.failed)
          log::warning("ystar-table: " + f);
        for (const auto& f : r.extra_report.failed)
          log::warning("ystar-table: " + f);
        const std::size_t total = r.grid_report.n_members + r.extra_report.n_members;
        const std::size_t done  = r.grid_report.n_finished_before + r.grid_report.n_computed +
                                 r.extra_report.n_finished_before + r.extra_report.n_computed;
        if (!r.complete)
        {
          if (!r.grid_report.failed.empty() || !r.extra_report.failed.empty())
            throw std::runtime_error(
                "ystar-table: " +
                std::to_string(r.grid_report.failed.size() + r.extra_report.failed.size()) +
                " geometries failed (messages above, and members/<id>.error.txt); the table is "
                "not written");
          if (root)
            std::cout << "ystar-table: " << done << " of " << total
                      << " geometries finished; run the same command again to resume\n";
          throw ExitStatus(3);
        }
        if (!root)
          return;
        std::vector<std::string> header = {
            "Y*_min of the CCNBD specimen over the ISRM validity range (" + opt->validity +
                "), computed by the ccnbd toolkit (" + version_string() + ")",
            "command: " + common.command_line,
            "method: 3D FEM of the 1/8 model, straight-through crack, Hertz load strip, domain "
            "integrals; Ymin_energy from G_avg = int J ds / L (the table's value), Ymin_mid at "
            "mid-thickness, Ymin_meanK the length-weighted mean K; docs/fem-ystar.md",
            "nu = " + std::to_string(o.fem_params.real("material.nu")) + ", h_front = " +
                std::to_string(o.mesh_params.real("mesh.h_front")) + " m, h_global = " +
                std::to_string(o.mesh_params.real("mesh.h_global")) + " m, n_alpha = " +
                std::to_string(o.fem_params.integer("ystar.n_alpha")),
            "flags (per geometry, from the crack lengths of the fitted minimum): none, "
            "front_too_short, near_alpha1, rings_disagree, domain_reaches_load_patch, "
            "domain_reaches_notch_walls, minimum_at_range_edge, unconverged"};
        const auto j = pipeline::write_ystar_table_outputs(r, o, header);
        std::cout << "ystar-table: " << r.table.rows.size() << " geometries, "
                  << j["geometries_flagged"] << " flagged; closed forms: u exp(v alpha1) max "
                  << 100 * r.uv.max_error << " %, rms " << 100 * r.uv.rms_error
                  << " %; smooth (degree " << r.smooth.degree << ") max "
                  << 100 * r.smooth.max_error << " %, rms " << 100 * r.smooth.rms_error
                  << " %; held-out (" << r.held_out.size() << ") table max "
                  << 100 * j["held_out"]["table_interpolation"]["max_abs_relative_error"].get<double>()
                  << " %; wrote " << o.out << "\n";
      });
}
} // namespace

static const Registrar registrar("41-ystar-table", add_ystar_table);
} // namespace ccnbd::cli
