// Scenes end to end: the energy books of a small Brazilian test close within 1 % through
// failure; a run stopped and resumed from a checkpoint equals the uninterrupted run (no AE
// event lost); bad scene files give clear errors and no results.
#include "ccnbd/core/error.hpp"
#include "ccnbd/dem/calibrated_material.hpp"
#include "ccnbd/dem/material.hpp"
#include "ccnbd/dem/run.hpp"
#include "ccnbd/dem/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace ccnbd;
using namespace ccnbd::dem;
namespace fs = std::filesystem;

namespace
{
const std::string tiny = CCNBD_SOURCE_DIR "/data/scenes/brazilian-tiny.toml";

fs::path fresh_dir(const std::string& name)
{
  const fs::path d = fs::temp_directory_path() / ("ccnbd_test_dem_" + name);
  fs::remove_all(d);
  return d;
}

std::string write_scene(const std::string& name, const std::string& extra)
{
  const fs::path d = fresh_dir(name);
  fs::create_directories(d);
  std::ifstream in(tiny);
  std::string   text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text += "\n" + extra + "\n";
  std::ofstream((d / "scene.toml").string()) << text;
  return (d / "scene.toml").string();
}
} // namespace

TEST(DemScene, BrazilianEnergyBooksCloseThroughFailureAndResumeEqualsContinuous)
{
  RunOptions o;
  o.out_dir         = fresh_dir("full").string();
  o.threads         = 1;
  const RunResult r = run_scene(tiny, o);
  const auto&     j = r.summary;
  std::cout << j["energy"].dump() << "\n" << j["packing"].dump() << "\n";
  EXPECT_EQ(j["stop_reason"], "post-peak force below run.stop_force_fraction of the peak");
  EXPECT_GT(j["broken_bonds"].get<long>(), 50);
  EXPECT_GT(j["peak_force_N"].get<double>(), 0);
  // Platen approach: 2 s (n - (ramp - 1)/2) after n >= ramp steps of s = 2e-8 m each platen.
  const Sample& last = r.samples.back();
  EXPECT_NEAR(last.displacement, 2 * 2e-8 * (last.step - 199.0 / 2), 1e-9 * last.displacement);
  EXPECT_GT(j["displacement_at_peak_m"].get<double>(), 0);
  // |E_w - (E_c + E_b + E_k + E_f + E_d + E_broken)| < 1 % of E_w at every row with E_w above
  // 1 % of its final value, post-peak included.
  EXPECT_LT(j["energy"]["imbalance_over_E_w_worst"].get<double>(), 0.01);
  for (const char* f : {"force_displacement.csv",
                        "energy.csv",
                        "ae_events.csv",
                        "summary.json",
                        "used_parameters.toml",
                        "particles.pvd",
                        "snapshots/particles_peak100.vtu"})
    EXPECT_TRUE(fs::exists(fs::path(o.out_dir) / f)) << f;
  EXPECT_EQ(j["snapshots"].size(), 6u);

  // AE figures (docs/dem-model.md Sect. 9) recomputed from the event catalogue: events up to
  // the peak step, bond midpoint within |y| <= 3 r_max (Table 2: r_max = 0.39 mm) of the crack
  // plane.
  const auto& ae = j["ae"];
  EXPECT_NEAR(ae["band_half_width_m"].get<double>(), 3 * 0.39e-3, 1e-12);
  const long peak_step = j["step_at_peak"].get<long>();
  long n_peak = 0, n_band = 0;
  for (const auto& e : r.events)
    if (e.step <= peak_step)
    {
      ++n_peak;
      n_band += std::fabs(e.position.y) <= 3 * 0.39e-3;
    }
  ASSERT_GT(n_peak, 0);
  EXPECT_EQ(ae["events_up_to_peak"].get<long>(), n_peak);
  EXPECT_EQ(ae["events"].get<long>(), static_cast<long>(r.events.size()));
  EXPECT_DOUBLE_EQ(ae["fraction_in_band_at_peak"].get<double>(), double(n_band) / n_peak);

  // Stopped at step 3000, resumed from the checkpoint at step 2000.
  RunOptions a = o;
  a.out_dir    = fresh_dir("part").string();
  a.max_steps  = 3000;
  run_scene(tiny, a);
  RunOptions b      = o;
  b.out_dir         = fresh_dir("resumed").string();
  b.resume          = (fs::path(a.out_dir) / "checkpoints" / "step_0000002000.bin").string();
  const RunResult s = run_scene(tiny, b);
  ASSERT_EQ(s.samples.size(), r.samples.size());
  for (std::size_t k = 0; k < r.samples.size(); ++k)
  {
    EXPECT_EQ(s.samples[k].force, r.samples[k].force);
    EXPECT_EQ(s.samples[k].books.work, r.samples[k].books.work);
  }
  ASSERT_EQ(s.events.size(), r.events.size());
  for (std::size_t k = 0; k < r.events.size(); ++k)
  {
    EXPECT_EQ(s.events[k].step, r.events[k].step);
    EXPECT_EQ(s.events[k].id_j, r.events[k].id_j);
  }
}

