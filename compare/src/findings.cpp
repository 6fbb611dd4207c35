// The findings of a report (issue 26): the paper's question answered with the report's own
// numbers, sentence by sentence, from the cells and the summary (the same data as results.json),
// so that any specimen file gets its own. Nothing here is pasted: a sentence whose numbers are
// missing (a method not run) is left out or says what is missing.
#include "ccnbd/compare/figures.hpp"
#include "ccnbd/compare/report.hpp"

#include "figures_util.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>

namespace ccnbd::compare
{
namespace
{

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
              format_fixed(r.summary[i].mean / 1e6, 3) + " (" + signed_pct(r.summary[i].vs_reference_percent) +
              ", n = " + std::to_string(r.summary[i].n) + ")";
  if (!(ref > 0))
  {
    std::string means;
    for (std::size_t i = 0; i < r.methods.size(); ++i)
      if (r.summary[i].n > 0)
        means += (means.empty() ? "" : "; ") + r.methods[i].label + " " +
                 format_fixed(r.summary[i].mean / 1e6, 3) + " (n = " + std::to_string(r.summary[i].n) + ")";
    out.push_back("No reference K_IC was given, so no CCNBD-SCB gap is computed. Mean K_IC over "
                  "the specimens [MPa m^0.5]: " + (means.empty() ? "none computed" : means) + ".");
  }
  else if (!gaps.empty())
    out.push_back("The CCNBD-SCB gap, as the mean K_IC over the specimens against the SCB "
                  "reference " + format_fixed(ref / 1e6, 3) + " MPa m^0.5: " + gaps + ".");
  // 2. Does the G-method narrow the gap?
  const auto* gm   = summary_of(r, "g_method");
  const auto* isrm = summary_of(r, "isrm");
  if (gm && isrm && ref > 0)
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
      cells += (cells.empty() ? "" : ", ") + s.name + " " + format_fixed(c.kic / 1e6, 3) + " +- " +
               format_fixed(c.kic_half_width / 1e6, 3);
    }
    out.push_back(
        std::string("The DEM G-method ") + (dg < di ? "narrows" : "does not narrow") +
        " the gap: its mean lies " + format_fixed(dg, 1) + " % from SCB against " + format_fixed(di, 1) +
        " % for ISRM (" + (dg < di ? "narrower by " : "wider by ") + format_fixed(std::abs(di - dg), 1) +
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
    // the second route on the same meshes (docs/fem-curved.md "Two routes")
    std::string routes;
    double      worst = 0, tol = 0;
    int         checked = 0, flagged = 0;
    for (const auto& sp : r.set.specimens)
    {
      const auto it = r.results.at(sp.name).find("fem_curved");
      if (it == r.results.at(sp.name).end() || !it->second.computed ||
          !it->second.details.contains("second_route") ||
          !it->second.details["second_route"].is_object())
        continue;
      const auto&  sr = it->second.details["second_route"];
      const double d  = sr.value("difference", 0.0);
      tol             = sr.value("tolerance", 0.0);
      ++checked;
      flagged += std::abs(d) > tol ? 1 : 0;
      worst = std::abs(d) > std::abs(worst) ? d : worst;
      routes += (routes.empty() ? "" : ", ") + sp.name + " " + signed_pct(100 * d);
    }
    s += ". These fronts come from the report's DEM and iso-K levels.";
    if (checked > 0)
      s += " A second route to the DEM front's Y* on the same mesh (the mesh morphed along the "
           "front's normal, its ends sliding along the saw-cut edge) gives, against the domain "
           "integral: " + routes + " (tolerance " + format_fixed(100 * tol, 1) + " %; " +
           std::to_string(flagged) + " of " + std::to_string(checked) + " fronts flagged).";
    s += " The report does not generalise the curvature effect beyond these fronts: fronts "
         "whose centre and edges lie several millimetres apart (the paper's Fig. 6 shapes, and "
         "the critical front of the finest calibrated DEM run) lie further below the STCA at "
         "the same area, measured with both routes in docs/fem-curved.md (\"Two routes\").";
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
                 format_fixed(c.details["kic_with_damping_work"].value("mean_Pa_sqrt_m", 0.0) / 1e6, 3);
    }
    if (!cells.empty())
      out.push_back("The G-method's K_IC depends strongly on one modelling choice: the cells "
                    "count as fracture energy E_s the Eq. 8 "
                    "residual less the work of the DEM's numerical damping (mean " +
                    format_fixed(gm->mean / 1e6, 3) + " MPa m^0.5); with the damping work counted as "
                    "fracture energy the same runs give (MPa m^0.5, mean over the seeds) " +
                    cells + ". The paper's Eq. 8 has no damping term.");
  }
  // 3b. The consistency check on the same DEM runs: G-method against LEFM with each run's P_max
  // and the FEM Y* of its own front, over the seeds, and the parts the runs measure.
  std::string same, parts;
  for (const auto& sp : r.set.specimens)
  {
    const auto it = r.results.at(sp.name).find("fem_curved");
    if (it == r.results.at(sp.name).end() || !it->second.computed)
      continue;
    const auto& det = it->second.details;
    if (det.contains("consistency_over_seeds") && det["consistency_over_seeds"].is_object())
    {
      const auto& c = det["consistency_over_seeds"];
      same += (same.empty() ? "" : "; ") + sp.name + " " +
              signed_pct(100 * c.value("mean_gmethod_over_lefm_minus_1", 0.0)) + " +- " +
              format_fixed(100 * c.value("half_width_95", 0.0), 1) + " % (" +
              std::to_string(c.value("n_seeds", 0)) + " seeds)";
      std::string p;
      if (c.contains("with_damping_work_mean") && c["with_damping_work_mean"].is_number())
        p += "with the damping work counted " +
             signed_pct(100 * c["with_damping_work_mean"].get<double>());
      if (c.contains("off_plane_energy_fraction_mean") &&
          c["off_plane_energy_fraction_mean"].is_number())
        p += std::string(p.empty() ? "" : ", ") + "off-plane breaks hold " +
             format_fixed(100 * c["off_plane_energy_fraction_mean"].get<double>(), 0) +
             " % of the broken bonds' energy";
      if (c.contains("r_curve_window_G_mean_J_per_m2") &&
          c["r_curve_window_G_mean_J_per_m2"].is_array() &&
          c["r_curve_window_G_mean_J_per_m2"].size() == 4)
      {
        std::string w;
        for (const auto& v : c["r_curve_window_G_mean_J_per_m2"])
          w += (w.empty() ? "" : ", ") + format_fixed(v.get<double>(), 0);
        // the growth step that holds the peak in most seeds
        std::map<int, int> votes;
        for (const auto& v : c.value("r_curve_peak_window_per_seed", std::vector<int>()))
          ++votes[v];
        int peak = -1, most = 0;
        for (const auto& [k, n] : votes)
          if (n > most)
            peak = k, most = n;
        p += std::string(p.empty() ? "" : ", ") + "dE_s/dA in four equal steps of the crack's " +
             "growth " + w + " J/m^2" +
             (peak >= 0 ? " (the peak in step " + std::to_string(peak + 1) + ")" : "") +
             (c.contains("G_mean_J_per_m2") && c["G_mean_J_per_m2"].is_number()
                  ? " against the G-method's G " + format_fixed(c["G_mean_J_per_m2"].get<double>(), 0)
                  : std::string());
      }
      if (!p.empty())
        parts += (parts.empty() ? "" : "; ") + sp.name + ": " + p;
    }
    else if (det.contains("same_run_check"))
    {
      const auto& c = det["same_run_check"];
      same += (same.empty() ? "" : "; ") + sp.name + " (seed " +
              std::to_string(c.value("seed", -1L)) + " only) " +
              signed_pct(100 * c.value("gmethod_over_lefm_minus_1", 0.0));
    }
  }
  if (!same.empty())
    out.push_back("The toolkit's consistency check on the same DEM runs: the G-method's K_IC "
                  "against LEFM with each run's own peak force and the FEM Y* of its own "
                  "critical front (Eq. 1), G-method/LEFM - 1, mean +- 95 % interval over the "
                  "seeds: " + same + "." +
                  (parts.empty()
                       ? std::string()
                       : " Its parts, measured on the same runs: " + parts +
                             ". The damping work is the energy the runs release that the "
                             "G-method's E_s leaves out; off-plane breaks are energy E_s counts "
                             "and LEFM's crack does not; a slope that grows with the crack is an "
                             "R-curve, which the G-method's one slope about the peak averages "
                             "over."));
  // 4. What is left: the Y* of the ISRM table against our FEM's on the same geometry.
  const auto table = ystar_ratios(r, "isrm", "fem_stca");
  if (!table.empty())
    out.push_back("What drives the ISRM result: the ISRM table's Y*_min differs from our FEM's "
                  "STCA Y*_min on the same geometries by " + range_text(table) +
                  "; K_IC by Eq. 1 is proportional to Y*_min, so this is the part of the ISRM "
                  "gap that a Y* recalibration removes.");
  // 4b. Does the G-method's K_IC belong to the rock or to the model? The resolution study.
  for (const auto& [role, path] : r.inputs)
    if (role == "DEM resolution study" && method_of(r, "g_method"))
    {
      try
      {
        const auto st = dem_resolution_statement(path);
        if (!st.empty())
          out.push_back("The DEM resolution study (" + path + ", the resolution chart): " + st);
      }
      catch (const std::exception& e)
      {
        out.push_back(std::string("The DEM resolution study could not be read: ") + e.what());
      }
    }
  // 5. The DEM's modelling choices that the G-method's number depends on.
  if (method_of(r, "g_method"))
    out.push_back("The DEM G-method's K_IC rests on modelling choices that this report does not "
                  "vary: the particle size of its scene (the DEM resolution chart and "
                  "docs/gmethod-study.md), the load model and the material (the Methods list "
                  "names both).");
  return out;
}
} // namespace ccnbd::compare
