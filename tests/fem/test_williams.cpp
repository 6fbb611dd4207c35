// The auxiliary field of the interaction integral: Williams' plane-strain mode-I solution must be
// an elastic field (its stress is Hooke's law of its strain, with eps_33 = 0) and its analytic
// gradient must match finite differences of its displacement.
#include "ccnbd/fem/domain_integral.hpp"

#include <gtest/gtest.h>

#include <cmath>

using ccnbd::fem::williams_mode_I;

TEST(Williams, GradientMatchesFiniteDifferences)
{
  const double mu = 4e9, nu = 0.27, h = 1e-7;
  for (double th : {-2.9, -1.5, -0.3, 0.2, 1.1, 2.5, 3.0})
  {
    const double x1 = 0.01 * std::cos(th), x2 = 0.01 * std::sin(th);
    const auto   w = williams_mode_I(x1, x2, mu, nu);
    for (int i = 0; i < 2; ++i)
    {
      const double d1 =
          (williams_mode_I(x1 + h, x2, mu, nu).u[i] - williams_mode_I(x1 - h, x2, mu, nu).u[i]) /
          (2 * h);
      const double d2 =
          (williams_mode_I(x1, x2 + h, mu, nu).u[i] - williams_mode_I(x1, x2 - h, mu, nu).u[i]) /
          (2 * h);
      EXPECT_NEAR(w.du[i][0], d1, 1e-6 * std::abs(w.du[0][0]) + 1e-18) << th;
      EXPECT_NEAR(w.du[i][1], d2, 1e-6 * std::abs(w.du[0][0]) + 1e-18) << th;
    }
  }
}

TEST(Williams, StressIsHookesLawOfItsStrainInPlaneStrain)
{
  const double mu = 4e9, nu = 0.27, lambda = 2 * mu * nu / (1 - 2 * nu);
  for (double th : {-2.0, -0.7, 0.4, 1.9})
  {
    const auto   w   = williams_mode_I(0.003 * std::cos(th), 0.003 * std::sin(th), mu, nu);
    const double e11 = w.du[0][0], e22 = w.du[1][1], e12 = 0.5 * (w.du[0][1] + w.du[1][0]);
    const double tr = e11 + e22;
    const double s  = std::abs(w.sigma[0][0]) + std::abs(w.sigma[1][1]);
    EXPECT_NEAR(w.sigma[0][0], lambda * tr + 2 * mu * e11, 1e-9 * s);
    EXPECT_NEAR(w.sigma[1][1], lambda * tr + 2 * mu * e22, 1e-9 * s);
    EXPECT_NEAR(w.sigma[0][1], 2 * mu * e12, 1e-9 * s);
    EXPECT_NEAR(w.sigma[2][2], lambda * tr, 1e-9 * s);
  }
  // on the crack faces (theta = +-pi) the traction sigma_i2 vanishes
  const auto f = williams_mode_I(-0.01, 1e-12, mu, nu);
  EXPECT_NEAR(f.sigma[1][1], 0.0, 1e-6 * std::abs(f.sigma[0][0]) + 1e-9);
}
