#include "ccnbd/dem/material.hpp"

#include "ccnbd/core/error.hpp"

#include <sstream>

namespace ccnbd::dem
{
// Defaults: Xu, Dai, Zhao, Xu & Liu, "Fracture toughness determination of CCNBD rock specimen
// via Griffith energy criterion incorporating realistic fracture profiles", Table 2.
ParameterSet material_parameters()
{
  ParameterSet p("DEM bonded-particle material (defaults: Table 2 of Xu et al., calibrated to "
                 "Dazhou sandstone)");
  const Range  pos = Range::positive();
  p.declare_real("particle.radius_min", 0.35e-3, pos, "m", "smallest particle radius");
  p.declare_real("particle.radius_max",
                 0.39e-3,
                 pos,
                 "m",
                 "largest particle radius (uniform in "
                 "[radius_min, radius_max])");
  p.declare_real("particle.density", 3131.0, pos, "kg/m^3", "particle density");
  p.declare_real("particle.youngs_modulus",
                 2.5e9,
                 pos,
                 "Pa",
                 "contact Young's modulus (gives the contact normal stiffness)");
  p.declare_real("particle.stiffness_ratio", 2.5, pos, "-", "contact normal/shear stiffness kn/ks");
  p.declare_real("particle.friction",
                 0.5,
                 Range::closed(0.0, 10.0),
                 "-",
                 "Coulomb friction coefficient of contacts and broken bonds");
  p.declare_real("bond.youngs_modulus", 2.5e9, pos, "Pa", "bond Young's modulus");
  p.declare_real("bond.stiffness_ratio", 2.5, pos, "-", "bond normal/shear stiffness kn/ks");
  p.declare_real("bond.tensile_strength", 20.5e6, pos, "Pa", "mean bond tensile strength");
  p.declare_real("bond.tensile_strength_sd",
                 0.0,
                 Range::closed(0.0, 1e12),
                 "Pa",
                 "standard deviation of the bond tensile strength (Table 2: +-0)");
  p.declare_real("bond.shear_strength", 20.5e6, pos, "Pa", "mean bond shear strength");
  p.declare_real("bond.shear_strength_sd",
                 0.0,
                 Range::closed(0.0, 1e12),
                 "Pa",
                 "standard deviation of the bond shear strength (Table 2: +-0)");
  p.declare_real("bond.friction_angle",
                 0.0,
                 Range::closed(0.0, 70.0),
                 "deg",
                 "bond friction angle: the shear strength grows by tan(angle) times the bond's "
                 "compressive normal stress (docs/dem-model.md Eq. 16a; 0: Table 2, no growth)");
  p.declare_real("bond.radius_multiplier",
                 1.0,
                 Range{0.0, 2.0, false, true},
                 "-",
                 "bond radius as a multiple of the smaller particle radius");
  return p;
}

Material material_from(const ParameterSet& p)
{
  Material m;
  m.radius_min               = p.real("particle.radius_min");
  m.radius_max               = p.real("particle.radius_max");
  m.density                  = p.real("particle.density");
  m.contact_modulus          = p.real("particle.youngs_modulus");
  m.contact_kn_ks            = p.real("particle.stiffness_ratio");
  m.friction                 = p.real("particle.friction");
  m.bond_modulus             = p.real("bond.youngs_modulus");
  m.bond_kn_ks               = p.real("bond.stiffness_ratio");
  m.bond_tensile_strength    = p.real("bond.tensile_strength");
  m.bond_tensile_strength_sd = p.real("bond.tensile_strength_sd");
  m.bond_shear_strength      = p.real("bond.shear_strength");
  m.bond_shear_strength_sd   = p.real("bond.shear_strength_sd");
  m.bond_radius_multiplier   = p.real("bond.radius_multiplier");
  m.bond_friction_angle      = p.real("bond.friction_angle");
  return m;
}

Material read_material(const std::string& path, ParameterSet* used)
{
  ParameterSet p = material_parameters();
  if (!path.empty())
    p.parse_file(path);
  Material m = material_from(p);
  if (m.radius_min > m.radius_max)
  {
    std::ostringstream os;
    os << (path.empty() ? "material" : path) << ": key 'particle.radius_min': value "
       << m.radius_min << " exceeds particle.radius_max = " << m.radius_max
       << " (valid range (0, radius_max] m)";
    throw InputError(os.str());
  }
  if (used)
    *used = p;
  return m;
}
} // namespace ccnbd::dem
