// The G-method of Xu et al. (Sect. 3, 4.3): outline, area, energy-area regression.
#include "ccnbd/compare/gmethod.hpp"

#include "ccnbd/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ccnbd::compare
{
namespace
{
// q-quantile of sorted values, linear interpolation between order statistics (Hyndman-Fan 7).
double quantile_sorted(const std::vector<double>& v, double q)
{
  const double pos = q * (v.size() - 1);
  const auto   lo  = static_cast<std::size_t>(std::floor(pos));
  const auto   hi  = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}
} // namespace

// Sect. 3: "the upper and lower boundary-points of the fracture profile are determined according
// to the coordinate components of AE along the cracking direction"; the rule that makes this
// robust is stated in OutlineRule and docs/gmethod.md.
Outline detect_outline(const std::vector<AeEvent>&     events,
                       const meshes::ChevronGeometry& g,
                       const OutlineRule&             rule)
{
  if (rule.slices < 1 || !(rule.quantile_lo >= 0 && rule.quantile_lo < rule.quantile &&
                          rule.quantile <= 1) ||
      rule.min_events < 1 || !(rule.gap_factor > 0))
    throw InputError("G-method outline rule: need slices >= 1, 0 <= quantile_lo < quantile <= 1, "
                     "min_events >= 1, gap_factor > 0");
  const int                        n  = rule.slices;
  const double                     dz = g.B / n;
  // Slice k: [2k] the +x side, [2k+1] the -x side; each event as (d, |x|).
  std::vector<std::vector<std::pair<double, double>>> d(2 * n);
  for (const auto& e : events)
  {
    if (std::abs(e.z) > 0.5 * g.B)
      continue; // outside the specimen through the thickness: cannot belong to the crack plane
    const int k = std::clamp(static_cast<int>(std::floor((e.z + 0.5 * g.B) / dz)), 0, n - 1);
    d[2 * k + (e.x >= 0 ? 0 : 1)].emplace_back(
      std::max(0.0, std::abs(e.x) - g.notch_half_length(e.z)), std::abs(e.x));
  }
  // The typical spacing of events along the crack, pooled over all slice sides.
  std::vector<double> gaps;
  for (auto& v : d)
  {
    std::sort(v.begin(), v.end());
    for (std::size_t i = 0; i < v.size(); ++i)
      gaps.push_back(v[i].first - (i ? v[i - 1].first : 0.0));
  }
  Outline o;
  if (rule.max_gap > 0)
    o.max_gap = rule.max_gap;
  else if (!gaps.empty())
  {
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    o.max_gap = rule.gap_factor * gaps[gaps.size() / 2];
  }
  for (int k = 0; k < n; ++k)
  {
    const double zc    = -0.5 * g.B + (k + 0.5) * dz;
    const double notch = g.notch_half_length(zc);
    // Cracked length of the slice side for a front at xf, averaged over the slice width.
    const auto cracked = [&](double xf) {
      const int m = 64;
      double    s = 0;
      for (int j = 0; j < m; ++j)
        s += std::max(0.0, xf - g.notch_half_length(zc - 0.5 * dz + (j + 0.5) * dz / m)) / m;
      return s;
    };
    double       front[2], length[2] = {0, 0};
    int          count[2];
    for (int side = 0; side < 2; ++side)
    {
      const auto& v   = d[2 * k + side];
      std::size_t run = 0; // the events connected to the notch edge
      while (run < v.size() && v[run].first - (run ? v[run - 1].first : 0.0) <= o.max_gap)
        ++run;
      o.stray_events += static_cast<int>(v.size() - run);
      count[side] = static_cast<int>(run);
      front[side] = notch;
      if (static_cast<int>(run) >= rule.min_events)
      {
        std::vector<double> x;
        for (std::size_t i = 0; i < run; ++i)
          x.push_back(v[i].second);
        std::sort(x.begin(), x.end());
        const double xa = quantile_sorted(x, rule.quantile_lo), xb = quantile_sorted(x, rule.quantile);
        front[side] = std::clamp(
          xb + (1 - rule.quantile) / (rule.quantile - rule.quantile_lo) * (xb - xa), x.front(), g.R);
        length[side] = cracked(front[side]);
      }
    }
    o.z.push_back(zc);
    o.front_pos.push_back(front[0]);
    o.front_neg.push_back(front[1]);
    o.events_pos.push_back(count[0]);
    o.events_neg.push_back(count[1]);
    o.cracked_area += (length[0] + length[1]) * dz;
  }
  o.outline_area = polygon_area(o.polygon());
  return o;
}

std::vector<std::array<double, 2>> Outline::polygon() const
{
  std::vector<std::array<double, 2>> p;
  if (z.empty())
    return p;
  const double dz   = z.size() > 1 ? z[1] - z[0] : 2 * std::abs(z[0]);
  const double zlo  = z.front() - 0.5 * dz, zhi = z.back() + 0.5 * dz;
  // Step outline: each slice's front holds over the slice width.
  for (std::size_t k = 0; k < z.size(); ++k)
  {
    p.push_back({front_pos[k], k == 0 ? zlo : z[k] - 0.5 * dz});
    p.push_back({front_pos[k], k + 1 == z.size() ? zhi : z[k] + 0.5 * dz});
  }
  for (std::size_t k = z.size(); k-- > 0;)
  {
    p.push_back({-front_neg[k], k + 1 == z.size() ? zhi : z[k] + 0.5 * dz});
    p.push_back({-front_neg[k], k == 0 ? zlo : z[k] - 0.5 * dz});
  }
  return p;
}

Outline symmetric_outline(const Outline& o)
{
  Outline s = o;
  for (std::size_t k = 0; k < o.z.size(); ++k)
  {
    s.front_pos[k] = s.front_neg[k] = 0.5 * (o.front_pos[k] + o.front_neg[k]);
    s.events_pos[k] = s.events_neg[k] = o.events_pos[k] + o.events_neg[k];
  }
  s.outline_area = polygon_area(s.polygon());
  return s;
}

Outline critical_front_outline(const Outline& o, const meshes::ChevronGeometry& g)
{
  Outline           s = symmetric_outline(o);
  const std::size_t n = s.z.size();
  const auto cracked = [&](std::size_t k) {
    return s.events_pos[k] > 0 && s.front_pos[k] > g.notch_half_length(s.z[k]);
  };
  std::size_t best_lo = 0, best_hi = 0; // [lo, hi)
  long        best_events = -1;
  for (std::size_t k = 0; k < n;)
  {
    if (!cracked(k))
    {
      ++k;
      continue;
    }
    std::size_t e = k;
    long        events = 0;
    for (; e < n && cracked(e); ++e)
      events += s.events_pos[e];
    if (e - k > best_hi - best_lo || (e - k == best_hi - best_lo && events > best_events))
    {
      best_lo = k, best_hi = e, best_events = events;
    }
    k = e;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (k < best_lo || k >= best_hi)
      s.front_pos[k] = s.front_neg[k] = g.notch_half_length(s.z[k]);
  s.outline_area = polygon_area(s.polygon());
  return s;
}

std::vector<std::array<double, 2>> front_polyline(const Outline&                 o,
                                                  const meshes::ChevronGeometry& g,
                                                  int                            side)
{
  const auto&                        f = side > 0 ? o.front_pos : o.front_neg;
  const auto&                        c = side > 0 ? o.events_pos : o.events_neg;
  std::vector<std::array<double, 2>> p;
  const double                       sign = side > 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < o.z.size(); ++k)
  {
    if (c[k] == 0 || f[k] <= g.notch_half_length(o.z[k]))
      continue;
    if (p.empty()) // where this front meets the notch edge below the slice centre
    {
      const double ze = -g.ligament_half_width(f[k]);
      if (ze < o.z[k])
        p.push_back({sign * f[k], ze});
    }
    p.push_back({sign * f[k], o.z[k]});
  }
  if (!p.empty())
  {
    const double xf = std::abs(p.back()[0]), ze = g.ligament_half_width(xf);
    if (ze > p.back()[1])
      p.push_back({p.back()[0], ze});
  }
  return p;
}

double polygon_area(const std::vector<std::array<double, 2>>& p)
{
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    s += a[0] * b[1] - b[0] * a[1];
  }
  return 0.5 * std::abs(s);
}

