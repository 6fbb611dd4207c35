// The figures of the comparison report (issue 9), drawn from the files the runs left behind
// (MethodResult::artifacts), each with the CSV behind it. A figure whose data is missing is
// returned "not computed" with the reason, never drawn from made-up numbers. docs/report.md.
#pragma once

#include "ccnbd/compare/report.hpp"

#include <string>
#include <vector>

namespace ccnbd::compare
{
struct FigureInputs
{
  /// `ccnbd ystar --convergence` output (level, wall_s, error_vs_finest, max_dofs, ...).
  std::string fem_convergence_csv;
  /// A DEM resolution study of `ccnbd gmethod study`: its study_runs.csv or study_levels.csv.
  std::string dem_resolution_csv;
};

/// Fig. 8's value axis [MPa m^0.5]: the unflagged K_IC cells, the paper's values and the SCB line
/// set the scale; a bar above `outlier_above` (1.5 times that) is drawn clipped at `top` with a
/// marker and its value written, so that one flagged outlier cannot squeeze the other bars.
struct KicAxis
{
  double top           = 0; ///< the axis' upper limit
  double outlier_above = 0; ///< bars above this are clipped
};
KicAxis kic_axis(const Report& r);
/// Fig. 8: K_IC by specimen and method, mean +- SD per method, the paper's values grey, the SCB
/// line dashed, on the axis of kic_axis (CSV: flagged and clipped_at_axis_top per bar).
Figure kic_by_method_figure(const Report& r);

/// Every figure after Fig. 8, in report order: force-displacement, and per specimen with a DEM
/// run Figs. 4, 6, 7, then Fig. 9 per specimen, K along the fronts, the speed-accuracy charts.
std::vector<Figure> report_figures(const Report& r, const FigureInputs& in);

/// DEM force against platen displacement for every specimen, the test's P_max as a dashed line.
Figure force_displacement_figure(const Report& r);
/// Fig. 4: energy partitions (Eqs. 4-8), AE rate (events per displacement increment) and force.
Figure energy_partition_figure(const Specimen& s, const MethodResult& dem);
/// Fig. 6: fracture outlines at the six stages on the crack plane (gmethod fronts.csv).
Figure fracture_outline_figure(const Specimen& s, const MethodResult& dem);
/// Fig. 7: accumulated fracture energy against fracture area with the regression line.
Figure energy_area_figure(const Specimen& s, const MethodResult& dem);
/// Fig. 9: critical fronts on the crack plane: STCA at alpha_m (fem_stca), DEM at peak
/// (g_method), iso-K (fem_isok); each from its method's critical_front_csv (STCA: the straight
/// front a_m = alpha_m R across the ligament), "not computed" in the legend when absent.
Figure critical_fronts_figure(const Specimen& s, const std::map<std::string, MethodResult>& res);
/// K along the front at P_max for every specimen and method with a front_K_csv artifact.
Figure front_K_figure(const Report& r);
/// Speed-accuracy of the FEM (error of Y*_min against the finest level versus wall time).
Figure fem_convergence_figure(const std::string& csv_path);
/// Speed-accuracy of the DEM resolution study (`ccnbd gmethod study`'s study_runs.csv, levels by
/// summarize_study, or its study_levels.csv): K_IC mean +- SD per level against the mean wall
/// time per run, the finest level's band; "not computed" for "", InputError naming the file for
/// a file that is not such a table. A second panel draws K_IC against the mean particle radius
/// with `reference_lines` (K_IC [Pa m^0.5], label: the SCB reference, the paper's G-method value).
Figure dem_resolution_figure(const std::string&                                  csv_path,
                             const std::vector<std::pair<double, std::string>>& reference_lines = {});

/// The answer of a DEM resolution study (issue 26, item 4), in words: whether the cheapest level
/// lies within the study's tolerance of the finest at 2 standard errors (summarize_study), and
/// the least-squares exponent of K_IC against the particle radius over the runs of the levels
/// whose every regression group has R^2 >= r2_floor (a run table; its 95 % interval by t with
/// n - 2 degrees of freedom). "" for no file; InputError as dem_resolution_figure.
std::string dem_resolution_statement(const std::string& csv_path, double r2_floor = 0.5,
                                     bool with_convergence = true);

/// A polyline on the crack plane (x_m, z_m columns), e.g. a critical front.
struct Polyline
{
  std::vector<double> x, z; ///< [m]
};
Polyline read_front_polyline(const std::string& path);

/// Prefixes every id="..." and its url(#...) / href="#..." references, so that several SVGs can
/// live in one HTML page (each chart names its clip path "c").
std::string uniquify_svg_ids(const std::string& svg, const std::string& prefix);
/// Stacks complete SVG documents vertically into one (panels sharing an x axis).
std::string stack_svgs(const std::vector<std::string>& panels);
} // namespace ccnbd::compare