// Snapshots replayed from the pruned replay checkpoints (run.snapshot_checkpoint_interval) equal
// those replayed from the start (no replay checkpoints, one regular checkpoint at step 0): same
// steps, forces and VTU files; every snapshot starts at most one replay interval before its step
// (the pruning kept the nearest checkpoint), and checkpoints/replay/ is gone afterwards.
TEST(DemScene, SnapshotsFromReplayCheckpointsEqualReplayFromTheStart)
{
  auto run = [](const std::string& name, const std::string& interval)
  {
    const std::string scene = write_scene(name,
                                          "checkpoint_interval = 1000000000\n"
                                          "snapshot_checkpoint_interval = " +
                                              interval);
    RunOptions o;
    o.out_dir = (fs::path(scene).parent_path() / "out").string();
    return std::make_pair(run_scene(scene, o).summary, o.out_dir);
  };
  const auto [fast, fast_dir] = run("replay_fast", "300");
  const auto [slow, slow_dir] = run("replay_slow", "1000000000");
  ASSERT_EQ(fast["snapshots"].size(), 6u);
  ASSERT_EQ(slow["snapshots"].size(), 6u);
  auto text = [](const fs::path& f)
  {
    std::ifstream in(f);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  for (std::size_t k = 0; k < 6; ++k)
  {
    const auto& f = fast["snapshots"][k];
    const auto& s = slow["snapshots"][k];
    EXPECT_EQ(f["step"], s["step"]);
    EXPECT_EQ(f["force_N"].get<double>(), s["force_N"].get<double>());
    EXPECT_LE(f["step"].get<long>() - f["replayed_from_step"].get<long>(), 300) << f.dump();
    const std::string vtu = "snapshots/particles_" + f["label"].get<std::string>() + ".vtu";
    EXPECT_EQ(text(fs::path(fast_dir) / vtu), text(fs::path(slow_dir) / vtu)) << vtu;
  }
  EXPECT_GT(slow["snapshots"][5]["step"].get<long>() -
                slow["snapshots"][0]["replayed_from_step"].get<long>(),
            1000); // the slow path did replay from far back
  EXPECT_FALSE(fs::exists(fs::path(fast_dir) / "checkpoints" / "replay"));
}

TEST(DemScene, BadScenesGiveClearErrors)
{
  auto message = [](const std::string& scene)
  {
    RunOptions o;
    o.out_dir = (fs::path(scene).parent_path() / "out").string();
    try
    {
      run_scene(scene, o);
    }
    catch (const InputError& e)
    {
      EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "summary.json"));
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string m1 = message(write_scene("bad1", "[time]\nsafety_factor = -1"));
  EXPECT_NE(m1.find("safety_factor"), std::string::npos) << m1;
  EXPECT_NE(m1.find("-1"), std::string::npos) << m1;
  const std::string m2 = message(write_scene("bad2", "[platen]\nspeed = 3"));
  EXPECT_NE(m2.find("speed"), std::string::npos) << m2;
  const std::string m3 = message(write_scene("bad3", "[particle]\nradius_max = 0.2e-3"));
  EXPECT_NE(m3.find("radius_min"), std::string::npos) << m3;
  const std::string m4 =
      message(write_scene("bad4", "[particle]\nradius_min = 1e-3\nradius_max = 1e-3"));
  EXPECT_NE(m4.find("too large"), std::string::npos) << m4;
  // Graded band: each bad key is named with its value and the valid range.
  const std::string band = "[packing]\nband_half_width = 1e-3\ncoarse_radius_min = 0.45e-3\n"
                           "coarse_radius_max = 0.48e-3\n";
  const std::string m5   = message(write_scene("bad5", "[packing]\ntransition_half_width = 2e-3"));
  EXPECT_NE(m5.find("'packing.transition_half_width': value 0.002 m needs a band"),
            std::string::npos)
      << m5;
  const std::string m6 =
      message(write_scene("bad6",
                          band + "transition_half_width = 0.8e-3\ntransition_radius_min = 0.40e-3\n"
                                 "transition_radius_max = 0.42e-3"));
  EXPECT_NE(
      m6.find("'packing.transition_half_width': value 0.0008 m (valid range (0.001, 0.004) m"),
      std::string::npos)
      << m6;
  const std::string m7 = message(write_scene("bad7", band + "transition_half_width = 2e-3"));
  EXPECT_NE(
      m7.find("'packing.transition_radius_min'/'packing.transition_radius_max': values 0, 0 m"),
      std::string::npos)
      << m7;
  // A carved band needs a band; a bad source names the valid choices.
  const std::string m8 = message(write_scene("bad8", "[packing]\nband_source = uniform"));
  EXPECT_NE(m8.find("'packing.band_source': value 'uniform' needs a band (valid: own when "
                    "packing.band_half_width = 0)"),
            std::string::npos)
      << m8;
  const std::string m9 = message(write_scene("bad9", band + "band_source = carved"));
  EXPECT_NE(m9.find("packing.band_source"), std::string::npos) << m9;
  EXPECT_NE(m9.find("carved"), std::string::npos) << m9;
  EXPECT_NE(m9.find("own"), std::string::npos) << m9;
  // Curved jaws: larger than the disc, and not with flats.
  const std::string m10 = message(write_scene("bad10", "[platen]\njaw_radius_ratio = 0.8"));
  EXPECT_NE(m10.find("'platen.jaw_radius_ratio': value 0.8 must exceed 1"), std::string::npos)
      << m10;
  const std::string m11 =
      message(write_scene("bad11", "[platen]\njaw_radius_ratio = 1.5\nflat_width = 1e-3"));
  EXPECT_NE(m11.find("with platen.flat_width = 0.001"), std::string::npos) << m11;
}

TEST(DemScene, UnstableTimeStepStopsTheRunWithoutResults)
{
  const std::string scene = write_scene("unstable", "[time]\nsafety_factor = 4\ndamping = 0");
  RunOptions        o;
  o.out_dir = (fs::path(scene).parent_path() / "out").string();
  try
  {
    run_scene(scene, o);
    FAIL() << "no error";
  }
  catch (const SimulationError& e)
  {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "summary.json"));
  EXPECT_FALSE(fs::exists(fs::path(o.out_dir) / "force_displacement.csv"));
}

