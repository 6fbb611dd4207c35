// `gmethod_run DIR E_GPa NU [OUT_DIR]`: the same as `ccnbd gmethod DIR --E E_GPa --nu NU
// [--out OUT_DIR]` with the default options (compare::run_gmethod, docs/gmethod.md), linked
// against compare/ and dem/ alone, so that DEM studies (bench/dem_run) get their G-method
// without the CLI's FEM build. The geometry is the chevron of the run's scene (summary.json).
#include "ccnbd/pipeline/dem_resolution.hpp"
#include "ccnbd/core/dem_run_contract.hpp"

#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/dem/scene.hpp"

#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  if (argc < 4 || argc > 5)
  {
    std::cerr << "usage: gmethod_run DIR E_GPa NU [OUT_DIR]\n";
    return 2;
  }
  try
  {
    using namespace ccnbd;
    const std::string dir = argv[1];
    std::ifstream     in(dem_run::path(dir, dem_run::summary_json));
    if (!in)
      throw InputError(dir + ": no summary.json");
    const auto scene = dem::read_scene(nlohmann::json::parse(in).at("scene").get<std::string>());
    if (!scene.chevron)
      throw InputError(dir + ": the run's scene is not a chevron-notched disc");
    compare::GMethodOptions o;
    o.E              = 1e9 * std::atof(argv[2]);
    o.nu             = std::atof(argv[3]);
    o.elastic_source = "given on the command line (gmethod_run)";
    o.resolution     = pipeline::resolution_of_run(dir);
    const auto r = compare::run_gmethod(
      compare::read_ae_events(dem_run::path(dir, dem_run::ae_events_csv)),
      compare::read_energy_samples(dem_run::path(dir, dem_run::energy_csv), dem_run::path(dir, dem_run::force_displacement_csv), true),
      *scene.chevron, o);
    compare::write_gmethod_outputs(r, o, *scene.chevron, argc == 5 ? argv[4] : dir + "/gmethod",
                                   std::string("gmethod_run ") + argv[1]);
    std::cout << "G = " << r.regression.G_mean << " J/m^2, K_IC = " << r.kic_plane_strain / 1e6
              << " MPa m^0.5 (plane strain), " << r.events_to_peak << " events to the peak, alpha_eq "
              << r.peak_alpha_equivalent << ", " << r.warnings.size() << " warnings\n";
  }
  catch (const std::exception& e)
  {
    std::cerr << "gmethod_run: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
