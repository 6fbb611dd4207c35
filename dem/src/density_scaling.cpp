// Local density scaling (docs/dem-model.md Sect. 6, Eq. 21a).
#include "ccnbd/dem/density_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ccnbd::dem
{
DensityScaling scale_density(ParticleStore& p, const std::vector<double>& limits, double quantile)
{
  if (limits.size() != p.size())
    throw std::invalid_argument("scale_density: one limit per particle expected");
  if (!(quantile >= 0 && quantile < 1))
    throw std::invalid_argument("scale_density: quantile outside [0, 1)");
  DensityScaling out;
  out.quantile = quantile;
  if (p.size() == 0)
    return out;
  out.dt_unscaled = *std::min_element(limits.begin(), limits.end());
  if (quantile == 0)
    return out;
  std::vector<double> sorted(limits);
  const auto          q = static_cast<std::size_t>(std::floor(quantile * (sorted.size() - 1)));
  std::nth_element(sorted.begin(), sorted.begin() + q, sorted.end());
  const double t_q   = sorted[q];
  double       total = 0, added = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    total += p.mass[i];
    if (!(limits[i] < t_q))
      continue;
    const double f = (t_q / limits[i]) * (t_q / limits[i]);
    added += (f - 1) * p.mass[i];
    p.mass[i] *= f;
    p.inertia[i] *= f;
    out.max_factor = std::max(out.max_factor, f);
    ++out.scaled_particles;
  }
  out.added_mass_fraction = total > 0 ? added / total : 0;
  return out;
}
} // namespace ccnbd::dem
