#include "ccnbd/core/svg_plot.hpp"

#include "ccnbd/core/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace ccnbd::svg
{
namespace
{
const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                         "#8c564b", "#e377c2", "#7f7f7f", "#17becf", "#bcbd22"};

std::string esc(const std::string& s)
{
  std::string o;
  for (char c : s)
    switch (c)
    {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  return o;
}

std::string tick_label(double v, double step)
{
  char b[32];
  if (v != 0 && (std::abs(v) >= 1e5 || std::abs(v) < 1e-3))
    std::snprintf(b, sizeof b, "%.3g", v);
  else
  {
    const int digits = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(b, sizeof b, "%.*f", digits, v);
  }
  return b;
}

struct Frame
{
  double x0, y0, w, h;               // plot area in pixels
  double xmin, xmax, ymin, ymax;     // data range
  bool   lx = false, ly = false;     // logarithmic axes
  static double T(double v, bool log) { return log ? std::log10(v) : v; }
  double px(double x) const
  {
    return x0 + (T(x, lx) - T(xmin, lx)) / (T(xmax, lx) - T(xmin, lx)) * w;
  }
  double py(double y) const
  {
    return y0 + h - (T(y, ly) - T(ymin, ly)) / (T(ymax, ly) - T(ymin, ly)) * h;
  }
  /// a point drawable on these axes (finite, and > 0 on a log axis)
  bool ok(double x, double y) const
  {
    return std::isfinite(x) && std::isfinite(y) && (!lx || x > 0) && (!ly || y > 0);
  }
};

// Ticks of a log axis: 1, 2, 5 x 10^k inside [lo, hi] (all of 1..9 x 10^k when that gives < 3).
std::vector<double> log_ticks(double lo, double hi)
{
  std::vector<double> t;
  for (const auto& mult : {std::vector<int>{1, 2, 5}, std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9}})
  {
    t.clear();
    for (int k = int(std::floor(std::log10(lo))); k <= int(std::ceil(std::log10(hi))); ++k)
      for (int m : mult)
      {
        const double v = m * std::pow(10.0, k);
        if (v >= lo * (1 - 1e-12) && v <= hi * (1 + 1e-12))
          t.push_back(v);
      }
    if (t.size() >= 3)
      break;
  }
  return t;
}

void header(std::ostringstream& os, int W, int H, const std::string& title)
{
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" viewBox=\"0 0 " << W << " " << H
     << "\" font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" "
        "fill=\"white\"/>\n";
  os << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" "
        "font-weight=\"bold\">"
     << esc(title) << "</text>\n";
}

void axes(std::ostringstream& os, const Frame& f, const std::string& xl, const std::string& yl,
          bool xticks)
{
  os << "<rect x=\"" << format_fixed(f.x0, 2) << "\" y=\"" << format_fixed(f.y0, 2) << "\" width=\"" << format_fixed(f.w, 2)
     << "\" height=\"" << format_fixed(f.h, 2) << "\" fill=\"none\" stroke=\"black\"/>\n";
  const auto yt = f.ly ? log_ticks(f.ymin, f.ymax) : nice_ticks(f.ymin, f.ymax);
  for (double t : yt)
  {
    if (t < f.ymin - 1e-12 * std::abs(f.ymax - f.ymin) || t > f.ymax + 1e-12 * std::abs(f.ymax))
      continue;
    os << "<line x1=\"" << format_fixed(f.x0, 2) << "\" x2=\"" << format_fixed(f.x0 + f.w, 2) << "\" y1=\"" << format_fixed(f.py(t), 2)
       << "\" y2=\"" << format_fixed(f.py(t), 2) << "\" stroke=\"#e0e0e0\"/>\n";
    os << "<text x=\"" << format_fixed(f.x0 - 6, 2) << "\" y=\"" << format_fixed(f.py(t) + 4, 2)
       << "\" text-anchor=\"end\">" << tick_label(t, f.ly ? t : yt.size() > 1 ? yt[1] - yt[0] : 1)
       << "</text>\n";
  }
  if (xticks)
  {
    const auto xt = f.lx ? log_ticks(f.xmin, f.xmax) : nice_ticks(f.xmin, f.xmax);
    for (double t : xt)
    {
      if (t < f.xmin - 1e-12 * std::abs(f.xmax - f.xmin) || t > f.xmax + 1e-12 * std::abs(f.xmax))
        continue;
      os << "<line y1=\"" << format_fixed(f.y0, 2) << "\" y2=\"" << format_fixed(f.y0 + f.h, 2) << "\" x1=\"" << format_fixed(f.px(t), 2)
         << "\" x2=\"" << format_fixed(f.px(t), 2) << "\" stroke=\"#e0e0e0\"/>\n";
      os << "<text x=\"" << format_fixed(f.px(t), 2) << "\" y=\"" << format_fixed(f.y0 + f.h + 18, 2)
         << "\" text-anchor=\"middle\">" << tick_label(t, f.lx ? t : xt.size() > 1 ? xt[1] - xt[0] : 1)
         << "</text>\n";
    }
  }
  os << "<text x=\"" << format_fixed(f.x0 + f.w / 2, 2) << "\" y=\"" << format_fixed(f.y0 + f.h + 40, 2)
     << "\" text-anchor=\"middle\">" << esc(xl) << "</text>\n";
  os << "<text transform=\"translate(" << format_fixed(f.x0 - 58, 2) << "," << format_fixed(f.y0 + f.h / 2, 2)
     << ") rotate(-90)\" text-anchor=\"middle\">" << esc(yl) << "</text>\n";
}

void legend(std::ostringstream& os, const Frame& f, const std::vector<std::string>& labels,
            const std::vector<std::string>& colors, const std::vector<bool>& dashed)
{
  double y = f.y0 + 16;
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    if (labels[i].empty())
      continue;
    const double x = f.x0 + f.w + 12;
    os << "<line x1=\"" << format_fixed(x, 2) << "\" x2=\"" << format_fixed(x + 22, 2) << "\" y1=\"" << format_fixed(y - 4, 2)
       << "\" y2=\"" << format_fixed(y - 4, 2) << "\" stroke=\"" << colors[i] << "\" stroke-width=\"3\""
       << (dashed[i] ? " stroke-dasharray=\"6,4\"" : "") << "/>\n";
    os << "<text x=\"" << format_fixed(x + 28, 2) << "\" y=\"" << format_fixed(y, 2) << "\">" << esc(labels[i])
       << "</text>\n";
    y += 20;
  }
}

