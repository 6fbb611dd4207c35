// The accelerations of a quasi-static run (docs/dem-model.md Sect. 6, Eqs. 18b and 21a; the
// study in Sect. 10): local density scaling and the faster elastic part. Each is off by
// default and leaves the bits unchanged when off; when on it does what it says, keeps the books
// closed and the bits the same for 1 and 2 threads and after a restart; bad values are refused
// with the key, the value and the valid range.
#include "ccnbd/core/error.hpp"
#include "ccnbd/dem/density_scaling.hpp"
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/scene.hpp"
#include "ccnbd/dem/simulation.hpp"

#include "scene_variants.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace ccnbd;
using namespace ccnbd::dem;
namespace fs = std::filesystem;

namespace
{
const std::string tiny = test_scenes::tiny_scene;

std::string tiny_variant(const std::string& name, const std::string& extra)
{
  return test_scenes::tiny_variant("accel_" + name, extra);
}

const std::string servo_platen = "[platen]\nstep_displacement = 2e-8\nramp_steps = 200\n"
                                 "servo = energy_ratio\nservo_ratio = 2e-5\n";
const std::string short_run    = "[run]\nsnapshots = no\ncheckpoint_interval = 1000\n"
                                 "sample_interval = 10\nmax_steps = 80000\n"
                                 "stop_force_fraction = 0.9\n";

RunResult run(const std::string& scene,
              const std::string& out,
              int                threads = 1,
              long               steps   = -1,
              const std::string& resume  = "")
{
  RunOptions o;
  o.out_dir   = (fs::path(scene).parent_path() / out).string();
  o.threads   = threads;
  o.max_steps = steps;
  o.resume    = resume;
  return run_scene(scene, o);
}

std::string refusal(const std::string& scene)
{
  RunOptions o;
  o.out_dir = (fs::path(scene).parent_path() / "out").string();
  try
  {
    run_scene(scene, o);
  }
  catch (const InputError& e)
  {
    EXPECT_FALSE(fs::exists(o.out_dir)) << "output written on bad input";
    return e.what();
  }
  return "no error";
}

void expect_same_samples(const RunResult& a, const RunResult& b)
{
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k)
  {
    EXPECT_EQ(a.samples[k].force, b.samples[k].force) << "row " << k;
    EXPECT_EQ(a.samples[k].displacement, b.samples[k].displacement) << "row " << k;
    EXPECT_EQ(a.samples[k].books.work, b.samples[k].books.work) << "row " << k;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t k = 0; k < a.events.size(); ++k)
    EXPECT_EQ(a.events[k].id_j, b.events[k].id_j);
}
} // namespace

// Eq. 21a on five particles with limits 1 ... 5 s: the median (index floor(0.5 * 4) = 2) is 3 s;
// the first two get their mass and moment of inertia times 9 and 2.25, the others none.
TEST(DemDensityScaling, RaisesEveryLimitBelowTheQuantileToIt)
{
  ParticleStore p;
  for (int i = 0; i < 5; ++i)
    p.add(i, Vec3{0.01 * i, 0, 0}, 1e-3, 2600);
  const std::vector<double> limits = {2, 5, 1, 4, 3};
  ParticleStore             q      = p;
  const DensityScaling      s      = scale_density(q, limits, 0.5);
  EXPECT_EQ(s.scaled_particles, 2);
  EXPECT_DOUBLE_EQ(s.max_factor, 9.0);
  EXPECT_DOUBLE_EQ(s.dt_unscaled, 1.0);
  const double f[] = {2.25, 1, 9, 1, 1};
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_DOUBLE_EQ(q.mass[i], f[i] * p.mass[i]) << i;
    EXPECT_DOUBLE_EQ(q.inertia[i], f[i] * p.inertia[i]) << i;
  }
  EXPECT_DOUBLE_EQ(s.added_mass_fraction, (1.25 + 8) / 5);
  // Off: nothing changes.
  ParticleStore r = p;
  EXPECT_EQ(scale_density(r, limits, 0.0).scaled_particles, 0);
  EXPECT_EQ(r.mass, p.mass);
  EXPECT_THROW(scale_density(r, {1, 2}, 0.1), std::invalid_argument);
}