// UCS: Young's modulus and Poisson's ratio in summary.json are the least-squares slopes of the
// rows of force_displacement.csv between 10 % and 50 % of the peak (stress over gauge strain,
// lateral over gauge strain); nu is physical, and the platen-based modulus (end compliance of
// the contact layers included) is below the gauge one.
TEST(DemScene, UcsReportsYoungsModulusAndPoissonRatioFromTheGauges)
{
  const std::string scene = CCNBD_SOURCE_DIR "/data/scenes/ucs-synthetic.toml";
  RunOptions        o;
  o.out_dir         = fresh_dir("ucs").string();
  o.max_steps       = 4000;
  const RunResult r = run_scene(scene, o);
  const auto&     j = r.summary;
  ASSERT_TRUE(j.contains("youngs_modulus_Pa") && j.contains("poisson_ratio"));
  const double E = j["youngs_modulus_Pa"], nu = j["poisson_ratio"];
  double       pk = 0;
  std::size_t  ipk = 0;
  for (std::size_t k = 0; k < r.samples.size(); ++k)
    if (r.samples[k].force > pk)
    {
      pk  = r.samples[k].force;
      ipk = k;
    }
  const double R = 2.5e-3, area = M_PI * R * R;
  double       n = 0, sx = 0, sy = 0, sz = 0, sxx = 0, sxy = 0, sxz = 0;
  for (std::size_t k = 0; k <= ipk; ++k)
  {
    const Sample& s = r.samples[k];
    if (s.force < 0.1 * pk || s.force > 0.5 * pk)
      continue;
    const double x = s.gauge_strain, y = s.force / area, z = s.lateral_strain;
    n += 1;
    sx += x;
    sy += y;
    sz += z;
    sxx += x * x;
    sxy += x * y;
    sxz += x * z;
  }
  ASSERT_GE(n, 3);
  const double den = n * sxx - sx * sx;
  EXPECT_NEAR(E, (n * sxy - sx * sy) / den, 1e-9 * E);
  EXPECT_NEAR(nu, (n * sxz - sx * sz) / den, 1e-9);
  EXPECT_GT(E, 0.2e9);
  EXPECT_LT(E, 10e9);
  EXPECT_GT(nu, 0.0);
  EXPECT_LT(nu, 0.5);
  EXPECT_LT(j["youngs_modulus_platen_Pa"].get<double>(), E);
}

