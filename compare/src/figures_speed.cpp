// The speed-accuracy charts of the report (issue 9): the FEM convergence study (`ccnbd ystar
// --convergence`) and the DEM resolution study (`ccnbd gmethod study`, docs/gmethod-study.md),
// each from the study's own CSV; "not computed: <reason>" when no file is given.
#include "ccnbd/compare/figures.hpp"

#include "figures_util.hpp"

#include "ccnbd/compare/gmethod_study.hpp"
#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/svg_plot.hpp"

#include <algorithm>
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
  svg::Plot   p;
  p.title  = "G-method K_IC against wall time per run, by DEM resolution level";
  p.xlabel = "wall time per run [s]";
  p.ylabel = "K_IC, plane strain [MPa m^0.5]";
  p.width  = 900;
  p.xmin   = 0;
  std::ostringstream csv;
  csv << "level,radius_mean_m,runs,wall_mean_s,kic_mean_Pa_sqrt_m,kic_sd_Pa_sqrt_m,"
         "kic_rel_to_finest\n";
  svg::Series pts{"levels, mean +- SD", {}, {}, svg::Series::Style::line_points};
  pts.color   = "#1f77b4";
  double xmax = 0;
  for (const auto& L : s.levels)
  {
    csv << L.level << "," << g9(L.radius_mean) << "," << L.runs << "," << g9(L.wall_mean) << ","
        << g9(L.kic_mean) << "," << g9(L.kic_sd) << "," << g9(L.kic_rel_to_finest) << "\n";
    pts.x.push_back(L.wall_mean), pts.y.push_back(L.kic_mean / 1e6);
    xmax = std::max(xmax, L.wall_mean);
    if (L.kic_sd > 0)
    {
      svg::Series bar{"", {L.wall_mean, L.wall_mean},
                      {(L.kic_mean - L.kic_sd) / 1e6, (L.kic_mean + L.kic_sd) / 1e6},
                      svg::Series::Style::line};
      bar.color = "#444444";
      p.series.push_back(bar);
    }
  }
  p.series.push_back(pts);
  const bool   sd_band = F.kic_sd > 0;
  const double half    = sd_band ? F.kic_sd : s.tolerance * F.kic_mean;
  const std::string band_label =
      "finest level " + F.level + ": " + fmt(F.kic_mean / 1e6, 3) + " +- " + fmt(half / 1e6, 3) +
      (sd_band ? " (SD)" : " (" + fmt(100 * s.tolerance, 0) + " %; one run, no SD)");
  for (double sign : {-1.0, 1.0})
  {
    svg::Series b{sign < 0 ? (sd_band ? "finest, +- SD" : "finest, +- " + fmt(100 * s.tolerance, 0) + " %")
                           : "", {0, 1.05 * std::max(xmax, 1e-9)},
                  {(F.kic_mean + sign * half) / 1e6, (F.kic_mean + sign * half) / 1e6},
                  svg::Series::Style::line};
    b.dashed = true;
    b.color  = "#aa3333";
    p.series.push_back(b);
  }
  p.xmax = 1.05 * std::max(xmax, 1e-9);
  // The same levels against the particle radius, with the reference values.
  svg::Plot q;
  q.title  = "G-method K_IC against the mean particle radius";
  q.xlabel = "mean particle radius [mm]";
  q.ylabel = p.ylabel;
  q.width  = p.width;
  q.xmin   = 0;
  svg::Series rp{"levels, mean +- SD", {}, {}, svg::Series::Style::line_points};
  rp.color    = pts.color;
  double rmax = 0;
  for (const auto& L : s.levels)
  {
    rp.x.push_back(1e3 * L.radius_mean), rp.y.push_back(L.kic_mean / 1e6);
    rmax = std::max(rmax, 1e3 * L.radius_mean);
    if (L.kic_sd > 0)
    {
      svg::Series bar{"", {1e3 * L.radius_mean, 1e3 * L.radius_mean},
                      {(L.kic_mean - L.kic_sd) / 1e6, (L.kic_mean + L.kic_sd) / 1e6},
                      svg::Series::Style::line};
      bar.color = "#444444";
      q.series.push_back(bar);
    }
  }
  q.series.push_back(rp);
  q.xmax = 1.05 * std::max(rmax, 1e-9);
  for (std::size_t k = 0; k < reference_lines.size(); ++k)
  {
    svg::Series l{reference_lines[k].second + " " + fmt(reference_lines[k].first / 1e6, 3),
                  {0, *q.xmax},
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
      "K_IC of the G-method (plane strain) at each resolution level of the DEM study, mean +- "
      "standard deviation over its seeds, against the mean wall time per run (DEM run plus "
      "G-method); dashed: the band of the finest level (" +
          band_label + "); below, the same levels against the mean particle radius" +
          (reference_lines.empty() ? std::string() : ", dashed: the reference values") + ". " +
          (s.note.empty() ? std::string() : "Study: " + s.note + ". ") +
          "From " + csv_path + ".");
}
} // namespace ccnbd::compare
