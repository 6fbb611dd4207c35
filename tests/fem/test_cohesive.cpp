// Cohesive-crack model (fem/include/ccnbd/fem/cohesive.hpp): the laws, a cohesive bar against
// its closed-form solution (peak load, post-peak branch, energy = G_c * area), snap-back detected
// under displacement control and traced under opening control.
#include "ccnbd/fem/cohesive.hpp"
#include "ccnbd/fem/elasticity.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ccnbd::fem;

namespace
{
CohesiveLaw bar_law(CohesiveLawKind k = CohesiveLawKind::bilinear)
{
  CohesiveLaw l;
  l.kind    = k;
  l.sigma_t = 2e6;
  l.G_c     = 50;
  return l;
}
constexpr double E = 10e9, nu = 0.2, w = 0.01;
} // namespace

TEST(Cohesive, LawsDissipateGcAndHaveConsistentTangents)
{
  for (const auto kind : {CohesiveLawKind::bilinear, CohesiveLawKind::exponential})
  {
    const CohesiveLaw l = bar_law(kind);
    // envelope peak = sigma_t at delta_0; the area under the envelope = G_c (numerically)
    EXPECT_NEAR(l.envelope(l.delta_0()), l.sigma_t, 1e-9 * l.sigma_t);
    double area = 0;
    const int n = 200000;
    const double top = 20 * l.delta_c(), h = top / n;
    for (int i = 0; i < n; ++i)
      area += h * l.envelope((i + 0.5) * h);
    EXPECT_NEAR(area, l.G_c, 1e-4 * l.G_c);
    EXPECT_NEAR(l.dissipation(top), l.G_c, 1e-6 * l.G_c);
    // tangent by central differences on the loading branch and on an unloading branch
    for (const double x : {0.3, 0.7, 1.5, 3.0})
    {
      const double dl = x * l.delta_0(), e = 1e-6 * dl;
      if (kind == CohesiveLawKind::bilinear && std::abs(dl - l.delta_0()) < 2 * e)
        continue;
      const double fd = (l.traction(dl + e, 0).t - l.traction(dl - e, 0).t) / (2 * e);
      EXPECT_NEAR(l.traction(dl, 0).dt, fd, 1e-5 * l.K0()) << int(kind) << " x=" << x;
      const double k = 2 * dl; // unloading below kappa: secant
      EXPECT_NEAR(l.traction(dl, k).t, l.secant(k) * dl, 1e-9 * l.sigma_t);
    }
    // dissipation = work along the envelope up to kappa minus the elastic unloading triangle
    const double k = 1.7 * l.delta_0();
    double work = 0;
    for (int i = 0; i < n; ++i)
      work += (k / n) * l.envelope((i + 0.5) * k / n);
    EXPECT_NEAR(l.dissipation(k), work - 0.5 * l.envelope(k) * k, 1e-6 * l.G_c);
  }
}

// Bar of length L, cross-section w x w: uniaxial stress sigma, Delta = sigma L/E + delta/2
// (the model is the half of a bar of length 2L with a crack in the middle), P = sigma w^2.
TEST(Cohesive, BarMatchesClosedFormUnderDisplacementControl)
{
  ensure_mpi();
  const double L   = 0.05; // below the snap-back length E (delta_c - delta_0)/(2 sigma_t) = 0.124 m
  auto         bar = CohesiveModel::bar(L, w, 4, 1, CohesiveSetup{});
  const CohesiveLaw l = bar_law();
  CohesiveControl   c;
  c.stop_fraction = 0; // to full separation
  const auto r    = bar->run(E, nu, l, c);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_TRUE(r.completed);
  const double A = w * w;
  EXPECT_NEAR(r.P_max, l.sigma_t * A, 1e-6 * l.sigma_t * A);
  EXPECT_NEAR(r.displacement_at_peak, l.sigma_t * L / E + 0.5 * l.delta_0(), 1e-6 * L * l.sigma_t / E);
  // every step on the closed-form curve
  int post_peak = 0;
  for (const auto& s : r.steps)
  {
    const double sigma = s.P / A;
    const double delta = s.step <= r.peak_step
                             ? sigma / l.K0()
                             : l.delta_0() + (l.delta_c() - l.delta_0()) * (1 - sigma / l.sigma_t);
    if (s.step > r.peak_step && sigma > 1e-6 * l.sigma_t)
      ++post_peak;
    if (sigma > 1e-6 * l.sigma_t) // (after full separation P = 0 for any displacement)
      EXPECT_NEAR(s.displacement, sigma * L / E + 0.5 * delta, 1e-6 * l.delta_c()) << s.step;
    EXPECT_LT(s.balance_error, 2e-3) << s.step;
    EXPECT_LE(s.newton_iterations, 6) << s.step;
  }
  EXPECT_GE(post_peak, 20);
  // fully separated: the dissipated energy of the (half) model is G_c * A / 2, and W_ext equals it
  const auto& last = r.steps.back();
  EXPECT_NEAR(last.D_dissipated, 0.5 * l.G_c * A, 1e-9 * l.G_c * A);
  EXPECT_NEAR(last.W_ext, 0.5 * l.G_c * A, 2e-3 * l.G_c * A);
  EXPECT_NEAR(last.cracked_area, A, 1e-9 * A);
}

