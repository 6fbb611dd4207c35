// Small, dependency-free SVG charts for people: line/point plots with axes, ticks, labels and a
// legend, and grouped bar charts with error bars. Self-contained files that browsers show and
// that embed in the HTML report.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ccnbd::svg
{
struct Series
{
  enum class Style
  {
    line,
    points,
    line_points
  };
  std::string         label;
  std::vector<double> x, y;
  Style               style  = Style::line;
  std::string         color;        ///< empty: from the palette
  bool                dashed = false;
};

struct Plot
{
  std::string           title, xlabel, ylabel;
  std::vector<Series>   series;
  std::optional<double> xmin, xmax, ymin, ymax;
  bool                  equal_aspect = false; ///< same scale on both axes (shapes, fronts)
  /// logarithmic axes: ticks at 1, 2, 5 times the powers of ten; points <= 0 are left out
  bool                  log_x = false, log_y = false;
  int                   width = 720, height = 480;
};

struct BarGroup
{
  std::string         label;  ///< legend entry (a method)
  std::vector<double> values; ///< one per category
  std::vector<double> errors; ///< +- error bar per category (empty: none)
  std::string         color;
};

struct BarChart
{
  std::string              title, ylabel;
  std::vector<std::string> categories; ///< x-axis labels (specimens)
  std::vector<BarGroup>    groups;
  std::vector<std::pair<double, std::string>> reference_lines; ///< horizontal lines with labels
  int                      width = 1000, height = 480;
};

std::string to_svg(const Plot& p);
/// The k-th colour of the default palette (series without a colour get palette_color(index)).
std::string palette_color(std::size_t k);
std::string to_svg(const BarChart& c);

/// "Nice" tick positions covering [lo, hi] (steps of 1, 2 or 5 times a power of ten).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
} // namespace ccnbd::svg