// Andrew's monotone chain.
double convex_hull_area(std::vector<std::array<double, 2>> p)
{
  if (p.size() < 3)
    return 0;
  std::sort(p.begin(), p.end());
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(2 * p.size());
  std::size_t                        k = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;)
  {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return polygon_area(h);
}

// The groups' G combined (docs/gmethod.md, "Regression"): the paper takes the plain mean of
// Table 3's groups, whose slopes are equally good there. A narrow window of a noisy DEM run can
// give a slope many times the others with a large standard error (coarse C-8: 5169 J/m^2,
// R^2 0.80, against 89-115 J/m^2 in the six wider groups), so G is the mean weighted by
// 1/se^2 (inverse variance), which equals the plain mean when the groups are equally precise.
// A group with se = 0 (an exact fit) makes the weights meaningless: then the plain mean is used.
// G_sd stays the plain spread of the groups' slopes; G_unweighted the plain mean.
void combine_group_slopes(GMethodResult& r)
{
  const std::size_t n = r.groups.size();
  double            plain = 0, wsum = 0, wg = 0;
  bool              exact = false;
  for (const auto& g : r.groups)
  {
    plain += g.fit.slope / n;
    const double se = g.fit.slope_se;
    if (!(se > 1e-12 * std::abs(g.fit.slope)))
      exact = true;
    else
    {
      wsum += 1 / (se * se);
      wg += g.fit.slope / (se * se);
    }
  }
  const bool weighted = !exact && wsum > 0;
  r.G_unweighted      = plain;
  r.G_mean            = weighted ? wg / wsum : plain;
  // Fully correlated groups (nested windows): se of sum w_k G_k / sum w_k is sum w_k se_k / sum w_k.
  double wse = 0, wn = 0;
  for (const auto& g : r.groups)
  {
    const double se = g.fit.slope_se, w = weighted ? 1 / (se * se) : 1.0;
    wse += w * se;
    wn += w;
  }
  r.G_se = wn > 0 ? wse / wn : 0.0;
  double ss      = 0;
  for (const auto& g : r.groups)
    ss += (g.fit.slope - plain) * (g.fit.slope - plain);
  r.G_sd = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
}

