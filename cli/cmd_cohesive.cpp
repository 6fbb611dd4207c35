// ccnbd cohesive: the cohesive-crack model of the whole CCNBD test (fem/cohesive_ccnbd.hpp):
// load-displacement through the peak, energy books, crack fronts, VTU; optionally the inverse
// problem G_c(P_max) and K_IC,CZM; the G-method on the model's own energy (consistency check).
#include "commands.hpp"

#include "ccnbd/compare/stats.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/format.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/core/svg_plot.hpp"
#include "ccnbd/fem/cohesive_ccnbd.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace ccnbd::cli
{
namespace
{
/// G-method on the model's own books (paper Eq. 2-3): slope of the dissipated energy against the
/// cracked ligament area over the post-peak steps; it should return the model's G_c.
nlohmann::json gmethod_consistency(const fem::CcnbdCohesiveResult& r)
{
  std::vector<double> A, D;
  for (const auto& p : fem::gmethod_points(r))
  {
    A.push_back(p[0]);
    D.push_back(p[1]);
  }
  if (A.size() < 3 || A.front() == A.back())
    return {{"computed", false}, {"reason", "fewer than 3 post-peak steps with cracked area"}};
  const auto f = compare::linear_fit(A, D);
  return {{"computed", true},
          {"window", "post-peak steps with cracked area > 0"},
          {"n", f.n},
          {"G_slope_J_per_m2", f.slope},
          {"r2", f.r2},
          {"G_c_J_per_m2", r.law.G_c},
          {"ratio_to_G_c", f.slope / r.law.G_c}};
}

void write_all(const fem::CcnbdCohesiveResult& r, nlohmann::json j, const std::string& dir,
               const std::string& cmd)
{
  namespace fs = std::filesystem;
  j["gmethod_consistency"] = gmethod_consistency(r);
  write_json_summary((fs::path(dir) / "cohesive.json").string(), j, cmd);
  write_file_atomic((fs::path(dir) / "load_displacement.csv").string(),
                    fem::load_displacement_csv(r));
  write_file_atomic((fs::path(dir) / "energy.csv").string(), fem::energy_csv(r));
  write_file_atomic((fs::path(dir) / "fronts.csv").string(), fem::fronts_csv(r));
  write_file_atomic((fs::path(dir) / "cohesive_zone.csv").string(), fem::zone_csv(r.zone));
  write_file_atomic((fs::path(dir) / "cohesive_zone_peak.csv").string(),
                    fem::zone_csv(r.zone_at_peak));
  write_file_atomic((fs::path(dir) / "parameters.toml").string(), r.parameters_text);
  for (const auto& f : r.fronts)
    if (f.step == r.run.peak_step)
      write_file_atomic((fs::path(dir) / "front_at_peak.csv").string(),
                        fem::front_polyline_csv(f));
  svg::Plot   plot;
  svg::Series pd;
  plot.title  = r.specimen.name + ": cohesive model, load-displacement";
  plot.xlabel = "load-line displacement [mm]";
  plot.ylabel = "P [kN]";
  pd.label    = "cohesive model (G_c = " + format_fixed(r.law.G_c, 1) + " J/m^2)";
  pd.style    = svg::Series::Style::line_points;
  for (const auto& s : r.run.steps)
  {
    pd.x.push_back(1e3 * s.displacement);
    pd.y.push_back(1e-3 * s.P);
  }
  plot.series.push_back(pd);
  write_file_atomic((fs::path(dir) / "load_displacement.svg").string(), svg::to_svg(plot));
}

void add_cohesive(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string              specimens, specimen, out, params, mesh_params, reference;
    std::vector<std::string> sets;
    bool                     target = false, no_vtu = false, check_control = false;
    double                   pmax_N = 0;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "cohesive",
      "Cohesive-crack model of the whole CCNBD test (deal.II, 1/8 model, notch alone, bilinear "
      "or exponential traction-separation law on the ligament, Newton under displacement or "
      "opening control): load-displacement through the peak, energy books (balance checked), "
      "cohesive zone and crack fronts, VTU. --target-pmax finds G_c reproducing the measured "
      "P_max and K_IC,CZM = sqrt(G_c E/(1 - nu^2)).");
  cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file (docs/specimen-format.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--specimen", opt->specimen, "specimen name")->required();
  cmd->add_option("-o,--out", opt->out, "output folder")->required();
  cmd->add_option("--params", opt->params, "parameter file (TOML; see parameters.toml)");
  cmd->add_option("--mesh-params", opt->mesh_params, "mesh parameter file (section [mesh])");
  cmd->add_option("--set", opt->sets, "override one parameter: key=value (repeatable)");
  cmd->add_option("--reference", opt->reference,
                  "reference values (E, nu rows dem_E_ucs, dem_nu_ucs) unless material.E/nu are "
                  "set; default data/reference-kic.csv when it exists");
  cmd->add_flag("--target-pmax", opt->target,
                "inverse problem: find G_c whose P_max is the specimen's (or --pmax-N)");
  cmd->add_option("--pmax-N", opt->pmax_N, "target P_max [N] instead of the specimen's")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--check-control", opt->check_control,
                "also run under the other control mode and report the change of P_max");
  cmd->add_flag("--no-vtu", opt->no_vtu, "skip the VTU of the final state");
  cmd->callback(
      [opt, &common]
      {
        namespace fs = std::filesystem;
        fem::ensure_mpi();
        ParameterSet cp = fem::cohesive_parameters();
        ParameterSet mp = meshes::ccnbd_mesh_parameters();
        // defaults of this command: a cohesive zone of ~20 mm needs no 0.25 mm front mesh
        mp.set("mesh.h_front", "1.5e-3");
        mp.set("mesh.h_global", "6e-3");
        mp.set("mesh.refine_layers", "6");
        if (!opt->params.empty())
          cp.parse_file(opt->params);
        if (!opt->mesh_params.empty())
          mp.parse_file(opt->mesh_params);
        const std::vector<std::string> cp_keys =
            apply_key_values(opt->sets, cp, mp, "--set", "cohesive.G_c=90");
        // E and nu from the reference file unless given
        std::string ref = opt->reference;
        if (ref.empty() && fs::exists("data/reference-kic.csv"))
          ref = "data/reference-kic.csv";
        const auto given = [&](const std::string& k)
        {
          for (const auto& e : cp.entries())
            if (e.name == k && e.set_by_file)
              return true;
          return std::find(cp_keys.begin(), cp_keys.end(), k) != cp_keys.end();
        };
        if (!ref.empty())
        {
          const auto rv = read_reference_values(ref);
          if (!given("material.E") && rv.count("dem_E_ucs"))
            cp.set("material.E", std::to_string(rv.at("dem_E_ucs").value), ref);
          if (!given("material.nu") && rv.count("dem_nu_ucs"))
            cp.set("material.nu", std::to_string(rv.at("dem_nu_ucs").value), ref);
        }
        const SpecimenSet set = read_specimens(opt->specimens);
        const Specimen*   sp  = &set.find(opt->specimen, "--specimen");
        const std::string work = (fs::path(opt->out) / "mesh").string();
        const std::string vtu  = opt->no_vtu ? "" : (fs::path(opt->out) / "final.vtu").string();
        fs::create_directories(opt->out);

        fem::CcnbdCohesiveResult r;
        nlohmann::json           j;
        if (opt->target || opt->pmax_N > 0)
        {
          const double target = opt->pmax_N > 0 ? opt->pmax_N : sp->Pmax;
          auto         inv    = fem::find_gc_for_pmax(*sp, target, cp, mp, work);
          // the full curve at the G_c found
          r = fem::run_ccnbd_cohesive(*sp, cp, mp, work, vtu, inv.G_c);
          j = fem::to_json(r);
          nlohmann::json h = nlohmann::json::array();
          for (const auto& e : inv.history)
            h.push_back({{"G_c_J_per_m2", e[0]}, {"P_max_N", e[1]}});
          j["inverse"] = {{"P_target_N", target},        {"G_c_J_per_m2", inv.G_c},
                          {"P_max_achieved_N", inv.P_achieved},
                          {"K_IC_czm_Pa_sqrt_m", inv.K_IC}, {"converged", inv.converged},
                          {"evaluations", inv.evaluations}, {"history", h},
                          {"rel_tol", cp.real("inverse.rel_tol")}};
          if (!inv.converged)
            log::warning("cohesive: the inverse problem did not converge in " +
                         std::to_string(inv.evaluations) + " runs");
        }
        else
        {
          r = fem::run_ccnbd_cohesive(*sp, cp, mp, work, vtu);
          j = fem::to_json(r);
        }
        if (opt->check_control)
        {
          ParameterSet c2 = cp;
          const bool   disp = cp.text("control.mode") == "displacement";
          c2.set("control.mode", disp ? "opening" : "displacement");
          const auto r2 = fem::run_ccnbd_cohesive(*sp, c2, mp, work, "", r.law.G_c,
                                                  c2.real("inverse.stop_after_peak"));
          j["control_check"] = {{"other_mode", disp ? "opening" : "displacement"},
                                {"P_max_other_N", r2.run.P_max},
                                {"relative_change", r2.run.P_max / r.run.P_max - 1},
                                {"failure_other", r2.run.failure}};
        }
        write_all(r, j, opt->out, common.command_line);
        const double Ep = r.E / (1 - r.nu * r.nu);
        std::cout << sp->name << ": cohesive model P_max = " << format_fixed(r.run.P_max, 1)
                  << " N (measured " << format_fixed(sp->Pmax, 1) << " N), G_c = " << format_fixed(r.law.G_c, 2)
                  << " J/m^2, K_IC,CZM = " << format_fixed(1e-6 * std::sqrt(r.law.G_c * Ep), 4)
                  << " MPa m^0.5, sigma_t = " << format_fixed(1e-6 * r.law.sigma_t, 2) << " MPa; "
                  << r.run.steps.size() << " steps, " << format_fixed(r.run.wall_s, 1) << " s"
                  << (r.run.failure.empty() ? "" : "; FAILED: " + r.run.failure) << "\n";
        std::cout << "wrote " << (fs::path(opt->out) / "cohesive.json").string() << "\n";
      });
}
} // namespace

static const Registrar registrar("46-cohesive", add_cohesive);
} // namespace ccnbd::cli
