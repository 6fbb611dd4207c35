// Calibration (dem/include/ccnbd/dem/calibrate.hpp): E from a compression curve (closed form),
// factors applied to scene files, bad options, and the recovery of known micro-parameters on a
// tiny synthetic case: targets from a run with known factors, calibration from the defaults.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/params.hpp"
#include "ccnbd/dem/calibrate.hpp"
#include "ccnbd/dem/calibrated_material.hpp"
#include "ccnbd/dem/scene.hpp"

#include "calibration_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace ccnbd;
using namespace ccnbd::dem;
namespace fs = std::filesystem;

namespace
{
using test::modulus_scene;
using test::strength_scene;

std::string scratch(const std::string& name)
{
  return test::scratch("calibrate", name, false);
}
} // namespace

TEST(DemCalibrate, YoungsModulusFromCurve)
{
  // F = k d up to 80 % of the peak, then softening: E = k L / A from the 20-60 % window.
  const double        k = 2.0e7, A = 3e-4, L = 0.04, Fmax = 1000;
  std::vector<Sample> s;
  for (int i = 0; i <= 100; ++i)
  {
    Sample x;
    x.displacement = i * 1e-6;
    x.force        = std::min(k * x.displacement, 0.8 * Fmax + 0.1 * (k * x.displacement - 0.8 * Fmax));
    s.push_back(x);
  }
  const double fpk = s.back().force;
  EXPECT_GT(fpk, 0.8 * Fmax);
  EXPECT_NEAR(youngs_modulus_from_curve(s, A, L), k * L / A, 1e-9 * k * L / A);
  EXPECT_THROW(youngs_modulus_from_curve({}, A, L), std::invalid_argument);
}

TEST(DemCalibrate, FactorsAppliedToTheScene)
{
  const CalibrationFactors f{1.5, 0.5, 2.0};
  ParameterSet             p = scene_parameters();
  p.parse_text(calibrated_scene_text(strength_scene, f, 0.8), "calibrated");
  ParameterSet q = scene_parameters();
  q.parse_file(strength_scene);
  EXPECT_DOUBLE_EQ(p.real("bond.tensile_strength"), 1.5 * q.real("bond.tensile_strength"));
  EXPECT_DOUBLE_EQ(p.real("bond.shear_strength"), 1.5 * q.real("bond.shear_strength"));
  EXPECT_DOUBLE_EQ(p.real("bond.youngs_modulus"), 0.5 * q.real("bond.youngs_modulus"));
  EXPECT_DOUBLE_EQ(p.real("particle.youngs_modulus"), 0.5 * q.real("particle.youngs_modulus"));
  EXPECT_DOUBLE_EQ(p.real("bond.stiffness_ratio"), 2.0 * q.real("bond.stiffness_ratio"));
  EXPECT_DOUBLE_EQ(p.real("run.stop_force_fraction"), 0.8);
  EXPECT_EQ(p.text("run.snapshots"), "no");
  EXPECT_TRUE(fs::path(p.text("scene.specimens")).is_absolute());
  // Without a stop fraction the scene keeps its own run settings.
  ParameterSet r = scene_parameters();
  r.parse_text(calibrated_scene_text(strength_scene, f, 0), "calibrated");
  EXPECT_DOUBLE_EQ(r.real("run.stop_force_fraction"), q.real("run.stop_force_fraction"));
}

