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
          // mesh study: level k divides h_front and h_global by 1.3^k
          const double hf0 = mp.real("mesh.h_front"), hg0 = mp.real("mesh.h_global");
          std::vector<fem::YstarResult> runs;
          for (int k = 0; k < opt->levels; ++k)
          {
            ParameterSet m = mp;
            m.set("mesh.h_front", std::to_string(hf0 / std::pow(1.3, k)));
            m.set("mesh.h_global", std::to_string(hg0 / std::pow(1.3, k)));
            runs.push_back(fem::compute_ystar(
                s, fp, m, (std::filesystem::path(work) / ("level" + std::to_string(k))).string()));
          }
          if (!root)
            continue;
          const double       fine = runs.back().minima[0].ymin;
          std::ostringstream csv;
          csv << "level,h_front_m,h_global_m,max_dofs,wall_s,ymin_energy,error_vs_finest,ymin_mid,"
                 "ymin_meanK,ymin_compliance\n";
          nlohmann::json j;
          int            pick = opt->levels - 1;
          for (int k = 0; k < opt->levels; ++k)
          {
            const auto& r    = runs[k];
            std::size_t dofs = 0;
            for (const auto& p : r.curve)
              dofs = std::max(dofs, p.n_dofs);
            const double err = r.minima[0].ymin / fine - 1;
            if (k < pick && std::abs(err) <= 0.005 && pick == opt->levels - 1)
              pick = k;
            csv << k << "," << hf0 / std::pow(1.3, k) << "," << hg0 / std::pow(1.3, k) << ","
                << dofs << "," << r.wall_s << "," << r.minima[0].ymin << "," << err << ","
                << r.minima[1].ymin << "," << r.minima[2].ymin << "," << r.minima[3].ymin << "\n";
            j["levels"].push_back({{"level", k},
                                   {"h_front_m", hf0 / std::pow(1.3, k)},
                                   {"max_dofs", dofs},
                                   {"wall_s", r.wall_s},
                                   {"ymin_energy", r.minima[0].ymin},
                                   {"error_vs_finest", err}});
            std::cout << s.name << " level " << k << ": " << dofs << " DoFs, " << format_fixed(r.wall_s, 1)
                      << " s, Y*_min = " << format_fixed(r.minima[0].ymin, 5) << " ("
                      << format_fixed(100 * err, 3) << " % vs finest)\n";
          }
          j["cheapest_level_within_0.5_percent"] = pick;
          write_file_atomic((std::filesystem::path(dir) / "convergence.csv").string(), csv.str());
          svg::Plot   chart;
          svg::Series err;
          chart.title  = s.name + ": |error of Y*_min| against the finest level vs wall time";
          chart.xlabel = "wall time of the sweep [s]";
          chart.ylabel = "|Y*_min / Y*_min(finest) - 1| [%]";
          err.label    = "energy-averaged Y*_min";
          err.style    = svg::Series::Style::line_points;
          for (int k = 0; k + 1 < opt->levels; ++k)
          {
            err.x.push_back(runs[k].wall_s);
            err.y.push_back(100 * std::abs(runs[k].minima[0].ymin / fine - 1));
          }
          chart.series.push_back(err);
          write_file_atomic((std::filesystem::path(dir) / "convergence.svg").string(),
                            svg::to_svg(chart));
          write_json_summary(
              (std::filesystem::path(dir) / "convergence.json").string(), j, common.command_line);
          write_outputs(runs.back(), dir, common.command_line);
        }
      });
}
} // namespace

static const Registrar registrar("40-ystar", add_ystar);
} // namespace ccnbd::cli