// Issue 4's crack criterion on a small CCNBD case (docs/dem-model.md Sect. 10): C-8 with the
// level-0 particles (about 3000), rigid walls on the round disc (no flats, the default of the
// CCNBD scenes), at 4 times the scenes' platen speed to keep the test short (every speed
// measured on the coarse scene gave 1.00). At the peak at least 80 % of the AE events lie in the
// ligament band and crushing near the platens does not dominate (measured: 1.00 and 0.14; the
// same case with 6 mm flats gives 0.81 and 0.54, and fails).
TEST(DemScene, CcnbdCrackRunsInTheLigamentBandAtThePeak)
{
  const fs::path d = fresh_dir("ccnbd_band");
  fs::create_directories(d);
  const std::string scene = (d / "scene.toml").string();
  std::ofstream(scene) << "[scene]\nshape = ccnbd\nspecimens = " CCNBD_SOURCE_DIR
                          "/data/dazhou-ccnbd.csv\nspecimen = C-8\nseed = 8\nkerf_width = 4.2e-3\n"
                          "[particle]\nradius_min = 1.80e-3\nradius_max = 2.01e-3\n"
                          "[time]\nsafety_factor = 0.7\n"
                          "[packing]\nsolid_fraction = 0.59\nmax_iterations = 4000\n"
                          "[platen]\nstep_displacement = 7.5e-8\nramp_steps = 500\nflat_width = 0\n"
                          "[run]\nmax_steps = 60000\nstop_force_fraction = 0.9\nsample_interval = 20\n"
                          "checkpoint_interval = 1000000000\nsnapshots = no\n";
  RunOptions o;
  o.out_dir         = (d / "out").string();
  o.threads         = 1;
  const RunResult r = run_scene(scene, o);
  const auto&     j = r.summary;
  std::cout << j["ae"].dump() << " P_max " << j["peak_force_N"] << "\n";
  EXPECT_EQ(j["stop_reason"], "post-peak force below run.stop_force_fraction of the peak");
  EXPECT_GE(j["ae"]["events_up_to_peak"].get<long>(), 20);
  EXPECT_GE(j["ae"]["fraction_in_band_at_peak"].get<double>(), 0.8);
  EXPECT_LE(j["ae"]["fraction_near_platens_at_peak"].get<double>(), 0.2);
  EXPECT_LT(j["energy"]["imbalance_over_E_w_worst"].get<double>(), 0.01);
}

