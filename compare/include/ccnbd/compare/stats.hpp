// Simple linear regression with the statistics of Table 3 of the paper (slope, R^2, F statistic,
// its p value, residual variance), and the special functions they need.
#pragma once

#include <vector>

namespace ccnbd::compare
{
/// Regularised incomplete beta function I_x(a, b), 0 <= x <= 1, a, b > 0 (continued fraction,
/// modified Lentz method; Abramowitz & Stegun 26.5.8). Accurate to ~1e-14 relative.
double incomplete_beta(double a, double b, double x);

/// Upper tail P(F > f) of Fisher's F distribution with (d1, d2) degrees of freedom:
///   p = I_{d2/(d2 + d1 f)}(d2/2, d1/2).
double f_distribution_upper_tail(double f, double d1, double d2);

struct LinearFit
{
  int    n         = 0;
  double slope     = 0; ///< the "monomial coefficient" of Table 3
  double intercept = 0;
  double r2        = 0; ///< coefficient of determination
  double f_stat    = 0; ///< F = SSR / (SSE / (n - 2)), 1 and n - 2 degrees of freedom
  double p_value   = 0; ///< P(F(1, n-2) > f_stat)
  double variance  = 0; ///< residual variance SSE / (n - 2)
  double slope_se  = 0; ///< standard error of the slope
};

/// Least squares y = slope x + intercept. Needs n >= 3 and x not all equal (std::invalid_argument).
LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y);
} // namespace ccnbd::compare
