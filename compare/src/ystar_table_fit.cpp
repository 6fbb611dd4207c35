// Closed forms fitted to the Y*_min table (ystar_table.hpp): the ISRM form u exp(v alpha1) per
// (alpha0, alphaB) line, and one smooth polynomial of ln Y*_min over the whole range.
#include "ccnbd/compare/ystar_table.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/lsq.hpp"

#include <algorithm>
#include <cmath>

namespace ccnbd::compare
{
namespace
{
void accumulate(double rel, double& max_error, double& sum2)
{
  max_error = std::max(max_error, std::abs(rel));
  sum2 += rel * rel;
}
} // namespace

// ISRM 1995 (Fowell et al.), Eq. 4: Y*_min = u exp(v alpha1), u and v tabulated in (alpha0,
// alphaB). Fitted as ln Y = ln u + v alpha1 by least squares on each line's nodes.
UVFit fit_uv(const YstarTable& t)
{
  UVFit f;
  f.n_alpha0 = t.grid.n_alpha0;
  f.n_alphaB = t.grid.n_alphaB;
  double      sum2 = 0;
  std::size_t n    = 0;
  for (std::size_t k = 0; k < t.rows.size();)
  {
    const int           n1 = t.rows[k].member.n1;
    std::vector<double> x, y;
    for (int j = 0; j < n1; ++j)
    {
      x.push_back(t.rows[k + j].member.alpha1);
      y.push_back(std::log(t.rows[k + j].ymin_energy));
    }
    const auto c = polyfit_qr(x, y, 1);
    UVLine     L;
    L.alpha0 = t.rows[k].member.alpha0;
    L.alphaB = t.rows[k].member.alphaB;
    L.u      = std::exp(c[0]);
    L.v      = c[1];
    L.n      = n1;
    double s2 = 0;
    for (int j = 0; j < n1; ++j)
    {
      const double rel = L.u * std::exp(L.v * x[j]) / t.rows[k + j].ymin_energy - 1;
      accumulate(rel, L.max_error, s2);
      accumulate(rel, f.max_error, sum2);
      ++n;
    }
    L.rms_error = std::sqrt(s2 / n1);
    f.lines.push_back(L);
    k += n1;
  }
  f.rms_error = n ? std::sqrt(sum2 / n) : 0;
  return f;
}

double uv_value(const UVFit& f, const YstarTable& t, double alpha0, double alpha1, double alphaB)
{
  const auto a0 = t.grid.alpha0_nodes(), aB = t.grid.alphaB_nodes();
  const auto cell = [](const std::vector<double>& x, double q, double& w)
  {
    if (x.size() == 1)
    {
      w = 0;
      return 0;
    }
    int i = 0;
    while (i + 2 < int(x.size()) && x[i + 1] < q)
      ++i;
    w = std::clamp((q - x[i]) / (x[i + 1] - x[i]), 0.0, 1.0);
    return i;
  };
  double     w0 = 0, wB = 0;
  const int  i0 = cell(a0, alpha0, w0), iB = cell(aB, alphaB, wB);
  const auto at = [&](int j0, int jB) -> const UVLine&
  {
    j0 = std::min(j0, f.n_alpha0 - 1);
    jB = std::min(jB, f.n_alphaB - 1);
    return f.lines[std::size_t(j0) * f.n_alphaB + jB];
  };
  double u = 0, v = 0;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
    {
      const double w = (a ? w0 : 1 - w0) * (b ? wB : 1 - wB);
      u += w * at(i0 + a, iB + b).u;
      v += w * at(i0 + a, iB + b).v;
    }
  return u * std::exp(v * alpha1);
}

// One smooth fit over the range: ln Y*_min as a full polynomial of total degree `degree` in the
// centred variables, least squares by QR (core/lsq.hpp).
SmoothFit fit_smooth(const YstarTable& t, int degree)
{
  if (degree < 1 || degree > 8)
    throw InputError("smooth fit: degree = " + std::to_string(degree) + " outside [1, 8]");
  SmoothFit   f;
  const auto& G = t.grid;
  f.degree      = degree;
  f.c0 = 0.5 * (G.alpha0_min + G.alpha0_max), f.h0 = std::max(1e-9, 0.5 * (G.alpha0_max - G.alpha0_min));
  f.c1 = 0.5 * (G.alpha1_min + G.alpha1_max), f.h1 = 0.5 * (G.alpha1_max - G.alpha1_min);
  f.cB = 0.5 * (G.alphaB_min + G.alphaB_max), f.hB = std::max(1e-9, 0.5 * (G.alphaB_max - G.alphaB_min));
  for (int s = 0; s <= degree; ++s)
    for (int i = s; i >= 0; --i)
      for (int j = s - i; j >= 0; --j)
        f.exponents.push_back({i, j, s - i - j});
  std::vector<std::vector<double>> A;
  std::vector<double>              y;
  for (const auto& r : t.rows)
  {
    const double x0 = (r.member.alpha0 - f.c0) / f.h0, x1 = (r.member.alpha1 - f.c1) / f.h1,
                 xB = (r.member.alphaB - f.cB) / f.hB;
    std::vector<double> row;
    for (const auto& e : f.exponents)
      row.push_back(std::pow(x0, e[0]) * std::pow(x1, e[1]) * std::pow(xB, e[2]));
    A.push_back(row);
    y.push_back(std::log(r.ymin_energy));
  }
  if (A.size() < f.exponents.size())
    throw InputError("smooth fit: degree " + std::to_string(degree) + " needs " +
                     std::to_string(f.exponents.size()) + " geometries, the table has " +
                     std::to_string(A.size()));
  f.coefficients = lstsq_qr(A, y);
  double sum2    = 0;
  for (const auto& r : t.rows)
    accumulate(smooth_value(f, r.member.alpha0, r.member.alpha1, r.member.alphaB) / r.ymin_energy - 1,
               f.max_error, sum2);
  f.rms_error = std::sqrt(sum2 / double(t.rows.size()));
  return f;
}

double smooth_value(const SmoothFit& f, double alpha0, double alpha1, double alphaB)
{
  const double x0 = (alpha0 - f.c0) / f.h0, x1 = (alpha1 - f.c1) / f.h1, xB = (alphaB - f.cB) / f.hB;
  double       ln = 0;
  for (std::size_t k = 0; k < f.exponents.size(); ++k)
  {
    const auto& e = f.exponents[k];
    ln += f.coefficients[k] * std::pow(x0, e[0]) * std::pow(x1, e[1]) * std::pow(xB, e[2]);
  }
  return std::exp(ln);
}

nlohmann::json to_json(const UVFit& f)
{
  nlohmann::json lines = nlohmann::json::array();
  for (const auto& L : f.lines)
    lines.push_back({{"alpha0", L.alpha0},
                     {"alphaB", L.alphaB},
                     {"u", L.u},
                     {"v", L.v},
                     {"n_nodes", L.n},
                     {"max_relative_error", L.max_error},
                     {"rms_relative_error", L.rms_error}});
  return {{"form", "Ymin = u exp(v alpha1) (ISRM 1995), u and v per (alpha0, alphaB); between "
                   "lines bilinear in (alpha0, alphaB)"},
          {"max_relative_error", f.max_error},
          {"rms_relative_error", f.rms_error},
          {"lines", lines}};
}

nlohmann::json to_json(const SmoothFit& f)
{
  nlohmann::json terms = nlohmann::json::array();
  for (std::size_t k = 0; k < f.exponents.size(); ++k)
    terms.push_back({{"i_alpha0", f.exponents[k][0]},
                     {"j_alpha1", f.exponents[k][1]},
                     {"l_alphaB", f.exponents[k][2]},
                     {"c", f.coefficients[k]}});
  return {{"form", "ln Ymin = sum c x0^i x1^j xB^l, i + j + l <= degree, x = (alpha - centre)/"
                   "half_width"},
          {"degree", f.degree},
          {"centre", {f.c0, f.c1, f.cB}},
          {"half_width", {f.h0, f.h1, f.hB}},
          {"max_relative_error", f.max_error},
          {"rms_relative_error", f.rms_error},
          {"terms", terms}};
}
} // namespace ccnbd::compare