void widen(double& lo, double& hi)
{
  if (!(hi > lo))
  {
    const double d = lo == 0 ? 1.0 : 0.05 * std::abs(lo);
    lo -= d;
    hi += d;
  }
}
} // namespace

std::string palette_color(std::size_t k) { return palette[k % 10]; }

std::vector<double> nice_ticks(double lo, double hi, int target)
{
  widen(lo, hi);
  const double raw  = (hi - lo) / std::max(1, target);
  const double mag  = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / mag;
  const double step = (norm < 1.5 ? 1 : norm < 3.5 ? 2 : norm < 7.5 ? 5 : 10) * mag;
  std::vector<double> t;
  for (long k = static_cast<long>(std::ceil(lo / step - 1e-9)); k * step <= hi + 1e-9 * step; ++k)
    t.push_back(k * step);
  return t;
}

std::string to_svg(const Plot& p)
{
  std::ostringstream os;
  header(os, p.width, p.height, p.title);
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& s : p.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
    {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (p.log_x && !(s.x[i] > 0)) ||
          (p.log_y && !(s.y[i] > 0)))
        continue;
      xmin = std::min(xmin, s.x[i]);
      xmax = std::max(xmax, s.x[i]);
      ymin = std::min(ymin, s.y[i]);
      ymax = std::max(ymax, s.y[i]);
    }
  if (!std::isfinite(xmin))
    xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  const double padx = 0.03 * (xmax - xmin), pady = 0.05 * (ymax - ymin);
  Frame f{80, 40, p.width - 80.0 - 190.0, p.height - 40.0 - 60.0, p.xmin.value_or(xmin - padx),
          p.xmax.value_or(xmax + padx), p.ymin.value_or(ymin - pady), p.ymax.value_or(ymax + pady)};
  f.lx = p.log_x;
  f.ly = p.log_y;
  // a log axis pads by a factor and needs a positive range
  const auto log_range = [](double& lo, double& hi, double dmin, double dmax,
                            const std::optional<double>& given_lo, const std::optional<double>& given_hi)
  {
    lo = given_lo && *given_lo > 0 ? *given_lo : dmin / 1.15;
    hi = given_hi && *given_hi > 0 ? *given_hi : dmax * 1.15;
    if (!(lo > 0))
      lo = 1;
    if (!(hi > lo))
      hi = 10 * lo;
  };
  if (f.lx)
    log_range(f.xmin, f.xmax, xmin, xmax, p.xmin, p.xmax);
  else
    widen(f.xmin, f.xmax);
  if (f.ly)
    log_range(f.ymin, f.ymax, ymin, ymax, p.ymin, p.ymax);
  else
    widen(f.ymin, f.ymax);
  if (p.equal_aspect)
  {
    // Shrink the frame so that one data unit has the same length on both axes.
    const double sx = f.w / (f.xmax - f.xmin), sy = f.h / (f.ymax - f.ymin), s = std::min(sx, sy);
    f.w = s * (f.xmax - f.xmin);
    f.h = s * (f.ymax - f.ymin);
  }
  axes(os, f, p.xlabel, p.ylabel, true);
  std::vector<std::string> labels, colors;
  std::vector<bool>        dashed;
  os << "<clipPath id=\"c\"><rect x=\"" << format_fixed(f.x0, 2) << "\" y=\"" << format_fixed(f.y0, 2) << "\" width=\""
     << format_fixed(f.w, 2) << "\" height=\"" << format_fixed(f.h, 2) << "\"/></clipPath>\n<g clip-path=\"url(#c)\">\n";
  for (std::size_t k = 0; k < p.series.size(); ++k)
  {
    const auto&       s     = p.series[k];
    const std::string color = s.color.empty() ? palette[k % 10] : s.color;
    if (s.style != Series::Style::points)
    {
      os << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\""
         << (s.dashed ? " stroke-dasharray=\"6,4\"" : "") << " points=\"";
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (f.ok(s.x[i], s.y[i]))
          os << format_fixed(f.px(s.x[i]), 2) << "," << format_fixed(f.py(s.y[i]), 2) << " ";
      os << "\"/>\n";
    }
    if (s.style != Series::Style::line)
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
        if (f.ok(s.x[i], s.y[i]))
          os << "<circle cx=\"" << format_fixed(f.px(s.x[i]), 2) << "\" cy=\"" << format_fixed(f.py(s.y[i]), 2)
             << "\" r=\"2.5\" fill=\"" << color << "\"/>\n";
    labels.push_back(s.label);
    colors.push_back(color);
    dashed.push_back(s.dashed);
  }
  os << "</g>\n";
  legend(os, f, labels, colors, dashed);
  os << "</svg>\n";
  return os.str();
}

