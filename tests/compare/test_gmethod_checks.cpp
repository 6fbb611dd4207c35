// G-method checks of issue 6 not covered by test_gmethod.cpp / test_gmethod_run.cpp: the
// regression statistics of a group against a hand-computed small data set, and each failure
// warning (too few AE events, an outline area that falls, R^2 falling, a window past the data).
#include "ccnbd/compare/gmethod_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ccnbd;
using namespace ccnbd::compare;

namespace
{
const auto geo = meshes::ChevronGeometry::from_notch(36.9e-3, 30.5e-3, 0.241 * 36.9e-3,
                                                     0.727 * 36.9e-3);

bool has(const std::vector<std::string>& w, const std::string& what)
{
  for (const auto& s : w)
    if (s.find(what) != std::string::npos)
      return true;
  return false;
}
} // namespace

TEST(GMethodChecks, OneGroupMatchesAHandComputedSet)
{
  // Seven samples, the force peaks at the fourth; one group of half-width 3 spans them all.
  // A = 1..7 um^2, E_s = 2.1, 3.9, 6.2, 7.8, 10.1, 11.8, 14.2 (x 1e-4 J). By hand: mean A =
  // 4e-6, Sxx = 28e-12, Sxy = 5.6e-9, so G = Sxy/Sxx = 200 J/m^2 exactly; mean E_s =
  // 8.0142857e-4, c = 1.4285714e-6 J; residuals (1e-4 J) 0.0857, -0.1143, 0.1857, -0.2143,
  // 0.0857, -0.2143, 0.1857: SSE = 1.8857143e-9, Syy = 1.1218857e-6, R^2 = 1 - SSE/Syy =
  // 0.99831916, variance = SSE/5 = 3.7714286e-10, F = (Syy - SSE)/variance = 98000/33.
  const double              y[7] = {2.1, 3.9, 6.2, 7.8, 10.1, 11.8, 14.2};
  std::vector<EnergySample> s;
  for (int i = 0; i < 7; ++i)
    s.push_back({100L * i, 1000.0 - std::fabs(i - 3.0) * 100, 1e-4 * y[i], 1e-6 * (i + 1)});
  const auto r = regress_energy_area(s, 1, 3, 1.0);
  ASSERT_EQ(r.groups.size(), 1u);
  const auto& f = r.groups[0].fit;
  EXPECT_EQ(r.peak_index, 3);
  EXPECT_EQ(f.n, 7);
  EXPECT_NEAR(f.slope, 200.0, 1e-9);
  EXPECT_NEAR(f.intercept, 1.4285714285714e-6, 1e-15);
  EXPECT_NEAR(f.r2, 0.99831915652218, 1e-11);
  EXPECT_NEAR(f.variance, 3.7714285714286e-10, 1e-20);
  EXPECT_NEAR(f.f_stat, 98000.0 / 33.0, 1e-6);
  // p = P(F(1, 5) > F) = P(|t_5| > sqrt(F)): closed form for 5 degrees of freedom,
  // 2 (1 - T(t)) with T the Student t CDF, T(t) = 1/2 + (1/pi)[atan(u) + u/(1+u^2)(1 +
  // 2/(3(1+u^2)))], u = t/sqrt(5).
  const double u = std::sqrt(f.f_stat / 5), q = 1 + u * u;
  const double p = 1 - 2 / M_PI * (std::atan(u) + u / q * (1 + 2 / (3 * q)));
  EXPECT_NEAR(f.p_value, p, 1e-6 * p);
  EXPECT_DOUBLE_EQ(r.G_mean, f.slope);
}

TEST(GMethodChecks, WarnsWhenRSquaredFalls)
{
  // Exactly linear near the peak, increasingly noisy away from it: R^2 falls group by group.
  std::mt19937                     rng(4);
  std::normal_distribution<double> gn(0, 1);
  std::vector<EnergySample>        s;
  for (int i = 0; i < 201; ++i)
  {
    const double d = std::fabs(i - 100.0);
    s.push_back({10L * i, 5000 - 10 * d, 93.0 * 1e-6 * i + (d > 20 ? 2e-4 * d * gn(rng) : 0.0),
                 1e-6 * i});
  }
  const auto r = regress_energy_area(s, 4, 10, 1.0);
  ASSERT_EQ(r.groups.size(), 4u);
  EXPECT_NEAR(r.groups[0].fit.slope, 93.0, 1e-9);
  EXPECT_GT(r.groups[0].fit.r2, 0.999999);
  EXPECT_TRUE(has(r.warnings, "R^2 falls from")) << r.warnings.size();
}

