// The speed-accuracy charts of the report (issue 9): the FEM convergence study (`ccnbd ystar
// --convergence`) and the DEM resolution study (`ccnbd gmethod study`, docs/gmethod-study.md),
// each from the study's own CSV; "not computed: <reason>" when no file is given.
#include "ccnbd/compare/figures.hpp"

#include "figures_util.hpp"
#include "ccnbd/compare/stats.hpp"

#include "ccnbd/compare/gmethod_study.hpp"
#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/svg_plot.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <sstream>

namespace ccnbd::compare
{
using namespace figures_detail;

namespace
{
const char* const fem_how = "ccnbd ystar --convergence, then ccnbd report --fem-convergence FILE";
const char* const dem_how = "ccnbd gmethod study, then ccnbd report --dem-resolution "
                            "OUT/study_runs.csv (or study_levels.csv)";

// Relative error against the finest level versus wall time (a FEM convergence.csv).
Figure speed_accuracy(const std::string& id, const std::string& title, const std::string& path,
                      const std::string& what, const std::string& how)
{
  if (path.empty())
    return not_computed(id, title, "no " + what + " given (" + how + ")");
  const auto t  = read_csv_table(path);
  const int  wc = t.find_column({"wall_s", "wall_mean_s"});
  if (wc < 0)
    throw InputError(path + ": no column wall_s or wall_mean_s");
  const auto          w  = t.values(t.columns[wc]);
  const int           ec = t.find_column({"error_vs_finest", "relative_error", "kic_rel_to_finest"});
  std::vector<double> err;
  if (ec >= 0)
    err = t.values(t.columns[ec]);
  else
  {
    const int kc = t.find_column({"kic_Pa_sqrt_m", "kic_mean_Pa_sqrt_m"});
    if (kc < 0)
      throw InputError(path + ": no column error_vs_finest, relative_error, kic_rel_to_finest, "
                              "kic_Pa_sqrt_m or kic_mean_Pa_sqrt_m");
    const auto k = t.values(t.columns[kc]);
    for (double v : k)
      err.push_back(v / k.back() - 1.0);
  }
  std::ostringstream csv;
  csv << "wall_s,relative_error\n";
  std::vector<double> pct;
  for (std::size_t i = 0; i < w.size(); ++i)
  {
    pct.push_back(100.0 * std::abs(err[i]));
    csv << g9(w[i]) << "," << g9(err[i]) << "\n";
  }
  svg::Plot p;
  p.title  = title;
  p.xlabel = "wall time [s]";
  p.ylabel = "|error| against the finest [%]";
  p.ymin   = 0;
  p.width  = 900;
  p.series.push_back(series("FEM levels", w, pct, 1.0, 1.0, svg::Series::Style::line_points));
  return drawn_figure(id,
                      title,
                      svg::to_svg(p),
                      csv.str(),
                      "Relative error against the finest resolution versus wall time, " + what +
                          ". From " + path + ".");
}

// The levels of a DEM resolution study from the study's study_runs.csv (one row per run,
// aggregated by compare::summarize_study, the study's own rule) or study_levels.csv (one row per
// level, as written). InputError naming the file when it is neither.
StudySummary study_levels_of(const std::string& path)
{
  const auto t = read_csv_table(path);
  if (t.rows.empty())
    throw InputError(path + ": no rows (a DEM resolution study needs at least one level)");
  const bool runs_table   = t.find_column({"kic_plane_strain_Pa_sqrt_m"}) >= 0,
             levels_table = t.find_column({"kic_mean_Pa_sqrt_m"}) >= 0 &&
                            t.find_column({"wall_mean_s"}) >= 0;
  if (t.find_column({"level"}) < 0 || !(runs_table || levels_table))
    throw InputError(path + ": not a `ccnbd gmethod study` table: needs the columns of "
                            "study_runs.csv (level, radius_mean_m, seed, "
                            "kic_plane_strain_Pa_sqrt_m, wall_s) or of study_levels.csv (level, "
                            "kic_mean_Pa_sqrt_m, wall_mean_s; optional kic_sd_Pa_sqrt_m, runs, "
                            "radius_mean_m)");
  const auto lc = t.column("level");
  if (runs_table) // study_runs.csv
  {
    const auto             kc = t.column("kic_plane_strain_Pa_sqrt_m"), rc = t.column("radius_mean_m"),
               wc = t.column("wall_s"), sc = t.column("seed");
    std::vector<StudyRun> runs;
    for (std::size_t i = 0; i < t.rows.size(); ++i)
    {
      StudyRun r;
      r.level        = t.text[i][lc];
      r.radius_mean  = t.at(i, rc);
      r.seed         = static_cast<long>(t.at(i, sc));
      r.kic          = t.at(i, kc);
      r.wall_seconds = t.at(i, wc);
      runs.push_back(r);
    }
    try
    {
      return summarize_study(runs);
    }
    catch (const InputError& e)
    {
      throw InputError(path + ": " + e.what());
    }
  }
  const int    sd = t.find_column({"kic_sd_Pa_sqrt_m"}), rn = t.find_column({"runs"}),
               rr = t.find_column({"radius_mean_m"});
  StudySummary s;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
  {
    StudyLevel L;
    L.level       = t.text[i][lc];
    L.kic_mean    = t.at(i, t.column("kic_mean_Pa_sqrt_m"));
    L.wall_mean   = t.at(i, t.column("wall_mean_s"));
    L.kic_sd      = sd >= 0 ? t.at(i, sd) : 0.0;
    L.runs        = rn >= 0 ? static_cast<int>(t.at(i, rn)) : 1;
    L.radius_mean = rr >= 0 ? t.at(i, rr) : nan_v;
    if (!(L.kic_mean > 0) || !(L.wall_mean >= 0) || !(L.kic_sd >= 0))
      throw InputError(path + ":" + std::to_string(t.lines[i]) + ": level '" + L.level +
                       "': kic_mean_Pa_sqrt_m = " + g9(L.kic_mean) + ", kic_sd_Pa_sqrt_m = " +
                       g9(L.kic_sd) + ", wall_mean_s = " + g9(L.wall_mean) +
                       " (need K_IC > 0, sd >= 0, wall time >= 0)");
    s.levels.push_back(L);
  }
  // The finest: the smallest radius where given, else the last row (the study writes coarse
  // to fine).
  s.finest = static_cast<int>(s.levels.size()) - 1;
  if (rr >= 0)
    for (std::size_t i = 0; i < s.levels.size(); ++i)
      if (s.levels[i].radius_mean < s.levels[s.finest].radius_mean)
        s.finest = static_cast<int>(i);
  for (auto& L : s.levels)
    L.kic_rel_to_finest = L.kic_mean / s.levels[s.finest].kic_mean - 1;
  return s;
}
} // namespace

Figure fem_convergence_figure(const std::string& csv_path)
{
  return speed_accuracy("fem_convergence", "Speed and accuracy of the FEM Y*_min", csv_path,
                        "FEM convergence study", fem_how);
}

std::string dem_resolution_statement(const std::string& path, double r2_floor,
                                     bool with_convergence)
{
  if (path.empty())
    return "";
  const auto         s = study_levels_of(path);
  std::ostringstream os;
  const auto&        F = s.levels[s.finest];
  // the convergence rule of the study
  if (!with_convergence)
    ;
  else if (s.cheapest >= 0 && s.cheapest != s.finest)
    os << "The cheapest level within " << format_fixed(100 * s.tolerance, 0) << " % of the finest at 2 "
       << "standard errors is " << s.levels[s.cheapest].level << ": the DEM K_IC converges. ";
  else
    os << "No coarser level is within " << format_fixed(100 * s.tolerance, 0) << " % of the finest ("
       << F.level << ", " << F.runs << " run" << (F.runs == 1 ? "" : "s") << ", "
       << format_fixed(1e3 * F.radius_mean, 2) << " mm) at 2 standard errors"
       << (F.runs < 2 ? " (with one run there, no standard error is known)" : "")
       << ": convergence is not shown. ";
  // the exponent over the runs of the levels where the G-method holds
  const auto t = read_csv_table(path);
  if (t.find_column({"kic_plane_strain_Pa_sqrt_m"}) < 0 || t.find_column({"r2_min"}) < 0)
    return os.str();
  const auto lc = t.column("level"), kc = t.column("kic_plane_strain_Pa_sqrt_m"),
             rc = t.column("radius_mean_m"), qc = t.column("r2_min");
  std::map<std::string, double> worst;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
  {
    const auto it = worst.find(t.text[i][lc]);
    worst[t.text[i][lc]] = it == worst.end() ? t.at(i, qc) : std::min(it->second, t.at(i, qc));
  }
  std::vector<double> x, y;
  std::string         left_out;
  for (const auto& [lv, q] : worst)
    if (q < r2_floor)
      left_out += (left_out.empty() ? "" : ", ") + lv;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (worst[t.text[i][lc]] >= r2_floor && t.at(i, kc) > 0 && t.at(i, rc) > 0)
      x.push_back(std::log(t.at(i, rc))), y.push_back(std::log(t.at(i, kc)));
  const std::size_t n = x.size();
  if (n < 3)
    return os.str();
  const auto   fit = linear_fit(x, y);
  double       mx = 0, sxx = 0;
  for (double v : x)
    mx += v / n;
  for (double v : x)
    sxx += (v - mx) * (v - mx);
  if (!(sxx > 0))
    return os.str();
  const double se = std::sqrt(fit.variance / sxx);
  const double hw = student_t_quantile(0.975, double(n) - 2) * se;
  const bool   resolved = std::abs(fit.slope) > hw;
  os << "K_IC against the particle radius, least squares over " << n << " runs"
     << (left_out.empty() ? "" : " (left out, a regression group with R^2 < " + format_fixed(r2_floor, 2) +
                                     ": " + left_out + ")")
     << ": K_IC ~ r^" << format_fixed(fit.slope, 2) << " +- " << format_fixed(hw, 2) << " (95 %), "
     << (resolved ? "a resolved dependence on the particle size: the DEM K_IC is a property of "
                    "the model's resolution as much as of the material"
                  : "no resolved dependence on the particle size: within the seeds' scatter the "
                    "DEM K_IC is a property of the material the study used, not of the particle size")
     << ".";
  return os.str();
}

// Issue 6, "speed and accuracy side by side": K_IC of each level (mean +- SD over its seeds)
// against its mean wall time per run, with the finest level's band (its mean +- SD; +- the
// study's tolerance when it has one run).
Figure dem_resolution_figure(const std::string&                                  csv_path,
                             const std::vector<std::pair<double, std::string>>& reference_lines)
{
  const std::string id = "dem_resolution", title = "Speed and accuracy of the DEM K_IC";
  if (csv_path.empty())
    return not_computed(id, title, std::string("no DEM resolution study given (") + dem_how + ")");
  const auto  s = study_levels_of(csv_path);
  const auto& F = s.levels[s.finest];
  // each level's 95 % interval of the mean over its seeds (t, n - 1 dof); none for one run
  const auto half95 = [](const auto& L)
  {
    return L.runs >= 2 && L.kic_sd > 0
             ? student_t_quantile(0.975, L.runs - 1.0) * L.kic_sd / std::sqrt(double(L.runs))
             : 0.0;
  };
  svg::Plot   p;
  p.title  = "G-method K_IC against wall time per run, by DEM resolution level (log axes)";
  p.xlabel = "wall time per run [s]";
  p.ylabel = "K_IC, plane strain [MPa m^0.5]";
  p.width  = 900;
  p.log_x = p.log_y = true;
  std::ostringstream csv;
  csv << "level,radius_mean_m,runs,wall_mean_s,kic_mean_Pa_sqrt_m,kic_sd_Pa_sqrt_m,"
         "kic_half_width95_Pa_sqrt_m,kic_rel_to_finest\n";
  svg::Series pts{"levels: mean, 95 %", {}, {}, svg::Series::Style::line_points};
  pts.color   = "#1f77b4";
  double xmax = 0, xmin = 1e300;
  for (const auto& L : s.levels)
  {
    const double hw = half95(L);
    csv << L.level << "," << g9(L.radius_mean) << "," << L.runs << "," << g9(L.wall_mean) << ","
        << g9(L.kic_mean) << "," << g9(L.kic_sd) << "," << g9(hw) << ","
        << g9(L.kic_rel_to_finest) << "\n";
    pts.x.push_back(L.wall_mean), pts.y.push_back(L.kic_mean / 1e6);
    xmax = std::max(xmax, L.wall_mean);
    xmin = std::min(xmin, L.wall_mean);
    if (hw > 0)
    {
      svg::Series bar{"", {L.wall_mean, L.wall_mean},
                      {(L.kic_mean - hw) / 1e6, (L.kic_mean + hw) / 1e6},
                      svg::Series::Style::line};
      bar.color = "#444444";
      p.series.push_back(bar);
    }
  }
  p.series.push_back(pts);
  const double      fhw     = half95(F);
  const bool        iv_band = fhw > 0;
  const double      half    = iv_band ? fhw : s.tolerance * F.kic_mean;
  const std::string band_label =
      "finest level " + F.level + ": " + format_fixed(F.kic_mean / 1e6, 3) + " +- " + format_fixed(half / 1e6, 3) +
      (iv_band ? " (95 %)" : " (" + format_fixed(100 * s.tolerance, 0) + " %; one run, no interval)");
  p.xmin = xmin / 1.3;
  p.xmax = xmax * 1.3;
  for (double sign : {-1.0, 1.0})
  {
    svg::Series b{sign < 0 ? (iv_band ? "finest, +- 95 %" : "finest, +- " + format_fixed(100 * s.tolerance, 0) + " %")
                           : "", {*p.xmin, *p.xmax},
                  {(F.kic_mean + sign * half) / 1e6, (F.kic_mean + sign * half) / 1e6},
                  svg::Series::Style::line};
    b.dashed = true;
    b.color  = "#aa3333";
    p.series.push_back(b);
  }
  // The same levels against the particle radius, with the reference values.
  svg::Plot q;
  q.title  = "G-method K_IC against the mean particle radius (log axes)";
  q.xlabel = "mean particle radius [mm]";
  q.ylabel = p.ylabel;
  q.width  = p.width;
  q.log_x = q.log_y = true;
  svg::Series rp{"levels: mean, 95 %", {}, {}, svg::Series::Style::line_points};
  rp.color    = pts.color;
  double rmax = 0, rmin = 1e300;
  for (const auto& L : s.levels)
  {
    const double hw = half95(L);
    rp.x.push_back(1e3 * L.radius_mean), rp.y.push_back(L.kic_mean / 1e6);
    rmax = std::max(rmax, 1e3 * L.radius_mean);
    rmin = std::min(rmin, 1e3 * L.radius_mean);
    if (hw > 0)
    {
      svg::Series bar{"", {1e3 * L.radius_mean, 1e3 * L.radius_mean},
                      {(L.kic_mean - hw) / 1e6, (L.kic_mean + hw) / 1e6},
                      svg::Series::Style::line};
      bar.color = "#444444";
      q.series.push_back(bar);
    }
  }
  q.series.push_back(rp);
  q.xmin = rmin / 1.3;
  q.xmax = rmax * 1.3;
  for (std::size_t k = 0; k < reference_lines.size(); ++k)
  {
    svg::Series l{reference_lines[k].second + " " + format_fixed(reference_lines[k].first / 1e6, 3),
                  {*q.xmin, *q.xmax},
                  {reference_lines[k].first / 1e6, reference_lines[k].first / 1e6},
                  svg::Series::Style::line};
    l.dashed = true;
    l.color  = k == 0 ? "#000000" : "#888888";
    q.series.push_back(l);
  }
  return drawn_figure(
      id,
      title,
      stack_svgs({svg::to_svg(p), svg::to_svg(q)}),
      csv.str(),
      "K_IC of the G-method (plane strain) at each resolution level of the DEM study, mean and "
      "its 95 % interval over the level's seeds (t, n - 1 degrees of freedom; no bar for a "
      "level of one run), against the mean wall time per run (DEM run plus G-method), log "
      "axes; dashed: the band of the finest level (" +
          band_label + "); below, the same levels against the mean particle radius" +
          (reference_lines.empty() ? std::string() : ", dashed: the reference values") + ". " +
          (s.note.empty() ? std::string() : "Study: " + s.note + ". ") +
          dem_resolution_statement(csv_path, 0.5, false) + " " +
          "From " + csv_path + ".");
}
} // namespace ccnbd::compare
