// ccnbd gmethod DIR: the G-method on a DEM run directory (docs/gmethod.md).
#include "commands.hpp"
#include "ccnbd/pipeline/dem_resolution.hpp"
#include "ccnbd/core/dem_run_contract.hpp"

#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/dem/scene.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace ccnbd::cli
{
namespace
{
meshes::ChevronGeometry geometry_of_run(const std::string& dir,
                                        const std::string& specimens,
                                        const std::string& name)
{
  if (!specimens.empty())
  {
    return meshes::ChevronGeometry::of(read_specimens(specimens).find(name, "--specimen"));
  }
  const std::string path = dem_run::path(dir, dem_run::summary_json);
  std::ifstream     in(path);
  if (!in)
    throw InputError(dir + ": no summary.json naming the scene or the geometry; give "
                           "--specimens FILE --specimen NAME");
  const auto j = nlohmann::json::parse(in);
  // A DEM run names its scene; the scene names the specimen and its chevron geometry.
  if (j.contains("scene") && j["scene"].is_string() && std::filesystem::exists(j["scene"].get<std::string>()))
  {
    const auto scene = dem::read_scene(j["scene"].get<std::string>());
    if (scene.chevron)
      return *scene.chevron;
    throw InputError(path + ": the run's scene " + scene.path + " is a '" + dem::to_string(scene.shape) +
                     "' specimen, not a chevron-notched disc");
  }
  const auto& s = j.contains("geometry") ? j["geometry"] : j;
  for (const char* k : {"R_m", "B_m", "a0_m", "a1_m"})
    if (!s.contains(k))
      throw InputError(path + ": no '" + std::string(k) +
                       "' (geometry); give --specimens FILE --specimen NAME");
  return meshes::ChevronGeometry::from_notch(s["R_m"], s["B_m"], s["a0_m"], s["a1_m"]);
}

void add_gmethod(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string           dir, out, specimens, specimen;
    double                E_GPa = 0, nu = -2;
    compare::GMethodOptions g;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
    "gmethod",
    "The G-method (Xu et al., Sect. 3): fracture outline from the AE events of a DEM run, "
    "fracture area, accumulated fracture energy E_s (Eq. 8) against area, regression groups "
    "about the peak force (Table 3) and K_IC = sqrt(G E/(1-nu^2)). Reads DIR/ae_events.csv and "
    "DIR/energy.csv; writes gmethod.json, energy_area.csv, fronts.csv, critical_front.csv and "
    "SVG figures.");
  cmd->add_option("dir", opt->dir, "DEM run directory")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--out", opt->out, "output directory (default: DIR/gmethod)");
  cmd->add_option("--E", opt->E_GPa, "Young's modulus of the bonded material [GPa]")
    ->required()
    ->check(CLI::PositiveNumber);
  cmd->add_option("--nu", opt->nu, "Poisson's ratio of the bonded material")
    ->required()
    ->check(CLI::Range(-0.999, 0.499));
  cmd->add_option("--specimens", opt->specimens, "specimen file (if DIR has no geometry)")
    ->check(CLI::ExistingFile);
  cmd->add_option("--specimen", opt->specimen, "specimen name in --specimens");
  cmd->add_option("--groups", opt->g.n_groups, "number of regression groups")
    ->check(CLI::Range(1, 100));
  cmd->add_option("--min-half-width", opt->g.min_half_width,
                  "samples each side of the peak in the narrowest group")
    ->check(CLI::Range(1, 100000));
  cmd->add_option("--max-fraction", opt->g.max_fraction,
                  "widest group as a fraction of the samples on the shorter side of the peak")
    ->check(CLI::Range(0.01, 1.0));
  cmd->add_option("--subtract-damping", opt->g.subtract_damping,
                  "E_s without the work of numerical damping (E_d_J column), true or false")
    ->capture_default_str();
  cmd->add_option("--slices", opt->g.rule.slices, "thickness slices of the outline rule")
    ->check(CLI::Range(1, 1000));
  cmd->add_option("--gap-factor", opt->g.rule.gap_factor,
                  "largest gap in a crack run, in median event spacings")
    ->check(CLI::PositiveNumber);
  cmd->callback([opt, &common] {
    const auto g      = geometry_of_run(opt->dir, opt->specimens, opt->specimen);
    auto       events = compare::read_ae_events(dem_run::path(opt->dir, dem_run::ae_events_csv));
    auto       energy = compare::read_energy_samples(dem_run::path(opt->dir, dem_run::energy_csv),
                                                        dem_run::path(opt->dir, dem_run::force_displacement_csv), opt->g.subtract_damping);
    opt->g.E          = 1e9 * opt->E_GPa;
    opt->g.nu         = opt->nu;
    opt->g.elastic_source = "given on the command line (--E, --nu)";
    opt->g.resolution = pipeline::resolution_of_run(opt->dir);
    const auto r      = compare::run_gmethod(std::move(events), std::move(energy), g, opt->g);
    const std::string out = opt->out.empty() ? opt->dir + "/gmethod" : opt->out;
    compare::write_gmethod_outputs(r, opt->g, g, out, common.command_line);
    std::printf("G-method: %zu AE events, %zu energy samples, peak %.1f N\n", r.n_events,
                r.samples.size(), r.samples.empty() ? 0.0 : r.samples[r.regression.peak_index].force);
    for (const auto& grp : r.regression.groups)
      std::printf("  group %d: n = %d, G = %.2f J/m^2, R^2 = %.4f, F = %.4g, p = %.3g\n",
                  grp.index, grp.fit.n, grp.fit.slope, grp.fit.r2, grp.fit.f_stat, grp.fit.p_value);
    std::printf("G = %.2f +- %.2f J/m^2; K_IC = %.3f MPa m^0.5 (plane strain), %.3f (plane stress)\n",
                r.regression.G_mean, r.regression.G_sd, r.kic_plane_strain / 1e6,
                r.kic_plane_stress / 1e6);
    for (const auto& w : r.warnings)
      log::warning("G-method: " + w);
    log::info("wrote " + dem_run::path(out, dem_run::gmethod_json));
  });
}
} // namespace

static const Registrar registrar("60-gmethod", add_gmethod);
} // namespace ccnbd::cli
