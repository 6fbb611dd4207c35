// Simple linear regression with the statistics of Table 3 of the paper (slope, R^2, F statistic,
// its p value, residual variance), and the special functions they need.
#pragma once

#include <vector>

namespace ccnbd::compare
{
/// Regularised incomplete beta function I_x(a, b), 0 <= x <= 1, a, b > 0 (boost::math::ibeta;
/// std::invalid_argument outside that range).
double incomplete_beta(double a, double b, double x);

/// Upper tail P(F > f) of Fisher's F distribution with (d1, d2) degrees of freedom
/// (boost::math::fisher_f; 1 for f < 0, 0 for f = inf).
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

/// P(T <= t) of Student's t distribution with `dof` > 0 degrees of freedom (infinite: normal;
/// boost::math::students_t).
double student_t_cdf(double t, double dof);

/// The p-quantile of Student's t (0 < p < 1; boost::math::quantile).
double student_t_quantile(double p, double dof);

/// A mean over independent runs (packing seeds) with a two-sided interval that carries two
/// parts (GUM, JCGM 100:2008, Sect. 5 and Annex G):
///   u_seed = s / sqrt(n): the seeds' scatter (type A, n - 1 degrees of freedom);
///   u_reg  = sqrt(sum u_i^2) / n: each run's own regression uncertainty u_i (independent runs).
/// u = sqrt(u_seed^2 + u_reg^2), effective degrees of freedom by Welch-Satterthwaite with the
/// regression part taken as exactly known (nu_eff = (n - 1) u^4 / u_seed^4), half-width
/// t_{(1+level)/2, nu_eff} u. The seeds' scatter already holds each run's regression noise, so
/// adding u_reg makes the interval conservative, wider by at most sqrt(2).
/// With n = 1 there is no seed part: the interval is the normal one on u_reg alone.
struct MeanInterval
{
  int    n = 0;
  double mean = 0, sd = 0;         ///< of the values
  double u_seed = 0, u_reg = 0, u = 0;
  double dof = 0;                  ///< effective degrees of freedom (infinity: normal)
  double level = 0.95, half_width = 0;
  double lo() const { return mean - half_width; }
  double hi() const { return mean + half_width; }
};

/// Throws std::invalid_argument for no values, sizes that differ, a negative u_i, or a level
/// outside (0, 1).
MeanInterval mean_interval(const std::vector<double>& values,
                           const std::vector<double>& regression_u,
                           double                     level = 0.95);
} // namespace ccnbd::compare