// On a real packing, after the scaling no particle's own limit (Eq. 21) lies below the quantile
// of the unscaled ones, and the critical step is that quantile (to rounding).
TEST(DemDensityScaling, CriticalStepOfTheTinyDiscIsTheQuantile)
{
  const Scene  scene = read_scene(tiny_variant("quantile", "[time]\ndensity_scaling_quantile = 0.2"));
  Specimen3D   sp    = build_specimen(scene, 1);
  const Scene  plain = read_scene(tiny);
  Specimen3D   p0    = build_specimen(plain, 1);
  std::vector<double> lim =
      Simulation::particle_time_steps(p0.particles, p0.bonds, p0.contact, &p0.platens.law);
  ASSERT_EQ(lim.size(), sp.particles.size());
  std::vector<double> sorted = lim;
  std::sort(sorted.begin(), sorted.end());
  const double t_q = sorted[static_cast<std::size_t>(std::floor(0.2 * (sorted.size() - 1)))];
  EXPECT_NEAR(sp.dt_critical, t_q, 1e-12 * t_q);
  EXPECT_DOUBLE_EQ(sp.density_scaling.dt_unscaled, sorted.front());
  EXPECT_GT(sp.dt_critical, 1.05 * sorted.front()) << "the scaling should gain something here";
  long below = 0;
  for (double d : lim)
    below += d < t_q;
  EXPECT_EQ(sp.density_scaling.scaled_particles, below);
  EXPECT_NEAR(sp.options.dt, 0.3 * t_q, 1e-12 * t_q); // the scene's safety factor 0.3
  EXPECT_EQ(p0.density_scaling.scaled_particles, 0);
}

// Both accelerations on: 1 and 2 threads give the same bits, a resumed run equals the
// continuous one, and the books close through failure (within 1 % of E_w at every row, as the
// servo test asks of the unaccelerated scene).
TEST(DemAccelerations, DeterministicRestartableAndTheBooksClose)
{
  const std::string scene =
      tiny_variant("det",
                   servo_platen + "elastic_speed_factor = 4\n[time]\nsafety_factor = 0.3\n"
                                  "density_scaling_quantile = 0.2\n" + short_run);
  const RunResult a = run(scene, "t1", 1, 3000);
  const RunResult b = run(scene, "t2", 2, 3000);
  expect_same_samples(a, b);
  ASSERT_FALSE(a.events.empty()) << "the first break should lie before step 3000";
  run(scene, "part", 1, 2500);
  const RunResult c =
      run(scene,
          "resumed",
          1,
          3000,
          (fs::path(scene).parent_path() / "part/checkpoints/step_0000002000.bin").string());
  expect_same_samples(a, c);
  const auto j = run(scene, "full").summary;
  EXPECT_LT(j["energy"]["imbalance_over_E_w_worst"].get<double>(), 0.01);
  EXPECT_GT(j["density_scaling"]["scaled_particles"].get<long>(), 0);
  EXPECT_EQ(j["platen"]["elastic_speed_factor"].get<double>(), 4.0);
}

// Eq. 18b: before the first break each platen moves 4 set steps per step (after the ramp), from
// it on at most one (the servo may slow it).
TEST(DemAccelerations, ElasticSpeedFactorActsUntilTheFirstBreak)
{
  const std::string scene =
      tiny_variant("elastic", servo_platen + "elastic_speed_factor = 4\n" + short_run);
  const RunResult r     = run(scene, "out", 1, 6000);
  ASSERT_FALSE(r.events.empty());
  const long   first = r.events.front().step;
  const double s     = 2e-8;
  // The approach (both platens) after n steps with the ramp over 200: 2 * 4 s (n - 199/2).
  const Sample* before = nullptr;
  const Sample* after  = nullptr;
  for (const auto& x : r.samples)
  {
    if (x.step > 400 && x.step < first)
      before = &x;
    if (!after && x.step > first + 20)
      after = &x;
  }
  ASSERT_TRUE(before && after);
  const Sample& last = r.samples.back();
  EXPECT_NEAR(before->displacement, 2 * 4 * s * (before->step - 199.0 / 2), 1e-6 * before->displacement);
  EXPECT_LE(last.displacement - after->displacement, 2 * s * (last.step - after->step) * (1 + 1e-9));
}