TEST(GMethodChecks, WarnsOnAWindowPastTheDataAndTooFewEvents)
{
  // The peak two samples before the end: every window wider than 2 runs past the data.
  std::vector<EnergySample> s;
  for (int i = 0; i < 50; ++i)
    s.push_back({10L * i, 100.0 * i, 93e-6 * i, 1e-6 * i});
  const auto r = regress_energy_area(s, 3, 5, 1.0);
  EXPECT_TRUE(has(r.warnings, "runs past the end of the data"));
  // Through run_gmethod: 10 events (< 50) are reported.
  std::vector<AeEvent> ev;
  for (int k = 0; k < 10; ++k)
    ev.push_back({10L * k, 0.02, 0, 0});
  GMethodOptions o;
  o.E  = 3.66e9;
  o.nu = 0.28;
  EXPECT_TRUE(has(run_gmethod(ev, s, geo, o).warnings, "too few AE events: 10"));
  // The peak is the last sample here, so all 10 events lie up to it.
  EXPECT_TRUE(has(run_gmethod(ev, s, geo, o).warnings, "too few AE events up to the peak: 10"));
}

TEST(GMethodChecks, WarnsWhenTheOutlineAreaFalls)
{
  // Step 100: events spread evenly up to a straight front at 0.6 R in every slice. Step 200:
  // many more events close to the notch edge only. The quantile front of the later cloud lies
  // behind the earlier one: the raw outline area falls, the running maximum is used, and the
  // run says so.
  std::mt19937                           rng(9);
  std::uniform_real_distribution<double> u01(0, 1);
  std::vector<AeEvent>                   ev;
  auto add = [&](long step, int n, double x_hi)
  {
    while (n > 0)
    {
      const double z = (u01(rng) - 0.5) * geo.B, x = u01(rng) * x_hi;
      if (x <= geo.notch_half_length(z))
        continue;
      ev.push_back({step, (n % 2 ? 1 : -1) * x, 0, z});
      --n;
    }
  };
  add(100, 2000, 0.6 * geo.R);
  add(200, 20000, 0.35 * geo.R);
  std::vector<EnergySample> s;
  for (int i = 0; i < 3; ++i)
    s.push_back({100L * i, 1000.0 + i, 1e-3 * i, 0});
  GMethodOptions o;
  o.E            = 3.66e9;
  o.nu           = 0.28;
  o.rule.max_gap = 1.0; // no gap cut: the quantile front alone moves back
  const auto r = run_gmethod(ev, s, geo, o);
  EXPECT_GE(r.area_decreases, 1);
  EXPECT_GT(r.max_area_drop, 0.02);
  EXPECT_TRUE(has(r.warnings, "the outline area fell"));
  // The area used is the running maximum: it never falls.
  EXPECT_GE(r.samples[2].area, r.samples[1].area);
}

// The groups' slopes are combined by inverse variance: a narrow, noisy window (large se) does
// not set G, equally precise groups give the plain mean, an exact fit falls back to it.
TEST(GMethodChecks, GroupSlopesCombinedByInverseVariance)
{
  using namespace ccnbd::compare;
  auto group = [](double slope, double se)
  {
    RegressionGroup g;
    g.fit.slope    = slope;
    g.fit.slope_se = se;
    return g;
  };
  GMethodResult r;
  r.groups = {group(5169, 2000), group(100, 5), group(110, 5)};
  combine_group_slopes(r);
  const double w1 = 1 / (2000.0 * 2000.0), w2 = 1 / 25.0;
  EXPECT_NEAR(r.G_mean, (5169 * w1 + 100 * w2 + 110 * w2) / (w1 + 2 * w2), 1e-9);
  EXPECT_LT(r.G_mean, 106.0);
  EXPECT_NEAR(r.G_unweighted, (5169 + 100 + 110) / 3.0, 1e-9);
  EXPECT_NEAR(r.G_sd, std::sqrt(((5169 - 1793.0) * (5169 - 1793.0) + (100 - 1793.0) * (100 - 1793.0) +
                                 (110 - 1793.0) * (110 - 1793.0)) / 2.0),
              1e-9);
  // Fully correlated groups: G_se = sum w se / sum w = (2000 w1 + 5 w2 + 5 w2) / (w1 + 2 w2).
  EXPECT_NEAR(r.G_se, (2000 * w1 + 10 * w2) / (w1 + 2 * w2), 1e-12);
  EXPECT_GT(r.G_se, 5.0); // never below the best group's se (independence would give 3.5)
  r.groups = {group(90, 3), group(96, 3)};
  combine_group_slopes(r);
  EXPECT_NEAR(r.G_mean, 93.0, 1e-12);
  EXPECT_NEAR(r.G_se, 3.0, 1e-12);
  r.groups = {group(90, 0), group(96, 3)};
  combine_group_slopes(r);
  EXPECT_NEAR(r.G_mean, 93.0, 1e-12);
  EXPECT_NEAR(r.G_se, 1.5, 1e-12); // plain mean: plain mean of the se's
}