TEST(DemScene, EveryShippedSceneReads)
{
  // Every scene file in data/scenes parses and passes the checks of read_scene (keys, ranges,
  // zones), so a scene that the docs cite cannot rot unnoticed.
  int count = 0;
  for (const auto& e : fs::directory_iterator(CCNBD_SOURCE_DIR "/data/scenes"))
    if (e.path().extension() == ".toml")
    {
      EXPECT_NO_THROW(read_scene(e.path().string())) << e.path();
      ++count;
    }
  EXPECT_GT(count, 10);
}

// Every scene and material file in data/ is TOML (toml++ reads it strictly) and reads to the
// same parameters by TOML, by the flat subset of earlier versions, and by the flat subset with
// its quotes taken off (the bare-word files of earlier versions: `shape = ccnbd`).
TEST(DemScene, EveryDataFileReadsTheSameAsTomlAsTheFlatSubsetAndWithBareWords)
{
  int count = 0;
  for (const std::string dir : {"/data/scenes", "/data/materials"})
    for (const auto& e : fs::directory_iterator(CCNBD_SOURCE_DIR + dir))
    {
      if (e.path().extension() != ".toml")
        continue;
      std::ifstream     in(e.path());
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      std::string       bare; // the same with every double quote removed
      for (char c : text)
        if (c != '"')
          bare += c;
      const std::string where = e.path().string();
      if (text.find("[calibration]") != std::string::npos)
      {
        // A calibrated material: its own reader, on the file and on the bare-word copy.
        const fs::path copy = fresh_dir("bare_material") / e.path().filename();
        fs::create_directories(copy.parent_path());
        std::ofstream(copy.string()) << bare;
        const CalibratedMaterial m = read_calibrated_material(where);
        const CalibratedMaterial n = read_calibrated_material(copy.string());
        EXPECT_EQ(m.values, n.values) << where;
        EXPECT_EQ(m.strength_scene, n.strength_scene) << where;
        EXPECT_EQ(m.strength_identity, n.strength_identity) << where;
        EXPECT_EQ(m.modulus_identity, n.modulus_identity) << where;
        EXPECT_EQ(m.command, n.command) << where;
        EXPECT_EQ(m.target_peak_force, n.target_peak_force) << where;
        EXPECT_FALSE(m.values.empty()) << where;
        ++count;
        continue;
      }
      auto              a = dir == "/data/scenes" ? scene_parameters() : material_parameters();
      auto              b = a, c = a;
      ASSERT_NO_THROW(a.parse_toml(text, where)) << where;
      ASSERT_NO_THROW(b.parse_flat(text, where)) << where;
      ASSERT_NO_THROW(c.parse_flat(bare, where)) << where;
      EXPECT_EQ(a.to_string(), b.to_string()) << where;
      EXPECT_EQ(a.to_string(), c.to_string()) << where;
      ++count;
    }
  EXPECT_GT(count, 20);
}