// Sect. 4.3 and Table 3: G is the slope of the accumulated fracture energy E_s (Eq. 8) against
// the fracture area (Eq. 2), fitted on groups of samples chosen symmetrically about the peak.
GMethodResult regress_energy_area(const std::vector<EnergySample>& s,
                                  int                              n_groups,
                                  int                              min_half_width,
                                  double                           max_fraction)
{
  GMethodResult r;
  const int     n = static_cast<int>(s.size());
  if (n < 3)
  {
    r.warnings.push_back("too few energy samples (" + std::to_string(n) +
                         "): no regression possible");
    return r;
  }
  r.peak_index = static_cast<int>(
    std::max_element(s.begin(), s.end(), [](auto& a, auto& b) { return a.force < b.force; }) -
    s.begin());
  const int room = std::min(r.peak_index, n - 1 - r.peak_index);
  int       hw_max = static_cast<int>(std::floor(max_fraction * room));
  if (hw_max < min_half_width)
  {
    std::ostringstream os;
    os << "regression window runs past the end of the data: the peak is " << room
       << " samples from the nearer end, the smallest group needs " << min_half_width
       << "; windows clipped to " << std::max(hw_max, 1) << " samples each side";
    r.warnings.push_back(os.str());
    hw_max         = std::max(hw_max, 1);
    min_half_width = hw_max;
  }
  std::vector<double> Gs;
  for (int k = 0; k < n_groups; ++k)
  {
    const int hw = n_groups == 1 ? hw_max
                                 : min_half_width + (hw_max - min_half_width) * k / (n_groups - 1);
    RegressionGroup grp;
    grp.index = k + 1;
    grp.first = r.peak_index - hw;
    grp.last  = r.peak_index + hw;
    std::vector<double> a, e;
    for (int i = grp.first; i <= grp.last; ++i)
    {
      a.push_back(s[i].area);
      e.push_back(s[i].fracture_energy);
    }
    int decreases = 0;
    for (std::size_t i = 1; i < a.size(); ++i)
      decreases += a[i] < a[i - 1];
    if (decreases)
      r.warnings.push_back("group " + std::to_string(k + 1) + ": the fracture area decreases " +
                           std::to_string(decreases) + " times within the window");
    try
    {
      grp.fit = linear_fit(a, e);
    }
    catch (const std::invalid_argument& ex)
    {
      r.warnings.push_back("group " + std::to_string(k + 1) + ": " + ex.what() +
                           " (the fracture area does not grow)");
      continue;
    }
    if (grp.fit.r2 < 0.95)
      r.warnings.push_back("group " + std::to_string(k + 1) + ": poor linearity, R^2 = " +
                           std::to_string(grp.fit.r2));
    if (!r.groups.empty() && grp.fit.r2 < r.groups.back().fit.r2 - 0.02)
      r.warnings.push_back("group " + std::to_string(k + 1) + ": R^2 falls from " +
                           std::to_string(r.groups.back().fit.r2) + " to " +
                           std::to_string(grp.fit.r2));
    Gs.push_back(grp.fit.slope);
    r.groups.push_back(grp);
  }
  if (!Gs.empty())
    combine_group_slopes(r);
  return r;
}
double clean_cut_fracture_energy(double phi, double Z, double lambda, double r, double sigma,
                                 double E_b)
{
  return 3.0 * phi * Z * lambda * lambda * r * sigma * sigma / (8.0 * E_b);
}
} // namespace ccnbd::compare
