// The calibrated material file (dem/include/ccnbd/dem/calibrated_material.hpp): written from a
// calibration, read back to the same values, taken by its own scene and refused, naming both
// scenes and the keys that differ, by a scene of another resolution or another kind.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/dem/calibrated_material.hpp"
#include "ccnbd/dem/scene.hpp"

#include "calibration_scenes.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace ccnbd;
using namespace ccnbd::dem;
namespace fs = std::filesystem;

namespace
{
using test::modulus_scene;
using test::strength_scene;

std::string scratch(const std::string& name)
{
  return test::scratch("material", name, true);
}

// A converged two-iteration calibration, as calibrate() returns it.
std::pair<CalibrationOptions, CalibrationResult> a_calibration()
{
  CalibrationOptions o;
  o.strength_scene = strength_scene;
  o.modulus_scene  = modulus_scene;
  o.targets        = {1000.0, 3.66e9, 0.28};
  o.tolerance      = 0.02;
  o.seeds          = 3;
  o.command_line   = "ccnbd dem calibrate --strength-scene S --modulus-scene U";
  CalibrationResult r;
  CalibrationIteration a, b;
  a.iteration = 1;
  a.response.peak_force = 800.0, a.response.youngs_modulus = 1.5e9, a.response.poisson_ratio = 0.16;
  a.error_peak_force = -0.2, a.error_modulus = 1.5 / 3.66 - 1, a.error_poisson = 0.16 / 0.28 - 1;
  b.iteration = 2;
  b.factors   = {1.25, 2.44, 1.8};
  b.response.peak_force = 1005.0, b.response.youngs_modulus = 3.65e9, b.response.poisson_ratio = 0.279;
  b.error_peak_force = 0.005, b.error_modulus = 3.65 / 3.66 - 1, b.error_poisson = 0.279 / 0.28 - 1;
  r.iterations = {a, b};
  r.converged  = true;
  r.factors    = b.factors;
  return {o, r};
}
} // namespace

TEST(DemCalibratedMaterial, WrittenAndReadBack)
{
  const auto [o, r] = a_calibration();
  const std::string dir = scratch("rw"), path = dir + "/material.toml";
  write_file_atomic(path, calibrated_material_text(o, r));
  const auto m = read_calibrated_material(path);
  // The values are the strength scene's scaled by the factors (calibrated_scene_text).
  ParameterSet q = scene_parameters();
  q.parse_file(strength_scene);
  EXPECT_DOUBLE_EQ(m.values.at("bond.tensile_strength"), 1.25 * q.real("bond.tensile_strength"));
  EXPECT_DOUBLE_EQ(m.values.at("bond.youngs_modulus"), 2.44 * q.real("bond.youngs_modulus"));
  EXPECT_DOUBLE_EQ(m.values.at("particle.youngs_modulus"), 2.44 * q.real("particle.youngs_modulus"));
  EXPECT_DOUBLE_EQ(m.values.at("bond.stiffness_ratio"), 1.8 * q.real("bond.stiffness_ratio"));
  EXPECT_EQ(m.values.size(), calibrated_keys().size());
  EXPECT_DOUBLE_EQ(m.target_peak_force, 1000.0);
  EXPECT_DOUBLE_EQ(m.peak_force, 1005.0);
  EXPECT_DOUBLE_EQ(m.youngs_modulus, 3.65e9);
  EXPECT_DOUBLE_EQ(m.poisson_ratio, 0.279);
  EXPECT_NEAR(m.error_peak_force, 0.005, 1e-12);
  EXPECT_EQ(m.iterations, 2);
  EXPECT_EQ(m.seed_strength, q.integer("scene.seed"));
  EXPECT_EQ(m.seeds_strength, 3);
  EXPECT_EQ(m.specimen, q.text("scene.specimen"));
  EXPECT_EQ(m.command, o.command_line);
  // The header holds the command and every iteration for a reader.
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("# command: " + o.command_line), std::string::npos);
  EXPECT_NE(text.find("#   2, 1.25, 2.44, 1.8, 1005 (+0.50 %)"), std::string::npos) << text;
  // A scene with the material: its overrides give the scene the calibrated values.
  ParameterSet s = scene_parameters();
  s.parse_text(read_text_file(strength_scene, "scene") + m.scene_overrides(), "scene+material");
  for (const auto& [k, v] : m.values)
    EXPECT_DOUBLE_EQ(s.real(k), v) << k;
  fs::remove_all(dir);
}