// Issue 31: a scene that names no specimen (comments only) is refused before anything runs, and
// the kerf is checked against the disc, both messages naming the file, the key and the range.
TEST(DemScene, AnEmptySceneAndAKerfWiderThanTheDiscAreRefused)
{
  const fs::path d = fresh_dir("refusals");
  fs::create_directories(d);
  std::ofstream(d / "empty.toml") << "# only a comment\n\n# and another\n";
  try
  {
    read_scene((d / "empty.toml").string());
    FAIL() << "a comments-only scene was accepted";
  }
  catch (const InputError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("empty.toml: the scene names no specimen"), std::string::npos) << what;
    EXPECT_NE(what.find("scene.shape"), std::string::npos) << what;
  }
  // the level-1 C-8 scene (R = 36.9 mm) with an 80 mm kerf
  std::ifstream in(CCNBD_SOURCE_DIR "/data/scenes/ccnbd-c8-level1.toml");
  std::string   text, line;
  while (std::getline(in, line))
    text += (line.rfind("kerf_width", 0) == 0 ? std::string("kerf_width = 80e-3") : line) + "\n";
  // the specimen file, relative to the data/scenes folder in the original
  const std::string from = "specimens = \"../dazhou-ccnbd.csv\"";
  text.replace(text.find(from), from.size(),
               "specimens = \"" CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv\"");
  std::ofstream(d / "kerf.toml") << text;
  try
  {
    read_scene((d / "kerf.toml").string());
    FAIL() << "an 80 mm kerf was accepted";
  }
  catch (const InputError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("kerf.toml: key 'scene.kerf_width': value 0.08 m (valid range [0, "
                        "0.0073"),
              std::string::npos)
        << what;
  }
  EXPECT_NO_THROW(read_scene(CCNBD_SOURCE_DIR "/data/scenes/ccnbd-c8-level1.toml"));
}

// Issue 31: a run checkpoint ends with the checksum of its contents. A checkpoint with 4 bytes
// flipped, a truncated one and a foreign file are each refused on load with a message naming the
// file and what is wrong; the intact one resumes.
TEST(DemScene, CorruptedTruncatedAndForeignCheckpointsAreRefusedOnLoad)
{
  RunOptions o;
  o.out_dir   = fresh_dir("ck-corrupt").string();
  o.max_steps = 300;
  run_scene(tiny, o);
  const fs::path ck = fs::path(o.out_dir) / "checkpoints" / "step_0000000300.bin";
  ASSERT_TRUE(fs::exists(ck));
  std::string bytes;
  {
    std::ifstream in(ck, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto resume_message = [&](const std::string& content, const std::string& name)
  {
    const fs::path p = fs::path(o.out_dir) / name;
    std::ofstream(p, std::ios::binary) << content;
    RunOptions r = o;
    r.out_dir    = (fs::path(o.out_dir) / ("resumed-" + name)).string();
    r.resume     = p.string();
    r.max_steps  = 400;
    try
    {
      run_scene(tiny, r);
    }
    catch (const InputError& e)
    {
      EXPECT_FALSE(fs::exists(fs::path(r.out_dir) / "summary.json"));
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(resume_message(bytes, "intact.bin"), "accepted");
  std::string flipped = bytes;
  for (std::size_t k = 0; k < 4; ++k)
    flipped[flipped.size() / 2 + k] = static_cast<char>(~flipped[flipped.size() / 2 + k]);
  const auto m1 = resume_message(flipped, "flipped.bin");
  EXPECT_NE(m1.find("flipped.bin' is corrupted (its checksum does not match"), std::string::npos)
      << m1;
  const auto m2 = resume_message(bytes.substr(0, bytes.size() - 100), "truncated.bin");
  EXPECT_NE(m2.find("truncated.bin"), std::string::npos) << m2;
  EXPECT_NE(m2.find("ends early"), std::string::npos) << m2;
  const auto m3 = resume_message("this is not a checkpoint at all", "foreign.bin");
  EXPECT_NE(m3.find("foreign.bin"), std::string::npos) << m3;
  EXPECT_NE(m3.find("not a ccnbd-dem-run"), std::string::npos) << m3;
}
