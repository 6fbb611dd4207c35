#include "ccnbd/compare/gmethod_study.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace ccnbd::compare
{
namespace
{
void mean_sd(const std::vector<double>& v, double& mean, double& sd)
{
  mean = 0;
  sd   = 0;
  if (v.empty())
    return;
  for (double x : v)
    mean += x;
  mean /= static_cast<double>(v.size());
  if (v.size() < 2)
    return;
  for (double x : v)
    sd += (x - mean) * (x - mean);
  sd = std::sqrt(sd / static_cast<double>(v.size() - 1));
}

} // namespace

// Issue 6, "speed and accuracy side by side": per level mean and sd of K_IC over seeds; the
// cheapest level (mean wall time) whose K_IC is within the tolerance of the finest level's.
StudySummary summarize_study(const std::vector<StudyRun>& runs, double tolerance)
{
  StudySummary                             s;
  s.tolerance = tolerance;
  std::map<std::string, std::vector<const StudyRun*>> by;
  std::vector<std::string>                 order;
  for (const auto& r : runs)
  {
    if (!std::isfinite(r.kic) || !(r.radius_mean > 0))
      throw InputError("gmethod study: run " + r.level + " seed " + std::to_string(r.seed) +
                       ": K_IC = " + format_g(r.kic, 6) + ", mean radius = " + format_g(r.radius_mean, 6) +
                       " m (need a finite K_IC and a radius > 0)");
    auto& v = by[r.level];
    if (v.empty())
      order.push_back(r.level);
    else if (std::fabs(v.front()->radius_mean - r.radius_mean) > 1e-9 * r.radius_mean)
      throw InputError("gmethod study: level '" + r.level + "' has runs with mean radius " +
                       format_g(v.front()->radius_mean, 6) + " and " + format_g(r.radius_mean, 6) + " m");
    v.push_back(&r);
  }
  for (const auto& name : order)
  {
    const auto&         v = by[name];
    StudyLevel          L;
    std::vector<double> kic, pk, wall, np, ae;
    L.level       = name;
    L.radius_mean = v.front()->radius_mean;
    L.runs        = static_cast<int>(v.size());
    L.r2_min      = 1;
    for (const StudyRun* r : v)
    {
      kic.push_back(r->kic);
      pk.push_back(r->peak_force);
      wall.push_back(r->wall_seconds);
      np.push_back(static_cast<double>(r->particles));
      ae.push_back(static_cast<double>(r->ae_events));
      L.r2_min = std::min(L.r2_min, r->r2_min);
    }
    double dummy = 0;
    mean_sd(kic, L.kic_mean, L.kic_sd);
    mean_sd(pk, L.peak_force_mean, L.peak_force_sd);
    mean_sd(wall, L.wall_mean, dummy);
    mean_sd(np, L.particles, dummy);
    mean_sd(ae, L.ae_events, dummy);
    s.levels.push_back(L);
  }
  std::stable_sort(s.levels.begin(),
                   s.levels.end(),
                   [](const StudyLevel& a, const StudyLevel& b)
                   { return a.radius_mean > b.radius_mean; });
  if (s.levels.empty())
  {
    s.note = "no runs";
    return s;
  }
  s.finest           = static_cast<int>(s.levels.size()) - 1;
  const auto& F      = s.levels[s.finest];
  const double kfine = F.kic_mean;
  std::ostringstream unresolved; // levels within the tolerance by the mean only
  for (std::size_t i = 0; i < s.levels.size(); ++i)
  {
    auto& L             = s.levels[i];
    L.kic_rel_to_finest = L.kic_mean / kfine - 1;
    const bool finest   = static_cast<int>(i) == s.finest;
    L.kic_rel_se        = finest ? 0.0
                          : (L.runs < 2 || F.runs < 2)
                              ? std::nan("")
                              : std::sqrt(L.kic_sd * L.kic_sd / L.runs +
                                          F.kic_sd * F.kic_sd / F.runs) /
                                    std::fabs(kfine);
    L.within_tolerance =
        finest || (std::isfinite(L.kic_rel_se) &&
                   std::fabs(L.kic_rel_to_finest) + 2 * L.kic_rel_se <= tolerance);
    if (!finest && !L.within_tolerance && std::fabs(L.kic_rel_to_finest) <= tolerance)
      unresolved << "; " << L.level << " is within by its mean ("
                 << format_printf("%+.2f", 100 * L.kic_rel_to_finest) << " %) but not resolved: "
                 << (std::isfinite(L.kic_rel_se)
                         ? "2 standard errors = " + format_printf("%.2f", 200 * L.kic_rel_se) + " %"
                         : std::string("one run, no scatter known"));
    if (L.within_tolerance && (s.cheapest < 0 || L.wall_mean < s.levels[s.cheapest].wall_mean))
      s.cheapest = static_cast<int>(i);
  }
  const auto& C = s.levels[s.cheapest];
  std::ostringstream os;
  if (s.levels.size() == 1)
    os << "only one level (" << C.level << "): nothing to compare";
  else if (s.cheapest == s.finest)
    os << "no coarser level is within " << 100 * tolerance << " % of the finest ("
       << C.level << ", K_IC " << format_printf("%.4f", kfine / 1e6) << " MPa m^0.5) with its difference "
       << "widened by 2 standard errors: the study is not converged at the resolutions run"
       << unresolved.str();
  else
    os << "cheapest level within " << 100 * tolerance << " % of the finest ("
       << s.levels[s.finest].level << "): " << C.level << " (mean radius "
       << format_printf("%.3g", C.radius_mean * 1e3) << " mm, K_IC " << format_printf("%.4f", C.kic_mean / 1e6)
       << " MPa m^0.5, " << format_printf("%+.2f", 100 * C.kic_rel_to_finest) << " % +- "
       << format_printf("%.2f", 200 * C.kic_rel_se) << " % (2 SE), " << format_printf("%.0f", C.wall_mean)
       << " s per run against " << format_printf("%.0f", s.levels[s.finest].wall_mean) << " s)"
       << unresolved.str();
  s.note = os.str();
  return s;
}

std::string runs_csv(const std::vector<StudyRun>& runs)
{
  std::ostringstream os;
  os << "level,radius_mean_m,seed,particles,steps,ae_events,peak_force_N,G_J_per_m2,"
        "kic_plane_strain_Pa_sqrt_m,r2_min,r2_mean,wall_s,warnings\n";
  for (const auto& r : runs)
    os << r.level << ',' << format_g(r.radius_mean, 6) << ',' << r.seed << ',' << r.particles << ','
       << r.steps << ',' << r.ae_events << ',' << format_g(r.peak_force, 6) << ',' << format_g(r.G, 6) << ','
       << format_g(r.kic, 6) << ',' << format_g(r.r2_min, 6) << ',' << format_g(r.r2_mean, 6) << ','
       << format_g(r.wall_seconds, 6) << ',' << r.warnings << '\n';
  return os.str();
}

std::string levels_csv(const StudySummary& s)
{
  std::ostringstream os;
  os << "level,radius_mean_m,runs,particles,ae_events,peak_force_mean_N,peak_force_sd_N,"
        "kic_mean_Pa_sqrt_m,kic_sd_Pa_sqrt_m,kic_rel_to_finest,kic_rel_se,within_tolerance,r2_min,"
        "wall_mean_s\n";
  for (const auto& L : s.levels)
    os << L.level << ',' << format_g(L.radius_mean, 6) << ',' << L.runs << ',' << format_g(L.particles, 6) << ','
       << format_g(L.ae_events, 6) << ',' << format_g(L.peak_force_mean, 6) << ',' << format_g(L.peak_force_sd, 6) << ','
       << format_g(L.kic_mean, 6) << ',' << format_g(L.kic_sd, 6) << ',' << format_g(L.kic_rel_to_finest, 6) << ','
       << format_g(L.kic_rel_se, 6) << ',' << (L.within_tolerance ? 1 : 0) << ','
       << format_g(L.r2_min, 6) << ',' << format_g(L.wall_mean, 6) << '\n';
  return os.str();
}

std::string study_svg(const StudySummary& s)
{
  svg::Plot p;
  p.title  = "G-method K_IC against wall time per run (C-8, mean +- sd over seeds)";
  p.xlabel = "wall time per run [s]";
  p.ylabel = "K_IC, plane strain [MPa m^0.5]";
  svg::Series pts{"levels (coarse to fine)", {}, {}, svg::Series::Style::line_points};
  double      lo = 1e300, hi = -1e300;
  for (const auto& L : s.levels)
  {
    pts.x.push_back(L.wall_mean);
    pts.y.push_back(L.kic_mean / 1e6);
    // Error bar: a vertical segment of +- one standard deviation (no legend entry).
    svg::Series bar{"", {L.wall_mean, L.wall_mean},
                    {(L.kic_mean - L.kic_sd) / 1e6, (L.kic_mean + L.kic_sd) / 1e6},
                    svg::Series::Style::line};
    bar.color = "#444444";
    p.series.push_back(bar);
    lo = std::min(lo, (L.kic_mean - L.kic_sd) / 1e6);
    hi = std::max(hi, (L.kic_mean + L.kic_sd) / 1e6);
  }
  p.series.push_back(pts);
  if (s.finest >= 0)
  {
    const double k  = s.levels[s.finest].kic_mean / 1e6;
    double       x0 = 0, x1 = 1;
    for (const auto& L : s.levels)
      x1 = std::max(x1, L.wall_mean);
    for (double f : {1 - s.tolerance, 1 + s.tolerance})
    {
      svg::Series band{f < 1 ? "finest level +- " + format_printf("%.0f", 100 * s.tolerance) + " %" : "",
                       {x0, x1}, {k * f, k * f}, svg::Series::Style::line};
      band.dashed = true;
      band.color  = "#aa3333";
      p.series.push_back(band);
      lo = std::min(lo, k * f);
      hi = std::max(hi, k * f);
    }
    p.xmin = 0;
    p.xmax = 1.05 * x1;
  }
  if (hi > lo)
  {
    p.ymin = lo - 0.1 * (hi - lo);
    p.ymax = hi + 0.1 * (hi - lo);
  }
  return svg::to_svg(p);
}

nlohmann::json to_json(const StudySummary& s)
{
  nlohmann::json j;
  j["tolerance"] = s.tolerance;
  j["note"]      = s.note;
  j["finest"]    = s.finest >= 0 ? s.levels[s.finest].level : "";
  j["cheapest_within_tolerance"] = s.cheapest >= 0 ? s.levels[s.cheapest].level : "";
  auto& a = j["levels"];
  a       = nlohmann::json::array();
  for (const auto& L : s.levels)
    a.push_back({{"level", L.level},
                 {"radius_mean_m", L.radius_mean},
                 {"runs", L.runs},
                 {"particles", L.particles},
                 {"ae_events", L.ae_events},
                 {"peak_force_mean_N", L.peak_force_mean},
                 {"peak_force_sd_N", L.peak_force_sd},
                 {"kic_mean_Pa_sqrt_m", L.kic_mean},
                 {"kic_sd_Pa_sqrt_m", L.kic_sd},
                 {"kic_rel_to_finest", L.kic_rel_to_finest},
                 {"kic_rel_se", std::isfinite(L.kic_rel_se) ? nlohmann::json(L.kic_rel_se)
                                                            : nlohmann::json(nullptr)},
                 {"within_tolerance", L.within_tolerance},
                 {"r2_min", L.r2_min},
                 {"wall_mean_s", L.wall_mean}});
  return j;
}
} // namespace ccnbd::compare