TEST(DemCalibratedMaterial, TakenByItsSceneRefusedByAnother)
{
  const auto [o, r] = a_calibration();
  const std::string dir = scratch("fit"), path = dir + "/material.toml";
  write_file_atomic(path, calibrated_material_text(o, r));
  const auto m = read_calibrated_material(path);
  EXPECT_NO_THROW(check_material_fits_scene(m, strength_scene));
  // The same scene with another seed, specimen or run length is the same scene.
  const std::string reseeded = dir + "/reseeded.toml";
  write_file_atomic(reseeded, read_text_file(strength_scene, "scene") +
                                  "\n[scene]\nseed = 99\n[run]\nmax_steps = 5\n");
  EXPECT_NO_THROW(check_material_fits_scene(m, reseeded));
  // Another particle size: refused, naming the material, both scenes, the key and both values.
  const std::string finer = dir + "/finer.toml";
  write_file_atomic(finer, read_text_file(strength_scene, "scene") +
                               "\n[particle]\nradius_min = 0.2e-3\nradius_max = 0.25e-3\n");
  try
  {
    check_material_fits_scene(m, finer);
    FAIL() << "a finer scene took the material";
  }
  catch (const InputError& e)
  {
    const std::string w = e.what();
    EXPECT_NE(w.find(path + ": the material was calibrated on the scene " + strength_scene +
                     ", not on " + finer),
              std::string::npos)
        << w;
    EXPECT_NE(w.find("2 parameters differ"), std::string::npos) << w;
    EXPECT_NE(w.find("particle.radius_min = 0.0002 in the scene"), std::string::npos) << w;
    EXPECT_NE(w.find("particle.radius_max = 0.00025 in the scene"), std::string::npos) << w;
  }
  // Another kind of scene (the UCS cylinder): refused too.
  EXPECT_THROW(check_material_fits_scene(m, modulus_scene), InputError);
  fs::remove_all(dir);
}

TEST(DemCalibratedMaterial, BadFilesNameTheKey)
{
  const std::string dir = scratch("bad");
  // A plain material file (Table 2) is not a calibrated material.
  try
  {
    read_calibrated_material(CCNBD_SOURCE_DIR "/data/materials/dazhou-sandstone-table2.toml");
    FAIL() << "Table 2 read as a calibrated material";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("not a calibrated key"), std::string::npos) << e.what();
  }
  const auto [o, r] = a_calibration();
  std::string text  = calibrated_material_text(o, r);
  // A missing scaled key.
  const std::string missing = dir + "/missing.toml";
  const auto        at      = text.find("shear_strength_sd");
  write_file_atomic(missing, text.substr(0, at) + text.substr(text.find('\n', at) + 1));
  try
  {
    read_calibrated_material(missing);
    FAIL() << "a file without bond.shear_strength_sd accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("key 'bond.shear_strength_sd' is missing"),
              std::string::npos)
        << e.what();
  }
  // A value out of range names the file, the key and the range.
  const std::string negative = dir + "/negative.toml";
  write_file_atomic(negative, text + "\n[bond]\ntensile_strength = -1\n");
  try
  {
    read_calibrated_material(negative);
    FAIL() << "a negative strength accepted";
  }
  catch (const InputError& e)
  {
    const std::string w = e.what();
    EXPECT_NE(w.find("tensile_strength"), std::string::npos) << w;
    EXPECT_NE(w.find("(0, inf)"), std::string::npos) << w;
  }
  fs::remove_all(dir);
}

// The shipped calibrated material predates the scene keys platen.elastic_speed_factor,
// platen.set_speed and time.density_scaling_quantile (its identity does not name them): its own
// scene, which leaves them at their defaults, still takes it (the report's main job); a copy of
// that scene with one of them set is refused, naming the key.
TEST(DemCalibratedMaterial, KeysAddedAfterTheCalibrationMatchAtTheirDefaults)
{
  const std::string material = CCNBD_SOURCE_DIR "/data/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml";
  const std::string scene    = CCNBD_SOURCE_DIR "/data/scenes/ccnbd-c8-coarse-jaws.toml";
  const auto        m        = read_calibrated_material(material);
  ASSERT_EQ(std::count_if(m.strength_identity.begin(),
                          m.strength_identity.end(),
                          [](const auto& kv) { return kv.first == "time.density_scaling_quantile"; }),
            0);
  EXPECT_NO_THROW(check_material_fits_scene(m, scene));
  const std::string dir = scratch("added_keys"), scaled = dir + "/scaled.toml";
  std::string text = read_text_file(scene, "scene");
  const auto  at   = text.find("[time]\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 7, "density_scaling_quantile = 0.1\n");
  write_file_atomic(scaled, text);
  try
  {
    check_material_fits_scene(m, scaled);
    FAIL() << "a density-scaled scene took the material";
  }
  catch (const InputError& e)
  {
    const std::string w = e.what();
    EXPECT_NE(w.find("1 parameter differs: time.density_scaling_quantile = 0.1 in the scene, (not "
                     "in the file) in the material's"),
              std::string::npos)
        << w;
  }
  fs::remove_all(dir);
}

