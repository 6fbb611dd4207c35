// The findings of a report (issue 26): the paper's question answered with the report's own
// numbers, sentence by sentence, from the cells and the summary (the same data as results.json),
// so that any specimen file gets its own. Nothing here is pasted: a sentence whose numbers are
// missing (a method not run) is left out or says what is missing.
#include "ccnbd/compare/report.hpp"

#include "figures_util.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ccnbd::compare
{
namespace
{
using figures_detail::fmt;

std::string signed_pct(double v)
{
  char b[64];
  std::snprintf(b, sizeof b, "%+.1f %%", v);
  return b;
}

const MethodSummary2* summary_of(const Report& r, const std::string& key)
{
  for (std::size_t i = 0; i < r.methods.size(); ++i)
    if (r.methods[i].key == key && r.summary[i].n > 0)
      return &r.summary[i];
  return nullptr;
}

const Method* method_of(const Report& r, const std::string& key)
{
  for (const auto& m : r.methods)
    if (m.key == key)
      return &m;
  return nullptr;
}

// Per specimen, Y* of method `a` over Y* of method `b` - 1 [%], where both were computed.
std::vector<std::pair<std::string, double>> ystar_ratios(const Report&      r,
                                                         const std::string& a,
                                                         const std::string& b)
{
  std::vector<std::pair<std::string, double>> v;
  if (!method_of(r, a) || !method_of(r, b))
    return v;
  for (const auto& s : r.set.specimens)
  {
    const auto& x = r.results.at(s.name).at(a);
    const auto& y = r.results.at(s.name).at(b);
    if (x.computed && y.computed && x.ystar > 0 && y.ystar > 0)
      v.emplace_back(s.name, 100 * (x.ystar / y.ystar - 1));
  }
  return v;
}

std::string range_text(const std::vector<std::pair<std::string, double>>& v)
{
  const auto [lo, hi] = std::minmax_element(
      v.begin(), v.end(), [](auto& p, auto& q) { return p.second < q.second; });
  std::string s = lo == hi ? signed_pct(lo->second)
                           : signed_pct(lo->second) + " (" + lo->first + ") to " +
                                 signed_pct(hi->second) + " (" + hi->first + ")";
  return s;
}
} // namespace

std::vector<std::string> report_findings(const Report& r)
{
  std::vector<std::string> out;
  const double             ref = r.reference_kic;
  // 1. The CCNBD-SCB gap of every method.
  std::string gaps;
  for (std::size_t i = 0; i < r.methods.size(); ++i)
    if (r.summary[i].n > 0)
      gaps += (gaps.empty() ? "" : "; ") + r.methods[i].label + " " +
              fmt(r.summary[i].mean / 1e6, 3) + " (" + signed_pct(r.summary[i].vs_reference_percent) +
              ", n = " + std::to_string(r.summary[i].n) + ")";
  if (!gaps.empty())
    out.push_back("The CCNBD-SCB gap, as the mean K_IC over the specimens against the SCB "
                  "reference " + fmt(ref / 1e6, 3) + " MPa m^0.5: " + gaps + ".");
  // 2. Does the G-method narrow the gap?
  const auto* gm   = summary_of(r, "g_method");
  const auto* isrm = summary_of(r, "isrm");
  if (gm && isrm)
  {
    const double dg = std::abs(gm->vs_reference_percent), di = std::abs(isrm->vs_reference_percent);
    std::string  cells;
    int          covering = 0, with_interval = 0;
    for (const auto& s : r.set.specimens)
    {
      const auto& c = r.results.at(s.name).at("g_method");
      if (!c.computed || !(c.kic_half_width > 0))
        continue;
      ++with_interval;
      covering += std::abs(c.kic - ref) <= c.kic_half_width;
      cells += (cells.empty() ? "" : ", ") + s.name + " " + fmt(c.kic / 1e6, 3) + " +- " +
               fmt(c.kic_half_width / 1e6, 3);
    }
    out.push_back(
        std::string("The DEM G-method ") + (dg < di ? "narrows" : "does not narrow") +
        " the gap: its mean lies " + fmt(dg, 1) + " % from SCB against " + fmt(di, 1) +
        " % for ISRM (" + (dg < di ? "narrower by " : "wider by ") + fmt(std::abs(di - dg), 1) +
        " percentage points)." +
        (with_interval ? " Its cells with their 95 % intervals (MPa m^0.5): " + cells + "; " +
                             std::to_string(covering) + " of " + std::to_string(with_interval) +
                             " intervals hold the SCB value."
                       : std::string(" Its cells carry no interval (a single run each).")));
  }
  else if (!gm && method_of(r, "g_method"))
    out.push_back("The DEM G-method was not computed for any specimen: the report cannot say "
                  "whether it narrows the gap (see the stability section).");
  // 3. Do curved fronts change Y*?
  const auto curved = ystar_ratios(r, "fem_curved", "fem_stca");
  const auto isok   = ystar_ratios(r, "fem_isok", "fem_stca");
  if (!curved.empty() || !isok.empty())
  {
    std::string s = "Curved fronts against the straight-through front (our FEM, same mesh "
                    "level): Y* ";
    if (!curved.empty())
      s += "on the DEM's critical front differs from the STCA Y*_min by " + range_text(curved);
    if (!isok.empty())
      s += std::string(curved.empty() ? "" : "; ") + "on the iso-K fronts by " + range_text(isok);
    s += ". These fronts come from the report's DEM and iso-K levels; a strongly curved front "
         "(the paper's Fig. 6 shapes) is not tested here, and ccnbd front ystar does not yet "
         "check its energy route on such fronts (docs/fem-curved.md), so the report does not "
         "generalise the curvature effect beyond these fronts.";
    out.push_back(s);
  }
  // 2b. The modelling choice the G-method's number depends on most: the damping work.
  if (gm)
  {
    std::string cells;
    for (const auto& s : r.set.specimens)
    {
      const auto& c = r.results.at(s.name).at("g_method");
      if (c.computed && c.details.contains("kic_with_damping_work"))
        cells += (cells.empty() ? "" : ", ") + s.name + " " +
                 fmt(c.details["kic_with_damping_work"].value("mean_Pa_sqrt_m", 0.0) / 1e6, 3);
    }
    if (!cells.empty())
      out.push_back("The G-method's K_IC depends strongly on one modelling choice: the cells "
                    "count as fracture energy E_s the Eq. 8 "
                    "residual less the work of the DEM's numerical damping (mean " +
                    fmt(gm->mean / 1e6, 3) + " MPa m^0.5); with the damping work counted as "
                    "fracture energy the same runs give (MPa m^0.5, mean over the seeds) " +
                    cells + ". The paper's Eq. 8 has no damping term.");
  }
  // 3b. The consistency check on the same DEM run: G-method against LEFM with that run's P_max
  // and the FEM Y* of its own front.
  std::string same;
  for (const auto& s : r.set.specimens)
  {
    const auto it = r.results.at(s.name).find("fem_curved");
    if (it == r.results.at(s.name).end() || !it->second.computed ||
        !it->second.details.contains("same_run_check"))
      continue;
    const auto& c = it->second.details["same_run_check"];
    same += (same.empty() ? "" : "; ") + s.name + " (seed " +
            std::to_string(c.value("seed", -1L)) + ", P_max " +
            fmt(c.value("dem_peak_force_N", 0.0), 0) + " N): G-method " +
            fmt(c.value("kic_gmethod_Pa_sqrt_m", 0.0) / 1e6, 3) + " +- " +
            fmt(1.96 * c.value("kic_gmethod_regression_u_Pa_sqrt_m", 0.0) / 1e6, 3) + ", LEFM " +
            fmt(c.value("kic_lefm_Pa_sqrt_m", 0.0) / 1e6, 3) + " (" +
            signed_pct(100 * c.value("gmethod_over_lefm_minus_1", 0.0)) + ")" +
            (c.contains("kic_gmethod_with_damping_work_Pa_sqrt_m")
                 ? ", G-method with the damping work counted " +
                       fmt(c.value("kic_gmethod_with_damping_work_Pa_sqrt_m", 0.0) / 1e6, 3)
                 : std::string());
  }
  if (!same.empty())
    out.push_back("The toolkit's consistency check on one and the same DEM run: the G-method's "
                  "K_IC against LEFM with that run's own peak force and the FEM Y* of its own "
                  "critical front (Eq. 1), MPa m^0.5, G-method +- 1.96 times its regression "
                  "uncertainty: " + same + ". Where the two disagree beyond that band, the DEM's "
                  "fracture energy is not the LEFM energy release rate of its front: the energy "
                  "the run releases goes partly into broken bonds and partly into the work of "
                  "its numerical damping, and LEFM counts both. The report does not yet split "
                  "the rest of the difference into its parts (outline area against the "
                  "broken-bond surface, microcracking off the crack plane, an R-curve).");
  // 4. What is left: the Y* of the ISRM table against our FEM's on the same geometry.
  const auto table = ystar_ratios(r, "isrm", "fem_stca");
  if (!table.empty())
    out.push_back("What drives the ISRM result: the ISRM table's Y*_min differs from our FEM's "
                  "STCA Y*_min on the same geometries by " + range_text(table) +
                  "; K_IC by Eq. 1 is proportional to Y*_min, so this is the part of the ISRM "
                  "gap that a Y* recalibration removes.");
  // 5. The DEM's modelling choices that the G-method's number depends on.
  if (method_of(r, "g_method"))
    out.push_back("The DEM G-method's K_IC rests on modelling choices that this report does not "
                  "vary: the particle size of its scene (the DEM resolution chart and "
                  "docs/gmethod-study.md), the load model and the material (the Methods list "
                  "names both).");
  return out;
}
} // namespace ccnbd::compare
