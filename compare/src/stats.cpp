#include "ccnbd/compare/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ccnbd::compare
{
namespace
{
// Continued fraction for I_x(a, b) (A&S 26.5.8), evaluated by the modified Lentz method.
double beta_continued_fraction(double a, double b, double x)
{
  const double tiny = 1e-300, eps = 1e-15;
  double       c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny)
    d = tiny;
  d        = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m)
  {
    const double m2 = 2.0 * m;
    double       aa = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d               = 1.0 + aa * d;
    d               = std::abs(d) < tiny ? tiny : d;
    c               = 1.0 + aa / c;
    c               = std::abs(c) < tiny ? tiny : c;
    d               = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d  = 1.0 + aa * d;
    d  = std::abs(d) < tiny ? tiny : d;
    c  = 1.0 + aa / c;
    c  = std::abs(c) < tiny ? tiny : c;
    d  = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < eps)
      return h;
  }
  throw std::runtime_error("incomplete_beta: continued fraction did not converge");
}
} // namespace

double incomplete_beta(double a, double b, double x)
{
  if (!(a > 0) || !(b > 0) || !(x >= 0) || !(x <= 1))
    throw std::invalid_argument("incomplete_beta: need a, b > 0 and 0 <= x <= 1");
  if (x == 0 || x == 1)
    return x;
  const double log_front =
    std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  // Use the continued fraction where it converges fast, the symmetry relation elsewhere.
  if (x < (a + 1.0) / (a + b + 2.0))
    return std::exp(log_front) * beta_continued_fraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double f_distribution_upper_tail(double f, double d1, double d2)
{
  if (!(f >= 0))
    return 1.0;
  return incomplete_beta(0.5 * d2, 0.5 * d1, d2 / (d2 + d1 * f));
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
    return 0.5 * std::erfc(-t / std::sqrt(2.0));
  const double tail = 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t));
  return t >= 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double dof)
{
  if (!(p > 0 && p < 1))
    throw std::invalid_argument("student_t_quantile: p must lie in (0, 1)");
  if (p < 0.5)
    return -student_t_quantile(1 - p, dof);
  double lo = 0, hi = 1;
  while (student_t_cdf(hi, dof) < p)
    hi *= 2;
  while (hi - lo > 1e-12 * std::max(1.0, hi))
  {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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
