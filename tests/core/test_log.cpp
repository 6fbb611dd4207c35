#include "ccnbd/core/log.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace ccnbd;

TEST(Log, SinkReceivesMessagesAndQuietDropsInfoButNotWarnings)
{
  std::vector<std::pair<log::Level, std::string>> got;
  log::set_sink([&](log::Level l, const std::string& t) { got.emplace_back(l, t); });
  log::info("hello");
  log::set_quiet(true);
  log::info("dropped");
  log::warning("kept");
  log::set_quiet(false);
  log::set_sink(nullptr);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].second, "hello");
  EXPECT_EQ(got[1].first, log::Level::warning);
  EXPECT_EQ(got[1].second, "kept");
}

TEST(Log, ProgressLineShowsStepPercentRateAndEta)
{
  EXPECT_EQ(log::Progress::line("dem", 250, 1000, 5.0),
            "dem: step 250/1000 (25.0 %), 5.00e+01 steps/s, ETA 15 s");
  EXPECT_EQ(log::Progress::line("fem", 10, 100, 60.0),
            "fem: step 10/100 (10.0 %), 1.67e-01 steps/s, ETA 9 min 0 s");
  EXPECT_EQ(log::Progress::line("x", 100, 100, 2.0), "x: step 100/100 (100.0 %), 5.00e+01 steps/s, ETA 0 s");
  EXPECT_EQ(log::Progress::line("x", 0, 100, 0.0), "x: step 0/100 (0.0 %), 0.00e+00 steps/s, ETA ?");
}

TEST(Log, NoProgressWithoutATerminal)
{
  // ctest runs with stderr redirected: progress must stay silent there (and under CI=true).
  EXPECT_FALSE(log::progress_enabled());
}
