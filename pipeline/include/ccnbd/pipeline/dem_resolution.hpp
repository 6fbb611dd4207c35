// The particle size of a DEM run and the fracture energy of a clean cut through its packing,
// for `ccnbd gmethod` and the report's G-method stage (docs/gmethod-study.md).
#pragma once

#include "ccnbd/compare/gmethod.hpp"
#include "ccnbd/core/dem_run_contract.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/dem/scene.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace ccnbd::pipeline
{
// The particle size of a DEM run and the energy a clean cut through its packing releases
// (compare::clean_cut_fracture_energy): null unless DIR has used_parameters.toml and a
// summary.json with the packing's solid fraction and coordination number.
inline nlohmann::json resolution_of_run(const std::string& dir)
{
  const auto params = dem_run::path(dir, dem_run::used_parameters), summary = dem_run::path(dir, dem_run::summary_json);
  if (!std::filesystem::exists(params) || !std::filesystem::exists(summary))
    return nullptr;
  std::ifstream in(summary);
  const auto    j    = nlohmann::json::parse(in, nullptr, false);
  const auto    pack = j.is_object() ? j.value("packing", nlohmann::json::object())
                                     : nlohmann::json::object();
  if (!pack.contains("solid_fraction") || !pack.contains("coordination_number"))
    return nullptr;
  dem::Material m;
  try
  {
    m = dem::read_scene(params).material;
  }
  catch (const InputError& e)
  {
    log::warning(std::string("G-method: no clean-cut energy (") + e.what() + ")");
    return nullptr;
  }
  const double r   = 0.5 * (m.radius_min + m.radius_max);
  const double phi = pack["solid_fraction"], Z = pack["coordination_number"];
  return {{"radius_mean_m", r},
          {"solid_fraction", phi},
          {"coordination_number", Z},
          {"bond_tensile_strength_Pa", m.bond_tensile_strength},
          {"bond_modulus_Pa", m.bond_modulus},
          {"bond_radius_multiplier", m.bond_radius_multiplier},
          {"G_clean_cut_J_per_m2",
           compare::clean_cut_fracture_energy(phi, Z, m.bond_radius_multiplier, r,
                                              m.bond_tensile_strength, m.bond_modulus)},
          {"rule", "G_clean_cut = 3 phi Z lambda^2 r sigma_t^2 / (8 E_b): the bond energy of a "
                   "clean planar cut through the packing, proportional to the particle radius "
                   "(docs/gmethod-study.md)"}};
}

} // namespace ccnbd::pipeline