TEST(DemAccelerations, BadValuesAreRefusedWithTheKeyValueAndRange)
{
  const std::string m1 = refusal(tiny_variant(
      "bad1", "[platen]\nstep_displacement = 2e-8\nelastic_speed_factor = 4\n" + short_run));
  EXPECT_NE(m1.find("'platen.elastic_speed_factor': value 4 needs platen.servo = energy_ratio "
                    "(valid: 1 when platen.servo = none"),
            std::string::npos)
      << m1;
  const std::string m2 =
      refusal(tiny_variant("bad2", servo_platen + "elastic_speed_factor = 0.5\n" + short_run));
  EXPECT_NE(m2.find("elastic_speed_factor"), std::string::npos) << m2;
  EXPECT_NE(m2.find("0.5"), std::string::npos) << m2;
  EXPECT_NE(m2.find("[1, 100]"), std::string::npos) << m2;
  const std::string m3 =
      refusal(tiny_variant("bad3", "[time]\ndensity_scaling_quantile = 0.7\n" + servo_platen + short_run));
  EXPECT_NE(m3.find("density_scaling_quantile"), std::string::npos) << m3;
  EXPECT_NE(m3.find("0.7"), std::string::npos) << m3;
  EXPECT_NE(m3.find("[0, 0.5]"), std::string::npos) << m3;
}

// platen.set_speed keeps the speed in m/s when the time step changes: the step displacement is
// set_speed * dt at either safety factor; giving both set_speed and step_displacement is refused.
TEST(DemAccelerations, SetSpeedInMetresPerSecondFollowsTheTimeStep)
{
  for (const double fs : {0.3, 0.6})
  {
    std::ostringstream extra;
    extra << "[platen]\nset_speed = 0.4\nramp_steps = 200\n[time]\nsafety_factor = " << fs
          << "\n";
    const Specimen3D sp = build_specimen(read_scene(tiny_variant("speed", extra.str())), 1);
    EXPECT_DOUBLE_EQ(sp.platens.step_displacement, 0.4 * sp.options.dt) << fs;
    EXPECT_NEAR(sp.options.dt, fs * sp.dt_critical, 1e-15);
  }
  const std::string m = refusal(tiny_variant(
      "bad_speed", "[platen]\nset_speed = 0.4\nstep_displacement = 2e-8\n" + short_run));
  EXPECT_NE(m.find("'platen.set_speed': value 0.4 m/s and platen.step_displacement = 2e-08 m "
                   "both set the platen speed"),
            std::string::npos)
      << m;
}

