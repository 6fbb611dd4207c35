// ccnbd geometry: saw radius, saw-centre offset, cut depth and ligament width b(a) of CCNBD discs.
#include "commands.hpp"

#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"

#include <cstdio>
#include <iostream>

namespace ccnbd::cli
{
namespace
{
void add_geometry(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string specimens, json;
    double      R = 0, B = 0, a0 = 0, a1 = 0;
    int         points = 11;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
    "geometry",
    "Chevron notch geometry (docs/geometry.md): from R, B, a0, a1 derive the saw radius Rs, the "
    "saw-centre offset zc, the cut depth per face and the ligament width b(a). Either a specimen "
    "file or --R/--B/--a0/--a1 in millimetres.");
  auto* spec = cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file")
                 ->check(CLI::ExistingFile);
  auto* r  = cmd->add_option("--R", opt->R, "disc radius [mm]");
  auto* b  = cmd->add_option("--B", opt->B, "disc thickness [mm]");
  auto* a0 = cmd->add_option("--a0", opt->a0, "notch half-length at mid-thickness [mm]");
  auto* a1 = cmd->add_option("--a1", opt->a1, "notch half-length at the faces [mm]");
  r->needs(b, a0, a1)->excludes(spec);
  cmd->add_option("--points", opt->points, "number of crack lengths in the b(a) table")
    ->check(CLI::Range(2, 1000));
  cmd->add_option("--json", opt->json, "write the JSON summary here (SI units)");
  cmd->callback([opt, &common, spec, r] {
    std::vector<std::pair<std::string, meshes::ChevronGeometry>> cases;
    if (*spec)
      for (const auto& s : read_specimens(opt->specimens).specimens)
        cases.emplace_back(s.name, meshes::ChevronGeometry::of(s));
    else if (*r)
      cases.emplace_back("given",
                         meshes::ChevronGeometry::from_notch(
                           1e-3 * opt->R, 1e-3 * opt->B, 1e-3 * opt->a0, 1e-3 * opt->a1));
    else
      throw CLI::RequiredError("--specimens or --R/--B/--a0/--a1");
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [name, g] : cases)
    {
      std::printf("%s: R = %.3f mm, B = %.3f mm, a0 = %.3f mm, a1 = %.3f mm\n"
                  "  saw radius Rs = %.3f mm (diameter %.2f mm), saw centre at z = +-%.3f mm, "
                  "cut depth per face %.3f mm\n  %10s %10s %12s\n",
                  name.c_str(), g.R * 1e3, g.B * 1e3, g.a0 * 1e3, g.a1 * 1e3, g.Rs * 1e3,
                  2e3 * g.Rs, g.zc * 1e3, g.cut_depth() * 1e3, "a/R", "a [mm]", "b(a) [mm]");
      nlohmann::json table = nlohmann::json::array();
      for (int k = 0; k < opt->points; ++k)
      {
        const double a = g.a0 + (g.a1 - g.a0) * k / (opt->points - 1);
        std::printf("  %10.4f %10.3f %12.3f\n", a / g.R, a * 1e3, g.ligament_width(a) * 1e3);
        table.push_back({{"a_m", a}, {"b_m", g.ligament_width(a)}});
      }
      out.push_back({{"specimen", name}, {"R_m", g.R}, {"B_m", g.B}, {"a0_m", g.a0},
                     {"a1_m", g.a1}, {"saw_radius_m", g.Rs}, {"saw_centre_offset_m", g.zc},
                     {"cut_depth_m", g.cut_depth()}, {"ligament_width", table}});
    }
    if (!opt->json.empty())
    {
      write_json_summary(opt->json, {{"geometry", out}}, common.command_line);
      log::info("wrote " + opt->json);
    }
  });
}
} // namespace

static const Registrar registrar("10-geometry", add_geometry);
} // namespace ccnbd::cli