TEST(DemCalibrate, BadOptions)
{
  CalibrationOptions o;
  o.out_dir = scratch("bad");
  try
  {
    calibrate(o);
    FAIL() << "no target accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("no target"), std::string::npos) << e.what();
  }
  o.targets.peak_force = 1000;
  try
  {
    calibrate(o);
    FAIL() << "a target without its scene accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("strength scene"), std::string::npos) << e.what();
  }
  o.strength_scene = strength_scene;
  o.tolerance      = 2;
  try
  {
    calibrate(o);
    FAIL() << "tolerance 2 accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("tolerance 2 (valid range (0, 1))"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(o.out_dir + "/calibration.csv"));
}

TEST(DemCalibrate, RecoversKnownFactorsOnASyntheticCase)
{
  // Targets: what the tiny scenes give with strengths x1.3 and moduli x0.8.
  CalibrationOptions o;
  o.strength_scene = strength_scene;
  o.modulus_scene  = modulus_scene;
  o.threads        = 1;
  o.targets.peak_force = o.targets.youngs_modulus = 1; // both scenes are run
  const CalibrationFactors  truth{1.3, 0.8, 1.6};
  const CalibrationResponse t = evaluate(o, truth, scratch("truth"));
  ASSERT_GT(t.peak_force, 0);
  ASSERT_GT(t.youngs_modulus, 0);
  std::cout << "truth: P_max " << t.peak_force << " N, E " << t.youngs_modulus << " Pa ("
            << t.modulus_source << "), " << t.wall_seconds << " s\n";
  ASSERT_GT(t.poisson_ratio, 0);
  o.targets.peak_force     = t.peak_force;
  o.targets.youngs_modulus = t.youngs_modulus;
  o.targets.poisson_ratio  = t.poisson_ratio;
  o.tolerance              = 0.02;
  o.max_iterations         = 8;
  o.out_dir                = scratch("run");
  o.material_out           = o.out_dir + "/material.toml";
  const CalibrationResult r = calibrate(o);
  ASSERT_TRUE(r.converged);
  EXPECT_LE(r.iterations.size(), 8u);
  // Every target reached within the tolerance, as the material file records.
  const auto& last = r.iterations.back();
  EXPECT_LE(std::fabs(last.error_peak_force), 0.02);
  EXPECT_LE(std::fabs(last.error_modulus), 0.02);
  EXPECT_LE(std::fabs(last.error_poisson), 0.02);
  const auto m = read_calibrated_material(o.material_out);
  EXPECT_NEAR(m.peak_force, last.response.peak_force, 1e-8 * last.response.peak_force); // 9 digits
  EXPECT_NEAR(m.poisson_ratio, last.response.poisson_ratio, 1e-8);
  EXPECT_EQ(m.iterations, static_cast<int>(r.iterations.size()));
  EXPECT_NO_THROW(check_material_fits_scene(m, strength_scene));
  for (const auto& it : r.iterations)
    std::cout << "iteration " << it.iteration << ": strength " << it.factors.strength
              << ", modulus " << it.factors.modulus << " -> errors " << it.error_peak_force
              << ", " << it.error_modulus << "\n";
  // The known factors come back (the responses are matched to 2 %; P ~ s and E ~ m).
  EXPECT_NEAR(r.factors.strength, truth.strength, 0.03 * truth.strength);
  EXPECT_NEAR(r.factors.modulus, truth.modulus, 0.03 * truth.modulus);
  EXPECT_NEAR(r.factors.ratio, truth.ratio, 0.03 * truth.ratio);
  EXPECT_TRUE(fs::exists(o.out_dir + "/calibration.csv"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/calibration.json"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/calibrated_scene_strength.toml"));
  EXPECT_TRUE(fs::exists(o.out_dir + "/calibrated_scene_modulus.toml"));

  // Not converging within the bound: a clear error, the logs, no calibrated scene.
  CalibrationOptions f = o;
  f.modulus_scene.clear();
  f.targets.youngs_modulus = 0;
  f.targets.poisson_ratio  = 0;
  f.max_iterations         = 1;
  f.out_dir                = scratch("fail");
  f.material_out           = f.out_dir + "/material.toml";
  try
  {
    calibrate(f);
    FAIL() << "one iteration from a 30 % error converged";
  }
  catch (const CalibrationError& e)
  {
    EXPECT_NE(std::string(e.what()).find("did not converge in 1 iterations"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::exists(f.out_dir + "/calibration.csv"));
  EXPECT_FALSE(fs::exists(f.out_dir + "/calibrated_scene_strength.toml"));
  EXPECT_FALSE(fs::exists(f.material_out));
  for (const auto& d : {o.out_dir, f.out_dir, scratch("truth")})
    fs::remove_all(d);
}

TEST(DemCalibrate, SeedsAverageThePeakForce)
{
  // With two seeds the response is the mean P_max of the scene's seed and the next; the first is
  // the one-seed response.
  CalibrationOptions o;
  o.strength_scene     = strength_scene;
  o.threads            = 1;
  o.targets.peak_force = 1;
  const auto one       = evaluate(o, {}, scratch("seeds1"));
  o.seeds              = 2;
  const auto two       = evaluate(o, {}, scratch("seeds2"));
  ASSERT_EQ(one.peak_forces.size(), 1u);
  ASSERT_EQ(two.peak_forces.size(), 2u);
  EXPECT_EQ(two.peak_forces[0], one.peak_force);
  EXPECT_NE(two.peak_forces[1], two.peak_forces[0]); // another packing
  EXPECT_DOUBLE_EQ(two.peak_force, 0.5 * (two.peak_forces[0] + two.peak_forces[1]));
  o.seeds = 0;
  o.out_dir = scratch("seeds0");
  EXPECT_THROW(calibrate(o), InputError);
  for (const auto& d : {"seeds1", "seeds2", "seeds0"})
    fs::remove_all(scratch(d));
}
