// Least-squares polynomials by QR (core/lsq.hpp): exact recovery, the straight line against its
// closed form, degree clamping, and an offset abscissa where the normal equations lose digits.
#include "ccnbd/core/lsq.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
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

namespace
{
// The fit this replaced (fem/src/isok.cpp before issue 29): normal equations with std::pow,
// eliminated by Gauss-Jordan with partial pivoting, no scaling.
std::vector<double> normal_equations_fit(const std::vector<double>& u, const std::vector<double>& w,
                                         int deg)
{
  const int                        m = deg + 1;
  std::vector<std::vector<double>> A(m, std::vector<double>(m + 1, 0.0));
  for (std::size_t k = 0; k < u.size(); ++k)
    for (int r = 0; r < m; ++r)
    {
      for (int c = 0; c < m; ++c)
        A[r][c] += std::pow(u[k], r + c);
      A[r][m] += std::pow(u[k], r) * w[k];
    }
  for (int c = 0; c < m; ++c)
  {
    int piv = c;
    for (int r = c + 1; r < m; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c]))
        piv = r;
    std::swap(A[c], A[piv]);
    for (int r = 0; r < m; ++r)
      if (r != c && A[c][c] != 0)
      {
        const double f = A[r][c] / A[c][c];
        for (int k = c; k <= m; ++k)
          A[r][k] -= f * A[c][k];
      }
  }
  std::vector<double> c(m);
  for (int r = 0; r < m; ++r)
    c[r] = A[r][r] != 0 ? A[r][m] / A[r][r] : 0.0;
  return c;
}
} // namespace

// A degree-4 fit on clustered abscissae (x = 2.00 ... 2.09, unscaled): the normal equations
// square a Vandermonde condition number of ~1e11 and lose the fit; QR keeps it to rounding.
TEST(Lsq, ClusteredAbscissaeWhereTheNormalEquationsLoseDigits)
{
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i)
  {
    const double t = 2.0 + 0.01 * i;
    x.push_back(t);
    y.push_back(1 + t + std::pow(t - 2.05, 2) - 3 * std::pow(t - 2.05, 3) + 5 * std::pow(t - 2.05, 4));
  }
  const auto   qr = polyfit_qr(x, y, 4), ne = normal_equations_fit(x, y, 4);
  double       e_qr = 0, e_ne = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
  {
    e_qr = std::max(e_qr, std::abs(polyval(qr, x[i]) / y[i] - 1));
    e_ne = std::max(e_ne, std::abs(polyval(ne, x[i]) / y[i] - 1));
  }
  std::cout << "degree-4 fit on x = 2.00..2.09: max relative misfit QR " << e_qr
            << ", normal equations " << e_ne << "\n";
  EXPECT_LT(e_qr, 1e-10);
  EXPECT_GT(e_ne, 1e3 * e_qr);
}

// On a well-conditioned case QR and the old fit agree to 1e-10 relative (the fits' values).
TEST(Lsq, AgreesWithTheOldFitWhereItWasWellConditioned)
{
  std::vector<double> x, y;
  for (int i = 0; i < 12; ++i)
  {
    x.push_back(-1 + 2.0 * i / 11);
    y.push_back(std::cos(1.3 * x.back()) + 0.1 * x.back());
  }
  const auto qr = polyfit_qr(x, y, 4), ne = normal_equations_fit(x, y, 4);
  for (std::size_t k = 0; k < qr.size(); ++k)
    EXPECT_NEAR(qr[k], ne[k], 1e-10 * std::max(1.0, std::abs(ne[k]))) << k;
}
