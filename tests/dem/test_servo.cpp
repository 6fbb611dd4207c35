// The quasi-static platen servo (docs/dem-model.md Eq. 18a, Sect. 10): the speed factor law,
// the same bits for 1 and 2 threads and after a restart, the platen work booked with the varying
// speed, and a small case where it removes most of the rate effect on P_max.
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/simulation.hpp"

#include "scene_variants.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ccnbd;
using namespace ccnbd::dem;
namespace fs = std::filesystem;

namespace
{
// The tiny Brazilian scene with `extra` for its [platen] and [run] sections.
std::string tiny_variant(const std::string& name, const std::string& extra)
{
  return test_scenes::tiny_variant("servo_" + name, extra);
}

RunResult run(const std::string& scene, const std::string& out, int threads = 1, long steps = -1)
{
  RunOptions o;
  o.out_dir   = (fs::path(scene).parent_path() / out).string();
  o.threads   = threads;
  o.max_steps = steps;
  return run_scene(scene, o);
}

// [platen] keys of the variants: speed 2e-8 m per step (the scene's v) times f, ramp 200 / f.
std::string platen(double f, bool servo)
{
  std::ostringstream os;
  os << "[platen]\nstep_displacement = " << 2e-8 * f << "\nramp_steps = " << std::lround(200 / f)
     << "\n";
  if (servo)
    os << "servo = energy_ratio\nservo_ratio = 2e-5\n";
  os << "[run]\nsnapshots = no\ncheckpoint_interval = 1000\nmax_steps = 80000\n"
        "stop_force_fraction = 0.9\nsample_interval = 10\n";
  return os.str();
}
} // namespace

TEST(DemServo, SpeedFactorLaw)
{
  Platens p;
  p.servo_ratio      = 1e-3;
  p.servo_min_factor = 0.05;
  EXPECT_EQ(servo_speed_factor(p, 0.0, 1.0), 1.0);
  EXPECT_EQ(servo_speed_factor(p, 1e-3, 1.0), 1.0);                 // at the limit: full speed
  EXPECT_DOUBLE_EQ(servo_speed_factor(p, 4e-3, 1.0), 0.25);         // rho E_p / E_k
  EXPECT_DOUBLE_EQ(servo_speed_factor(p, 1.0, 1.0), 0.05);          // floor
  EXPECT_DOUBLE_EQ(servo_speed_factor(p, 2e-3, 0.0), 0.05);         // no strain energy yet
}

// With the servo on: 1 and 2 threads give the same bits and a run resumed from a checkpoint
// equals the continuous one (4000 steps, 2 threads to step 3000; the first bond breaks near step
// 2400, so the servo acts over the last 1600, before and after the restart point).
TEST(DemServo, DeterministicAndRestartable)
{
  const std::string scene = tiny_variant("det", platen(1.0, true));
  const RunResult   a     = run(scene, "t1", 1, 4000);
  // 2 threads over the first 3000 steps (the servo acts from about step 2400 on).
  const RunResult   b     = run(scene, "t2", 2, 3000);
  ASSERT_GT(b.samples.size(), 0u);
  ASSERT_LT(b.samples.size(), a.samples.size());
  for (std::size_t k = 0; k < b.samples.size(); ++k)
  {
    EXPECT_EQ(a.samples[k].force, b.samples[k].force);
    EXPECT_EQ(a.samples[k].displacement, b.samples[k].displacement);
    EXPECT_EQ(a.samples[k].books.work, b.samples[k].books.work);
  }
  ASSERT_FALSE(b.events.empty());
  ASSERT_LT(b.events.front().step, 3000);
  for (std::size_t k = 0; k < b.events.size(); ++k)
    EXPECT_EQ(a.events.at(k).id_j, b.events[k].id_j);
  // Stopped at step 3500, resumed from step 3000.
  run(scene, "part", 1, 3500);
  RunOptions o;
  o.out_dir         = (fs::path(scene).parent_path() / "resumed").string();
  o.max_steps       = 4000;
  o.resume          = (fs::path(scene).parent_path() / "part/checkpoints/step_0000003000.bin").string();
  const RunResult c = run_scene(scene, o);
  ASSERT_EQ(c.samples.size(), a.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k)
  {
    EXPECT_EQ(c.samples[k].force, a.samples[k].force);
    EXPECT_EQ(c.samples[k].displacement, a.samples[k].displacement);
    EXPECT_EQ(c.samples[k].books.work, a.samples[k].books.work);
  }
  EXPECT_EQ(c.events.size(), a.events.size());
  // The servo slowed the platens: the approach is below the constant-speed one,
  // 2 s (n - (ramp - 1)/2) with s = 2e-8 m.
  const Sample& last = a.samples.back();
  EXPECT_LT(last.displacement, 0.95 * 2 * 2e-8 * (last.step - 199.0 / 2));
}

// The rate effect on P_max of the tiny Brazilian disc between v = 2e-8 m per step and v/2
// (stop at 90 % post-peak, as scripts/dem-quasistatic.sh).
// Measured: without the servo -4.3 % (197 -> 188 N), with it (rho = 2e-5) -0.6 % (185 -> 184 N),
// and the servo's P_max lies within 1 % of the constant-speed value at v/4 (183 N). Asked: below
// 1.5 % with the servo, above 3 % without.
TEST(DemServo, ReducesTheRateEffectOnPeakForce)
{
  double peak[2][2];
  for (int servo = 0; servo < 2; ++servo)
    for (int h = 0; h < 2; ++h)
    {
      const std::string scene = tiny_variant("rate" + std::to_string(servo) + std::to_string(h),
                                             platen(h ? 0.5 : 1.0, servo));
      const auto j            = run(scene, "out").summary;
      peak[servo][h]          = j["peak_force_N"].get<double>();
      // The platen work is booked with the varying speed: the books close within 1 % of E_w
      // at every row (post-peak to 90 %), and the servo's mean speed is below the set one.
      EXPECT_LT(j["energy"]["imbalance_over_E_w_worst"].get<double>(), 0.01);
      if (servo)
        EXPECT_LT(j["platen"]["mean_speed_m_per_s"].get<double>(),
                  0.9 * j["platen"]["set_speed_m_per_s"].get<double>());
    }
  const double without = (peak[0][1] - peak[0][0]) / peak[0][0];
  const double with    = (peak[1][1] - peak[1][0]) / peak[1][0];
  std::cout << "P_max without servo " << peak[0][0] << " -> " << peak[0][1] << " N ("
            << 100 * without << " %), with servo " << peak[1][0] << " -> " << peak[1][1] << " N ("
            << 100 * with << " %)\n";
  EXPECT_GT(std::fabs(without), 0.03);
  EXPECT_LT(std::fabs(with), 0.015);
}