namespace
{
// ccnbd-c8-level1.toml with the specimen file's path made absolute, `replace` (key = value
// lines of any section) put in place of the scene's own lines for those keys, and the lines of
// `add` ("[section]" -> text) right after that section's header.
std::string level1_variant(const std::string&                        name,
                           const std::map<std::string, std::string>& replace,
                           const std::map<std::string, std::string>& add = {})
{
  const fs::path d = fs::temp_directory_path() / ("ccnbd_test_dem_accel_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  std::ifstream in(CCNBD_SOURCE_DIR "/data/scenes/ccnbd-c8-level1.toml");
  std::string   out, line;
  while (std::getline(in, line))
  {
    const auto key = line.substr(0, line.find_first_of(" ="));
    if (key == "specimens")
      line = "specimens = " CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv";
    else if (replace.count(key))
      line = key + " = " + replace.at(key);
    out += line + "\n";
    if (add.count(line))
      out += add.at(line);
  }
  std::ofstream((d / "scene.toml").string()) << out;
  return (d / "scene.toml").string();
}
} // namespace

// Where the time step fails: at safety factor 2 the level-1 disc of seed 8 (stable at 1.6 in 5
// seeds of 5, docs/dem-model.md Sect. 10) blows up locally near step 270. The damping burns the
// energy of the blown-up bonds, so the energy-growth check misses it; the damping work (and a
// bond's strain energy) turns negative, and the run stops with that diagnosis and no results
// (before this check it ran on and stopped at a 89 N "peak").
TEST(DemAccelerations, LocalInstabilityIsStoppedWithTheBookThatWentNegative)
{
  const std::string scene = level1_variant("unstable", {{"safety_factor", "2.0"}});
  RunOptions        o;
  o.out_dir   = (fs::path(scene).parent_path() / "out").string();
  o.max_steps = 600;
  o.threads   = 2;
  try
  {
    run_scene(scene, o);
    FAIL() << "no error";
  }
  catch (const SimulationError& e)
  {
    const std::string m = e.what();
    EXPECT_NE(m.find("became negative"), std::string::npos) << m;
    EXPECT_NE(m.find("time.safety_factor = 2"), std::string::npos) << m;
  }
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "summary.json"));
  // The same disc at 1.3 runs those steps.
  const std::string ok = level1_variant("stable", {{"safety_factor", "1.3"}});
  o.out_dir            = (fs::path(ok).parent_path() / "out").string();
  EXPECT_NO_THROW(run_scene(ok, o));
}

// A peak at the first breaks is flagged: with 8x the set speed until the first break and twice
// the speed after it, the level-1 disc of seed 9 breaks its first bonds in the overshoot of the
// fast elastic loading, the force relaxes by 5 % and the run stops there (measured: 10 AE
// events, against 162 unaccelerated). With 4x instead of 8x the same seed is not flagged.
TEST(DemAccelerations, PeakAtTheFirstBreaksIsFlagged)
{
  // The study's scene (scripts/dem-acceleration-study.py, variant fast2e8, seed 9): the set
  // speed 2 x 0.077 m/s at the time step of safety factor 1.3 and density quantile 0.1, the ramp
  // and the sampling of the same seconds as the scene's.
  auto seed9 = [](const std::string& name, const std::string& elastic)
  {
    return level1_variant(name,
                          {{"seed", "9"},
                           {"safety_factor", "1.3"},
                           {"step_displacement", "1.06247e-07"},
                           {"ramp_steps", "235"},
                           {"stop_force_fraction", "0.95"},
                           {"sample_interval", "9"}},
                          {{"[time]", "density_scaling_quantile = 0.1\n"},
                           {"[platen]", "elastic_speed_factor = " + elastic + "\n"}});
  };
  const std::string scene = seed9("falsepeak", "8");
  RunOptions o;
  o.out_dir   = (fs::path(scene).parent_path() / "out").string();
  o.max_steps = 3000;
  o.threads   = 2;
  const auto j = run_scene(scene, o).summary;
  EXPECT_TRUE(j["peak_at_first_break"].get<bool>()) << j["peak_force_N"] << " N, first break "
                                                    << j["platen"]["force_at_first_break_N"];
  // With 4x (variant fast2) the same seed runs to a fracture peak (5088 N, first break at
  // 0.55 of it, 166 AE events): not flagged.
  const std::string ok = seed9("truepeak", "4");
  o.out_dir     = (fs::path(ok).parent_path() / "out").string();
  o.max_steps   = 20000;
  const auto k  = run_scene(ok, o).summary;
  EXPECT_FALSE(k["peak_at_first_break"].get<bool>());
  EXPECT_GT(k["peak_force_N"].get<double>(), 1.5 * k["platen"]["force_at_first_break_N"].get<double>());
  EXPECT_GT(k["ae"]["events"].get<long>(), 100);
}
