// Least-squares polynomials by QR (core/lsq.hpp): exact recovery, the straight line against its
// closed form, degree clamping, and an offset abscissa where the normal equations lose digits.
#include "ccnbd/core/lsq.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using ccnbd::polyfit_qr;
using ccnbd::polyval;

TEST(Lsq, RecoversACubicExactly)
{
  std::vector<double> x, y;
  for (int i = 0; i < 9; ++i)
  {
    x.push_back(0.3 + 0.05 * i);
    y.push_back(1.0 - 2.0 * x.back() + 0.5 * std::pow(x.back(), 2) + 3.0 * std::pow(x.back(), 3));
  }
  const auto c = polyfit_qr(x, y, 3);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_NEAR(c[0], 1.0, 1e-10);
  EXPECT_NEAR(c[1], -2.0, 1e-9);
  EXPECT_NEAR(c[2], 0.5, 1e-8);
  EXPECT_NEAR(c[3], 3.0, 1e-8);
  EXPECT_NEAR(polyval(c, 0.42), y[0] + 0 * 0 + (1.0 - 2.0 * 0.42 + 0.5 * 0.42 * 0.42 +
                                                  3.0 * 0.42 * 0.42 * 0.42 - y[0]),
              1e-12);
}

TEST(Lsq, StraightLineMatchesTheClosedForm)
{
  const std::vector<double> x{0, 1, 2, 3, 4}, y{1.1, 2.9, 5.2, 6.8, 9.1};
  double mx = 2, my = 0, sxy = 0, sxx = 0;
  for (double v : y)
    my += v / 5;
  for (int i = 0; i < 5; ++i)
    sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
  const auto c = polyfit_qr(x, y, 1);
  EXPECT_NEAR(c[1], sxy / sxx, 1e-12);
  EXPECT_NEAR(c[0], my - c[1] * mx, 1e-12);
}

TEST(Lsq, ClampsTheDegreeAndChecksItsInput)
{
  EXPECT_EQ(polyfit_qr({1.0, 2.0}, {3.0, 5.0}, 4).size(), 2u); // a line through two points
  EXPECT_EQ(polyfit_qr({1.0}, {3.0}, -1).size(), 1u);
  EXPECT_TRUE(polyfit_qr({}, {}, 2).empty());
  EXPECT_THROW(polyfit_qr({1.0, 2.0}, {3.0}, 1), std::invalid_argument);
  EXPECT_THROW(polyfit_qr({1.0, 2.0}, {3.0, 4.0}, 1, 0.0, 0.0), std::invalid_argument);
}

// A quadratic about x = 1000 with a 1e-3 wide window (the Y*(alpha) minimum fit's situation in
// an unscaled variable): QR with the shift recovers it to rounding.
TEST(Lsq, ShiftedAndScaledAbscissa)
{
  std::vector<double> x, y;
  for (int i = 0; i < 5; ++i)
  {
    const double t = 1e-3 * (i - 2);
    x.push_back(1000 + t);
    y.push_back(1.1 + 0.2 * t + 40 * t * t);
  }
  const auto c = polyfit_qr(x, y, 2, 1000.0, 1e-3);
  EXPECT_NEAR(c[0], 1.1, 1e-9);
  EXPECT_NEAR(c[1] / 1e-3, 0.2, 1e-5);
  EXPECT_NEAR(c[2] / 1e-6, 40, 1e-3);
}
