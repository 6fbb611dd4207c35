// DEM micro-parameters of a bonded-particle material (paper, Table 2), declared once with their
// defaults, ranges, units and meaning; read from a material file (data/materials/*.toml).
#pragma once

#include "ccnbd/core/params.hpp"

#include <string>

namespace ccnbd::dem
{
struct Material
{
  // Particles
  double radius_min      = 0; ///< [m]
  double radius_max      = 0; ///< [m]
  double density         = 0; ///< [kg/m^3]
  double contact_modulus = 0; ///< particle (contact) Young's modulus [Pa]
  double contact_kn_ks   = 0; ///< normal to shear stiffness ratio [-]
  double friction        = 0; ///< Coulomb friction coefficient [-]
  // Bonds
  double bond_modulus             = 0; ///< [Pa]
  double bond_kn_ks               = 0; ///< [-]
  double bond_tensile_strength    = 0; ///< mean [Pa]
  double bond_tensile_strength_sd = 0; ///< standard deviation [Pa]
  double bond_shear_strength      = 0; ///< mean [Pa]
  double bond_shear_strength_sd   = 0; ///< standard deviation [Pa]
  double bond_radius_multiplier   = 0; ///< bond radius / min(r_i, r_j) [-]
  double bond_friction_angle      = 0; ///< [deg], Eq. 16a of docs/dem-model.md
};

/// The declared parameter set with Table 2 of the paper as defaults.
ParameterSet material_parameters();

/// Reads a material file (an empty path keeps the defaults) and checks cross-field rules
/// (radius_min <= radius_max). Throws InputError naming file, line, key, value and range.
Material read_material(const std::string& path, ParameterSet* used = nullptr);

/// The material held by a parameter set (after parsing).
Material material_from(const ParameterSet& p);
} // namespace ccnbd::dem
