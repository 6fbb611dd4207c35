// ccnbd ystar: Y*(alpha) and Y*_min by FEM under the straight-through crack assumption, for the
// specimens of a specimen file (fem/include/ccnbd/fem/ystar.hpp), with an optional mesh study.
#include "commands.hpp"
#include "front_commands.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/format.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/core/svg_plot.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/pipeline/ystar_study.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ccnbd::cli
{
namespace
{
void write_outputs(const fem::YstarResult& r, const std::string& dir, const std::string& cmd)
{
  write_json_summary((std::filesystem::path(dir) / "ystar.json").string(), fem::to_json(r), cmd);
  write_file_atomic((std::filesystem::path(dir) / "front_K.csv").string(), fem::front_csv(r));
  write_file_atomic((std::filesystem::path(dir) / "parameters.toml").string(), r.parameters_text);
  svg::Plot plot;
  plot.title          = r.specimen.name + ": Y*(alpha), straight-through crack, FEM";
  plot.xlabel         = "alpha = a/R";
  plot.ylabel         = "Y* = K B sqrt(D)/P";
  const char* names[] = {
      "energy-averaged", "mid-thickness", "mean K", "compliance", "morph check (same mesh)"};
  for (int d = 0; d < 5; ++d)
  {
    svg::Series sr;
    sr.label = names[d];
    sr.style = svg::Series::Style::line_points;
    for (const auto& p : r.curve)
    {
      const double y[] = {p.Y_energy, p.Y_mid, p.Y_meanK, p.Y_compliance, p.Y_morph};
      if (y[d] > 0)
      {
        sr.x.push_back(p.alpha);
        sr.y.push_back(y[d]);
      }
    }
    if (d < 4 || !sr.x.empty()) // the morph series only when the check ran
      plot.series.push_back(sr);
  }
  write_file_atomic((std::filesystem::path(dir) / "ystar.svg").string(), svg::to_svg(plot));
}

void add_ystar(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string              specimens, specimen, out, params, mesh_params, front;
    std::vector<std::string> sets;
    bool                     convergence = false, no_vtu = false;
    int                      levels = 5;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "ystar",
      "Y*(alpha) = K B sqrt(D)/P by 3D FEM (deal.II, P2 tets, 1/8 model, Hertz load patch, "
      "domain integrals) under the straight-through crack assumption, and Y*_min from a fitted "
      "minimum, for every specimen of a specimen file (or one). Writes ystar.json, front_K.csv, "
      "the solution at alpha_m (VTU) and parameters.toml per specimen; compares with the "
      "Ymin_wang2013 column when present.");
  cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file (docs/specimen-format.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--specimen", opt->specimen, "only this specimen (name); results go to --out");
  cmd->add_option("-o,--out", opt->out, "output folder (one sub-folder per specimen)")->required();
  cmd->add_option("--params", opt->params, "FEM parameter file (TOML; see parameters.toml)");
  cmd->add_option("--mesh-params", opt->mesh_params, "mesh parameter file (section [mesh])");
  cmd->add_option("--set", opt->sets, "override one parameter: key=value (repeatable)");
  cmd->add_flag("--convergence",
                opt->convergence,
                "mesh study: repeat the sweep on --levels meshes (h_front, h_global divided by "
                "1.3 per level); DoFs, wall time, Y*_min and its error vs the finest");
  cmd->add_option("--levels", opt->levels, "levels of the mesh study (>= 2)")
      ->check(CLI::Range(2, 8));
  cmd->add_flag("--no-vtu", opt->no_vtu, "skip the VTU at alpha_m (one solve less)");
  cmd->add_option("--front",
                  opt->front,
                  "Y* of one curved front polyline (CSV x_m,z_m) instead of the STCA sweep: the "
                  "same as `ccnbd front ystar` (needs --specimen)")
      ->check(CLI::ExistingFile);
  cmd->callback(
      [opt, &common]
      {
        if (!opt->front.empty())
        {
          if (opt->specimen.empty())
            throw InputError("--front: needs --specimen (one specimen per front)");
          run_front_ystar(FrontArgs{opt->specimens,
                                    opt->specimen,
                                    opt->out,
                                    opt->params,
                                    opt->mesh_params,
                                    opt->sets},
                          opt->front,
                          common.command_line);
          return;
        }
        fem::ensure_mpi();
        const bool   root = fem::mpi_rank() == 0;
        ParameterSet fp   = fem::ystar_parameters();
        ParameterSet mp   = fem::ystar_mesh_parameters();
        if (!opt->params.empty())
          fp.parse_file(opt->params);
        if (!opt->mesh_params.empty())
          mp.parse_file(opt->mesh_params);
        apply_key_values(opt->sets, fp, mp, "--set", "ystar.n_alpha=14");
        const SpecimenSet     set = read_specimens(opt->specimens);
        const std::vector<Specimen> chosen =
            opt->specimen.empty() ? set.specimens
                                  : std::vector<Specimen>{set.find(opt->specimen, "--specimen")};

        for (const auto& s : chosen)
        {
          const std::string dir  = opt->specimen.empty()
                                       ? (std::filesystem::path(opt->out) / s.name).string()
                                       : opt->out;
          const std::string work = (std::filesystem::path(dir) / "meshes").string();
          if (!opt->convergence)
          {
            const std::string vtu =
                opt->no_vtu ? "" : (std::filesystem::path(dir) / "solution_alpha_m.vtu").string();
            const auto r = fem::compute_ystar(s, fp, mp, work, vtu);
            if (!root)
              continue;
            write_outputs(r, dir, common.command_line);
            const auto& e = r.minima[0];
            std::cout << s.name << ": Y*_min = " << format_fixed(e.ymin, 4)
                      << " at alpha_m = " << format_fixed(e.alpha_m, 4)
                      << " (energy-averaged); mid-thickness " << format_fixed(r.minima[1].ymin, 4)
                      << ", mean K " << format_fixed(r.minima[2].ymin, 4)
                      << ", compliance (noisy: one mesh per alpha) " << format_fixed(r.minima[3].ymin, 4);
            if (s.ymin.count("wang2013"))
              std::cout << "; Wang 2013 " << format_fixed(s.ymin.at("wang2013"), 3) << " ("
                        << format_fixed(100 * (e.ymin / s.ymin.at("wang2013") - 1), 2) << " %)";
            double worst = 0;
            for (const auto& p : r.curve)
              if (p.G_morph > 0 && std::abs(p.G_morph / p.G_avg - 1) > std::abs(worst))
                worst = p.G_morph / p.G_avg - 1;
            if (worst != 0)
              std::cout << "; morph check: G_morph vs G_avg worst " << format_fixed(100 * worst, 3)
                        << " %";
            std::cout << "; load patch half-width " << format_fixed(r.patch_half_width * 1e3, 3) << " mm; "
                      << format_fixed(r.wall_s, 1) << " s\n";
            continue;
          }
          // mesh study (pipeline/ystar_study.hpp): level k divides h_front and h_global by 1.3^k
          const auto study = pipeline::ystar_mesh_study(s, fp, mp, opt->levels, work);
          if (!root)
            continue;
          for (const auto& L : study.levels)
            std::cout << s.name << " level " << L.level << ": " << L.max_dofs << " DoFs, "
                      << format_fixed(L.wall_s, 1) << " s, Y*_min = "
                      << format_fixed(L.ymin_energy, 5) << " ("
                      << format_fixed(100 * L.error_vs_finest, 3) << " % vs finest)\n";
          write_file_atomic((std::filesystem::path(dir) / "convergence.csv").string(), study.csv());
          write_file_atomic((std::filesystem::path(dir) / "convergence.svg").string(),
                            study.svg(s.name));
          write_json_summary((std::filesystem::path(dir) / "convergence.json").string(),
                             study.json(),
                             common.command_line);
          write_outputs(study.runs.back(), dir, common.command_line);
        }
      });
}
} // namespace

static const Registrar registrar("40-ystar", add_ystar);
} // namespace ccnbd::cli
