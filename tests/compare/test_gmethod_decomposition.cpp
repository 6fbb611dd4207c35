// The parts of the G-method against LEFM (compare/gmethod_decomposition.hpp) on hand-made runs
// whose answers are known: off-plane shares counted to the regression's last sample, and an
// R-curve of two slopes.
#include "ccnbd/compare/gmethod_decomposition.hpp"
#include "ccnbd/core/error.hpp"

#include <gtest/gtest.h>

using namespace ccnbd;
using compare::AeEvent;

namespace
{
// E_s = G1 A up to A = 1e-4 m^2, then slope G2: samples every 1e-6 m^2 from A = 0 to 2e-4
compare::GMethodReport two_slope_run(double G1, double G2)
{
  compare::GMethodReport gm;
  for (int i = 0; i <= 200; ++i)
  {
    const double A = 1e-6 * i;
    const double E = A <= 1e-4 ? G1 * A : G1 * 1e-4 + G2 * (A - 1e-4);
    gm.samples.push_back({10L * i, 0.0, E, A});
  }
  compare::RegressionGroup g;
  g.first = 50;
  g.last  = 150; // step 1500
  gm.regression.groups.push_back(g);
  return gm;
}
} // namespace

TEST(GMethodDecomposition, CountsOffPlaneBreaksUpToTheRegressionWindow)
{
  const auto           gm = two_slope_run(100, 100);
  std::vector<AeEvent> ev;
  for (int i = 0; i < 10; ++i) // 10 breaks before step 1500: 3 of them off the plane
    ev.push_back({100L * i, 0.01, i < 3 ? 2e-3 : 1e-4, 0.0, i < 3 ? 2.0 : 1.0});
  ev.push_back({1600, 0.01, 5e-3, 0.0, 50.0}); // after the window: not counted
  const auto d = compare::decompose_gmethod(ev, gm, 1e-3);
  EXPECT_EQ(d.up_to_step, 1500);
  EXPECT_EQ(d.events, 10u);
  EXPECT_EQ(d.events_off_plane, 3u);
  EXPECT_DOUBLE_EQ(d.bond_energy, 13.0);
  EXPECT_NEAR(d.off_plane_count_fraction, 0.3, 1e-12);
  EXPECT_NEAR(d.off_plane_energy_fraction, 6.0 / 13.0, 1e-12);
  EXPECT_NEAR(d.bond_energy_per_area, 13.0 / 1.5e-4, 1e-6);
}

TEST(GMethodDecomposition, FindsTheRCurveOfTwoSlopes)
{
  auto run                   = two_slope_run(100, 300);
  run.regression.peak_index  = 160; // A = 1.6e-4: in the second window
  const auto d               = compare::decompose_gmethod({}, run, 1e-3, 2);
  EXPECT_EQ(d.peak_window, 1);
  ASSERT_EQ(d.window_G.size(), 2u);
  EXPECT_NEAR(d.window_G[0], 100, 1e-6); // first window: A in [1e-6, 1.005e-4]
  EXPECT_NEAR(d.window_G[1], 300, 2.0);  // second: one sample on the kink
  EXPECT_NEAR(d.r_curve_ratio, 3.0, 0.02);
  const auto flat = compare::decompose_gmethod({}, two_slope_run(100, 100), 1e-3, 4);
  EXPECT_EQ(flat.window_G.size(), 4u);
  EXPECT_NEAR(flat.r_curve_ratio, 1.0, 1e-9);
}

TEST(GMethodDecomposition, RefusesBadArguments)
{
  const auto gm = two_slope_run(100, 100);
  try
  {
    compare::decompose_gmethod({}, gm, 0.0);
    FAIL() << "off-plane distance 0 accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("off-plane distance"), std::string::npos) << e.what();
  }
  EXPECT_THROW(compare::decompose_gmethod({}, gm, 1e-3, 1), InputError);
}
