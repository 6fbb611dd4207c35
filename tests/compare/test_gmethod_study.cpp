// The resolution-study summary (compare/include/ccnbd/compare/gmethod_study.hpp): per-level mean
// and sample standard deviation of K_IC over seeds, and the cheapest level within 3 % of the
// finest, on hand-made run records.
#include "ccnbd/compare/gmethod_study.hpp"
#include "ccnbd/core/error.hpp"

#include <gtest/gtest.h>

using namespace ccnbd;
using namespace ccnbd::compare;

namespace
{
StudyRun run(const std::string& level, double r, long seed, double kic, double wall)
{
  StudyRun x;
  x.level        = level;
  x.radius_mean  = r;
  x.seed         = seed;
  x.kic          = kic;
  x.wall_seconds = wall;
  x.r2_min       = 0.99;
  x.particles    = static_cast<long>(1e-6 / (r * r * r));
  return x;
}
} // namespace

TEST(GMethodStudy, MeanSdAndCheapestWithinTolerance)
{
  // Coarse: 0.60, 0.62, 0.64 (mean 0.62, sd 0.02); middle 0.655, 0.665 (mean 0.66, sd
  // 0.0070711); fine 0.67 (one run). Relative to the finest: -7.46 % and -1.49 %.
  const std::vector<StudyRun> runs = {run("fine", 0.8e-3, 8, 0.67e6, 900),
                                      run("coarse", 1.9e-3, 8, 0.60e6, 30),
                                      run("coarse", 1.9e-3, 9, 0.62e6, 34),
                                      run("coarse", 1.9e-3, 10, 0.64e6, 32),
                                      run("middle", 1.27e-3, 8, 0.655e6, 200),
                                      run("middle", 1.27e-3, 9, 0.665e6, 220)};
  const auto s = summarize_study(runs, 0.03);
  ASSERT_EQ(s.levels.size(), 3u);
  EXPECT_EQ(s.levels[0].level, "coarse"); // largest radius first
  EXPECT_EQ(s.levels[2].level, "fine");
  EXPECT_EQ(s.finest, 2);
  EXPECT_NEAR(s.levels[0].kic_mean, 0.62e6, 1e-6);
  EXPECT_NEAR(s.levels[0].kic_sd, 0.02e6, 1e-6);
  EXPECT_NEAR(s.levels[0].wall_mean, 32, 1e-12);
  EXPECT_NEAR(s.levels[1].kic_sd, 0.005e6 * std::sqrt(2.0), 1e-6);
  EXPECT_DOUBLE_EQ(s.levels[2].kic_sd, 0);
  EXPECT_NEAR(s.levels[0].kic_rel_to_finest, 0.62 / 0.67 - 1, 1e-12);
  EXPECT_EQ(s.cheapest, 1);
  EXPECT_NE(s.note.find("cheapest level within 3 % of the finest (fine): middle"),
            std::string::npos)
      << s.note;
  // Tighter tolerance: only the finest qualifies.
  const auto t = summarize_study(runs, 0.01);
  EXPECT_EQ(t.cheapest, 2);
  EXPECT_NE(t.note.find("not converged"), std::string::npos) << t.note;
  // Outputs name their units and hold every level.
  EXPECT_NE(levels_csv(s).find("kic_mean_Pa_sqrt_m"), std::string::npos);
  EXPECT_NE(runs_csv(runs).find("wall_s"), std::string::npos);
  EXPECT_NE(study_svg(s).find("<svg"), std::string::npos);
  EXPECT_EQ(to_json(s)["cheapest_within_tolerance"], "middle");
}

TEST(GMethodStudy, BadRecordsAreErrors)
{
  auto bad = run("x", 1e-3, 1, std::nan(""), 1);
  EXPECT_THROW(summarize_study({bad}), InputError);
  EXPECT_THROW(summarize_study({run("x", 1e-3, 1, 1, 1), run("x", 2e-3, 2, 1, 1)}), InputError);
  EXPECT_EQ(summarize_study({}).cheapest, -1);
}