std::string to_svg(const BarChart& c)
{
  std::ostringstream os;
  header(os, c.width, c.height, c.title);
  double ymax = 0;
  for (const auto& g : c.groups)
    for (std::size_t i = 0; i < g.values.size(); ++i)
      if (std::isfinite(g.values[i]))
        ymax = std::max(ymax, g.values[i] + (i < g.errors.size() ? g.errors[i] : 0.0));
  for (const auto& r : c.reference_lines)
    ymax = std::max(ymax, r.first);
  Frame f{80, 40, c.width - 80.0 - 290.0, c.height - 40.0 - 60.0, 0, 1, 0, 1.1 * ymax};
  widen(f.ymin, f.ymax);
  axes(os, f, "", c.ylabel, false);
  const std::size_t nc = c.categories.size(), ng = std::max<std::size_t>(1, c.groups.size());
  const double      slot = f.w / std::max<std::size_t>(1, nc), bw = 0.8 * slot / ng;
  std::vector<std::string> labels, colors;
  for (std::size_t k = 0; k < c.groups.size(); ++k)
  {
    const auto&       g     = c.groups[k];
    const std::string color = g.color.empty() ? palette[k % 10] : g.color;
    for (std::size_t i = 0; i < std::min(nc, g.values.size()); ++i)
    {
      if (!std::isfinite(g.values[i]))
        continue;
      const double x = f.x0 + i * slot + 0.1 * slot + k * bw;
      os << "<rect x=\"" << format_fixed(x, 2) << "\" y=\"" << format_fixed(f.py(g.values[i]), 2) << "\" width=\""
         << format_fixed(bw * 0.92, 2) << "\" height=\"" << format_fixed(f.py(0) - f.py(g.values[i]), 2) << "\" fill=\""
         << color << "\"/>\n";
      if (i < g.errors.size() && g.errors[i] > 0)
      {
        const double xc = x + 0.46 * bw, lo = f.py(g.values[i] - g.errors[i]),
                     hi = f.py(g.values[i] + g.errors[i]);
        os << "<path d=\"M" << format_fixed(xc, 2) << "," << format_fixed(lo, 2) << "V" << format_fixed(hi, 2) << "M" << format_fixed(xc - 4, 2)
           << "," << format_fixed(lo, 2) << "h8M" << format_fixed(xc - 4, 2) << "," << format_fixed(hi, 2)
           << "h8\" stroke=\"black\" fill=\"none\"/>\n";
      }
    }
    labels.push_back(g.label);
    colors.push_back(color);
  }
  for (std::size_t i = 0; i < nc; ++i)
    os << "<text x=\"" << format_fixed(f.x0 + (i + 0.5) * slot, 2) << "\" y=\"" << format_fixed(f.y0 + f.h + 18, 2)
       << "\" text-anchor=\"middle\">" << esc(c.categories[i]) << "</text>\n";
  for (const auto& [v, label] : c.reference_lines)
    os << "<line x1=\"" << format_fixed(f.x0, 2) << "\" x2=\"" << format_fixed(f.x0 + f.w, 2) << "\" y1=\"" << format_fixed(f.py(v), 2)
       << "\" y2=\"" << format_fixed(f.py(v), 2) << "\" stroke=\"black\" stroke-dasharray=\"6,4\"/>\n<text x=\""
       << format_fixed(f.x0 + f.w - 4, 2) << "\" y=\"" << format_fixed(f.py(v) - 5, 2) << "\" text-anchor=\"end\">"
       << esc(label) << "</text>\n";
  legend(os, f, labels, colors, std::vector<bool>(labels.size(), false));
  os << "</svg>\n";
  return os.str();
}
} // namespace ccnbd::svg
