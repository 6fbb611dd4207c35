// The parts of a run's G-method against LEFM (gmethod_decomposition.hpp).
#include "ccnbd/compare/gmethod_decomposition.hpp"

#include "ccnbd/compare/stats.hpp"
#include "ccnbd/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ccnbd::compare
{
GMethodDecomposition decompose_gmethod(const std::vector<AeEvent>& events,
                                       const GMethodReport&        gm,
                                       double                      off_plane_distance,
                                       int                         windows)
{
  if (!(off_plane_distance > 0))
    throw InputError("G-method decomposition: off-plane distance " +
                     std::to_string(off_plane_distance) + " m (valid: > 0)");
  if (windows < 2)
    throw InputError("G-method decomposition: " + std::to_string(windows) +
                     " R-curve windows (valid: >= 2)");
  GMethodDecomposition d;
  d.off_plane_distance = off_plane_distance;
  const auto& S        = gm.samples;
  if (S.empty())
    return d;
  // the regression's window: up to the widest group's last sample
  std::size_t last = S.size() - 1;
  if (!gm.regression.groups.empty())
  {
    int hi = 0;
    for (const auto& g : gm.regression.groups)
      hi = std::max(hi, g.last);
    last = std::min<std::size_t>(static_cast<std::size_t>(hi), S.size() - 1);
  }
  d.up_to_step = S[last].step;
  for (const auto& e : events)
  {
    if (e.step > d.up_to_step)
      continue;
    const bool off = std::abs(e.y) > off_plane_distance;
    ++d.events;
    d.bond_energy += e.energy;
    if (off)
    {
      ++d.events_off_plane;
      d.bond_energy_off_plane += e.energy;
    }
  }
  if (d.events > 0)
    d.off_plane_count_fraction = double(d.events_off_plane) / double(d.events);
  if (d.bond_energy > 0)
    d.off_plane_energy_fraction = d.bond_energy_off_plane / d.bond_energy;
  if (S[last].area > 0)
    d.bond_energy_per_area = d.bond_energy / S[last].area;

  // R-curve: from the first sample with a crack to the last sample of the run
  std::size_t first = 0;
  while (first < S.size() && !(S[first].area > 0))
    ++first;
  if (first + 2 >= S.size())
    return d;
  const double A0 = S[first].area, A1 = S.back().area;
  if (!(A1 > A0))
    return d;
  for (int w = 0; w < windows; ++w)
  {
    const double        lo = A0 + (A1 - A0) * w / windows, hi = A0 + (A1 - A0) * (w + 1) / windows;
    std::vector<double> x, y;
    for (std::size_t i = first; i < S.size(); ++i)
      if (S[i].area >= lo && S[i].area <= hi)
      {
        x.push_back(S[i].area);
        y.push_back(S[i].fracture_energy);
      }
    // a slope needs >= 3 samples at two or more distinct areas
    if (x.size() < 3 || *std::max_element(x.begin(), x.end()) <= *std::min_element(x.begin(), x.end()))
      continue;
    d.window_area.push_back(0.5 * (lo + hi));
    d.window_G.push_back(linear_fit(x, y).slope);
  }
  if (d.window_G.size() >= 2 && d.window_G.front() > 0)
    d.r_curve_ratio = d.window_G.back() / d.window_G.front();
  // where the peak force lies in that growth: the window nearest to its area
  const auto pk = static_cast<std::size_t>(std::max(0, gm.regression.peak_index));
  if (pk < S.size() && !d.window_area.empty())
  {
    double best = 1e300;
    for (std::size_t w = 0; w < d.window_area.size(); ++w)
      if (std::abs(d.window_area[w] - S[pk].area) < best)
        best = std::abs(d.window_area[w] - S[pk].area), d.peak_window = static_cast<int>(w);
  }
  return d;
}
} // namespace ccnbd::compare