TEST(Cohesive, SnapBackIsDetectedUnderDisplacementControlAndTracedByOpeningControl)
{
  ensure_mpi();
  const double L   = 0.3; // longer than the snap-back length 0.124 m
  auto         bar = CohesiveModel::bar(L, w, 6, 1, CohesiveSetup{});
  const CohesiveLaw l = bar_law();
  const double      A = w * w;
  CohesiveControl   c;
  c.stop_fraction = 0;
  c.max_cuts      = 4;
  const auto rd   = bar->run(E, nu, l, c);
  EXPECT_FALSE(rd.failure.empty());
  EXPECT_NE(rd.failure.find("snap-back suspected"), std::string::npos) << rd.failure;

  c.mode        = CohesiveControl::Mode::opening;
  const auto ro = bar->run(E, nu, l, c);
  ASSERT_TRUE(ro.failure.empty()) << ro.failure;
  EXPECT_NEAR(ro.P_max, l.sigma_t * A, 1e-6 * l.sigma_t * A);
  // the displacement decreases after the peak (snap-back), along the closed form
  bool went_back = false;
  for (const auto& s : ro.steps)
  {
    if (s.step > ro.peak_step + 1 && s.displacement < ro.displacement_at_peak)
      went_back = true;
    const double sigma = s.P / A;
    if (s.step > ro.peak_step && sigma > 1e-6 * l.sigma_t)
      EXPECT_NEAR(s.displacement,
                  sigma * L / E +
                      0.5 * (l.delta_0() + (l.delta_c() - l.delta_0()) * (1 - sigma / l.sigma_t)),
                  1e-6 * l.delta_c());
  }
  EXPECT_TRUE(went_back);
  EXPECT_NEAR(ro.steps.back().D_dissipated, 0.5 * l.G_c * A, 1e-9 * l.G_c * A);
  EXPECT_LT(ro.steps.back().balance_error, 5e-3);
}

TEST(Cohesive, ExponentialBarPeaksAtSigmaTAndDissipatesGc)
{
  ensure_mpi();
  auto              bar = CohesiveModel::bar(0.02, w, 2, 1, CohesiveSetup{});
  const CohesiveLaw l   = bar_law(CohesiveLawKind::exponential);
  CohesiveControl   c;
  c.mode                = CohesiveControl::Mode::opening;
  c.stop_fraction       = 0;
  c.max_opening_over_dc = 6; // exponential: 1 - (1 + 2e*6)exp(-2e*6) of G_c dissipated
  c.step_over_dc        = 0.01;
  const auto r          = bar->run(E, nu, l, c);
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  const double A = w * w;
  EXPECT_NEAR(r.P_max, l.sigma_t * A, 2e-3 * l.sigma_t * A); // sampled maximum of a smooth peak
  const auto& last = r.steps.back();
  // uniform opening: stored + dissipated = the work along the envelope, G_c (1 - (1 + x) e^-x)
  const double x = last.control_opening / (l.G_c / (std::exp(1.0) * l.sigma_t));
  EXPECT_GT(x, 5.0);
  EXPECT_NEAR(last.D_dissipated + last.U_cohesive, 0.5 * A * l.G_c * (1 - (1 + x) * std::exp(-x)),
              1e-6 * l.G_c * A);
  EXPECT_LT(last.balance_error, 5e-3);
}
