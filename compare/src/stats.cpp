#include "ccnbd/compare/stats.hpp"

#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ccnbd::compare
{
// The distributions come from Boost.Math (issue 29: the tested library, not a hand-written
// incomplete beta): regularised incomplete beta, Fisher's F, Student's t and its quantile.
double incomplete_beta(double a, double b, double x)
{
  if (!(a > 0) || !(b > 0) || !(x >= 0) || !(x <= 1))
    throw std::invalid_argument("incomplete_beta: need a, b > 0 and 0 <= x <= 1");
  return boost::math::ibeta(a, b, x);
}

double f_distribution_upper_tail(double f, double d1, double d2)
{
  if (!(f >= 0))
    return 1.0;
  if (std::isinf(f))
    return 0.0;
  return boost::math::cdf(boost::math::complement(boost::math::fisher_f(d1, d2), f));
}

LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y)
{
  if (x.size() != y.size())
    throw std::invalid_argument("linear_fit: x and y differ in length");
  const int n = static_cast<int>(x.size());
  if (n < 3)
    throw std::invalid_argument("linear_fit: needs at least 3 points, got " + std::to_string(n));
  double mx = 0, my = 0;
  for (int i = 0; i < n; ++i)
  {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxx = 0, sxy = 0, syy = 0;
  for (int i = 0; i < n; ++i)
  {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
    syy += (y[i] - my) * (y[i] - my);
  }
  const auto [xmin, xmax] = std::minmax_element(x.begin(), x.end());
  if (!(sxx > 0) || *xmin == *xmax)
    throw std::invalid_argument("linear_fit: all x values are equal");
  LinearFit fit;
  fit.n         = n;
  fit.slope     = sxy / sxx;
  fit.intercept = my - fit.slope * mx;
  double sse    = 0;
  for (int i = 0; i < n; ++i)
  {
    const double r = y[i] - (fit.slope * x[i] + fit.intercept);
    sse += r * r;
  }
  const double ssr = syy - sse;
  fit.r2           = syy > 0 ? 1.0 - sse / syy : 1.0;
  fit.variance     = sse / (n - 2);
  fit.slope_se     = std::sqrt(fit.variance / sxx);
  fit.f_stat       = fit.variance > 0 ? ssr / fit.variance : std::numeric_limits<double>::infinity();
  fit.p_value      = std::isfinite(fit.f_stat) ? f_distribution_upper_tail(fit.f_stat, 1, n - 2) : 0;
  return fit;
}

double student_t_cdf(double t, double dof)
{
  if (!(dof > 0))
    throw std::invalid_argument("student_t_cdf: degrees of freedom must be > 0");
  if (std::isinf(dof))
    return boost::math::cdf(boost::math::normal(), t);
  return boost::math::cdf(boost::math::students_t(dof), t);
}

double student_t_quantile(double p, double dof)
{
  if (!(p > 0 && p < 1))
    throw std::invalid_argument("student_t_quantile: p must lie in (0, 1)");
  if (!(dof > 0))
    throw std::invalid_argument("student_t_quantile: degrees of freedom must be > 0");
  if (std::isinf(dof))
    return boost::math::quantile(boost::math::normal(), p);
  return boost::math::quantile(boost::math::students_t(dof), p);
}

MeanInterval mean_interval(const std::vector<double>& v, const std::vector<double>& ureg,
                           double level)
{
  if (v.empty())
    throw std::invalid_argument("mean_interval: no values");
  if (ureg.size() != v.size())
    throw std::invalid_argument("mean_interval: " + std::to_string(v.size()) + " values but " +
                                std::to_string(ureg.size()) + " regression uncertainties");
  if (!(level > 0 && level < 1))
    throw std::invalid_argument("mean_interval: level must lie in (0, 1)");
  MeanInterval m;
  m.n     = static_cast<int>(v.size());
  m.level = level;
  double su2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    if (!(ureg[i] >= 0))
      throw std::invalid_argument("mean_interval: regression uncertainty " + std::to_string(i) +
                                  " is negative or not a number");
    m.mean += v[i] / m.n;
    su2 += ureg[i] * ureg[i];
  }
  double ss = 0;
  for (double x : v)
    ss += (x - m.mean) * (x - m.mean);
  m.sd     = m.n > 1 ? std::sqrt(ss / (m.n - 1)) : 0.0;
  m.u_seed = m.sd / std::sqrt(static_cast<double>(m.n));
  m.u_reg  = std::sqrt(su2) / m.n;
  m.u      = std::hypot(m.u_seed, m.u_reg);
  m.dof    = m.n > 1 && m.u_seed > 0
                 ? (m.n - 1) * std::pow(m.u / m.u_seed, 4)
                 : std::numeric_limits<double>::infinity();
  m.half_width = student_t_quantile(0.5 * (1 + level), m.dof) * m.u;
  return m;
}
} // namespace ccnbd::compare
