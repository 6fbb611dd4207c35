// DEM material file: the Table 2 file reads to the declared defaults; bad keys are rejected.
#include "ccnbd/core/error.hpp"
#include "ccnbd/dem/material.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace ccnbd;

TEST(DemMaterial, Table2FileEqualsTheDefaults)
{
  ParameterSet used = dem::material_parameters();
  const auto   m =
      dem::read_material(CCNBD_SOURCE_DIR "/data/materials/dazhou-sandstone-table2.toml", &used);
  const auto d = dem::read_material("");
  EXPECT_DOUBLE_EQ(m.radius_min, 0.35e-3);
  EXPECT_DOUBLE_EQ(m.radius_max, 0.39e-3);
  EXPECT_DOUBLE_EQ(m.density, 3131);
  EXPECT_DOUBLE_EQ(m.bond_tensile_strength, 20.5e6);
  EXPECT_DOUBLE_EQ(m.bond_shear_strength, 20.5e6);
  EXPECT_DOUBLE_EQ(m.radius_min, d.radius_min);
  EXPECT_DOUBLE_EQ(m.contact_modulus, d.contact_modulus);
  EXPECT_DOUBLE_EQ(m.bond_kn_ks, d.bond_kn_ks);
  EXPECT_DOUBLE_EQ(m.friction, d.friction);
  // The used parameters say which values came from the file.
  EXPECT_NE(used.to_string().find("radius_min = 0.00035"), std::string::npos);
}

namespace
{
std::string error_of(const std::string& text)
{
  const auto path = std::filesystem::temp_directory_path() / "ccnbd-test-material.toml";
  std::ofstream(path) << text;
  try
  {
    dem::read_material(path.string());
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(DemMaterial, BadInputIsRejectedWithFileLineKeyValueRange)
{
  EXPECT_NE(error_of("[bond]\ntensile_strength = -5\n")
                .find("ccnbd-test-material.toml:2: key 'bond.tensile_strength': value -5 is out of "
                      "range (valid range (0, inf) Pa)"),
            std::string::npos);
  EXPECT_NE(error_of("[bond]\nstrenght = 1\n").find("unknown key 'bond.strenght'"),
            std::string::npos);
  EXPECT_NE(
      error_of("[particle]\nradius_min = 0.5e-3\n")
          .find("key 'particle.radius_min': value 0.0005 exceeds particle.radius_max = 0.00039"),
      std::string::npos);
  EXPECT_NE(error_of("[particle]\nfriction = 0.5.1\n").find("is not a finite number"),
            std::string::npos);
}
