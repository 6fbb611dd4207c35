// ccnbd dem: the bonded-particle DEM engine (material parameters now; runs follow).
#include "commands.hpp"

#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/dem/material.hpp"

#include <iostream>

namespace ccnbd::cli
{
namespace
{
void add_dem(CLI::App& app, Common&)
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
  mat->add_option("-m,--material", opt->material,
                  "material file (TOML subset, SI units); omitted: the defaults")
    ->check(CLI::ExistingFile);
  mat->add_option("-o,--out", opt->out, "write the used parameters here instead of stdout");
  mat->callback([opt] {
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
}
} // namespace

static const Registrar registrar("40-dem", add_dem);
} // namespace ccnbd::cli
