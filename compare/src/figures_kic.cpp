// Fig. 8 of the report (issue 9): K_IC by specimen and method, the mean +- SD of each method,
// the paper's values and the SCB line, on a value axis that a flagged outlier cannot stretch
// (docs/report.md, "Fig. 8 scale"). Drawn here rather than with svg::BarChart because a bar
// clipped at the axis top needs its marker and its value written.
#include "ccnbd/compare/figures.hpp"

#include "figures_util.hpp"

#include "ccnbd/core/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ccnbd::compare
{
using namespace figures_detail;

namespace
{
// One bar of the chart: a cell of a specimen or the mean of a method.
struct Bar
{
  double value = nan_v, error = 0; // [MPa m^0.5]
  bool   flagged = false;
};

struct Group
{
  std::string      label, color;
  std::vector<Bar> bars; // one per category (the specimens, then "mean +- SD")
};

// The groups of Fig. 8: per method that ran its cells and mean, then the paper's values (grey).
std::vector<Group> kic_groups(const Report& r)
{
  std::vector<Group> out;
  for (std::size_t i = 0; i < r.methods.size(); ++i)
  {
    const auto& m  = r.methods[i];
    const auto& ms = r.summary[i];
    Group       g{m.label, svg::palette_color(i), {}}, paper{"paper: " + m.label, "#bbbbbb", {}};
    bool        any_paper = false;
    for (const auto& s : r.set.specimens)
    {
      const auto& res = r.results.at(s.name).at(m.key);
      g.bars.push_back({res.computed ? res.kic / 1e6 : nan_v,
                        res.computed ? res.kic_half_width / 1e6 : 0.0,
                        !res.flags.empty()});
      const auto it =
          m.paper_key.empty() ? s.kic_published.end() : s.kic_published.find(m.paper_key);
      any_paper = any_paper || it != s.kic_published.end();
      paper.bars.push_back({it != s.kic_published.end() ? it->second / 1e6 : nan_v, 0, false});
    }
    bool any_flag = false;
    for (const auto& b : g.bars)
      any_flag = any_flag || (b.flagged && std::isfinite(b.value));
    g.bars.push_back({ms.n ? ms.mean / 1e6 : nan_v, ms.sd / 1e6, any_flag});
    paper.bars.push_back({ms.has_paper ? ms.paper_mean / 1e6 : nan_v, 0, false});
    if (ms.n) // a method with no result would only leave a gap
      out.push_back(g);
    if (any_paper)
      out.push_back(paper);
  }
  return out;
}

} // namespace

// The axis rule (docs/report.md): the unflagged cells, the paper's values and the SCB line set
// the scale `base`; a bar (or its error bar) above 1.5 base is an outlier, clipped at the top;
// the top is 1.1 times the largest bar that is not clipped. Without an unflagged value (only
// flagged methods ran, no reference) every bar sets the scale.
KicAxis kic_axis(const Report& r)
{
  const auto groups = kic_groups(r);
  double     base = r.reference_kic / 1e6, all = base;
  for (const auto& g : groups)
    for (std::size_t i = 0; i < g.bars.size(); ++i)
    {
      const auto& b = g.bars[i];
      if (!std::isfinite(b.value))
        continue;
      all = std::max(all, b.value + b.error);
      if (!b.flagged)
        base = std::max(base, b.value + b.error);
    }
  KicAxis a;
  a.outlier_above = base > 0 ? 1.5 * base : std::numeric_limits<double>::infinity();
  double top      = base;
  for (const auto& g : groups)
    for (const auto& b : g.bars)
      if (std::isfinite(b.value))
      {
        if (b.value + b.error <= a.outlier_above)
          top = std::max(top, b.value + b.error);
        else if (b.value <= a.outlier_above)
          top = std::max(top, b.value);
      }
  a.top = 1.1 * (top > 0 ? top : all > 0 ? all : 1.0);
  return a;
}

// Fig. 8 of the paper: K_IC by specimen and method, with the mean +- SD of each method, the
// paper's values and the SCB line; outliers (kic_axis) clipped at the top with a marker ("^")
// and their value written on the bar.
Figure kic_by_method_figure(const Report& r)
{
  const auto               groups = kic_groups(r);
  const KicAxis            axis   = kic_axis(r);
  std::vector<std::string> cats;
  for (const auto& s : r.set.specimens)
    cats.push_back(s.name);
  cats.push_back("mean +- SD");
  const int    W = 1200, H = 520;
  const double x0 = 80, y0 = 40, w = W - 80.0 - 330.0, h = H - 40.0 - 60.0;
  auto py = [&](double v) { return y0 + h - std::clamp(v, 0.0, axis.top) / axis.top * h; };
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" viewBox=\"0 0 " << W << " " << H
     << "\" font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" "
        "fill=\"white\"/>\n<text x=\""
     << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">"
     << "Mode-I fracture toughness of the CCNBD specimens (Fig. 8)</text>\n";
  os << "<rect x=\"" << format_fixed(x0, 2) << "\" y=\"" << format_fixed(y0, 2) << "\" width=\"" << format_fixed(w, 2)
     << "\" height=\"" << format_fixed(h, 2) << "\" fill=\"none\" stroke=\"black\"/>\n";
  const auto ticks = svg::nice_ticks(0, axis.top);
  const int  digits =
      ticks.size() > 1 ? std::max(0, static_cast<int>(-std::floor(std::log10(ticks[1] - ticks[0]))))
                       : 1;
  for (double t : ticks)
    if (t <= axis.top * (1 + 1e-12))
      os << "<line x1=\"" << format_fixed(x0, 2) << "\" x2=\"" << format_fixed(x0 + w, 2) << "\" y1=\"" << format_fixed(py(t), 2)
         << "\" y2=\"" << format_fixed(py(t), 2) << "\" stroke=\"#e0e0e0\"/>\n<text x=\"" << format_fixed(x0 - 6, 2)
         << "\" y=\"" << format_fixed(py(t) + 4, 2) << "\" text-anchor=\"end\">" << format_fixed(t, digits)
         << "</text>\n";
  os << "<text transform=\"translate(" << format_fixed(x0 - 58, 2) << "," << format_fixed(y0 + h / 2, 2)
     << ") rotate(-90)\" text-anchor=\"middle\">K_IC [MPa m^0.5]</text>\n";
  const double slot = w / cats.size(), bw = 0.8 * slot / std::max<std::size_t>(1, groups.size());
  std::ostringstream labels; // the values of clipped bars, drawn over every bar
  bool               clipped = false;
  for (std::size_t k = 0; k < groups.size(); ++k)
    for (std::size_t i = 0; i < std::min(cats.size(), groups[k].bars.size()); ++i)
    {
      const auto& b = groups[k].bars[i];
      if (!std::isfinite(b.value))
        continue;
      const double x = x0 + i * slot + 0.1 * slot + k * bw, xc = x + 0.46 * bw;
      os << "<rect x=\"" << format_fixed(x, 2) << "\" y=\"" << format_fixed(py(b.value), 2) << "\" width=\""
         << format_fixed(bw * 0.92, 2) << "\" height=\"" << format_fixed(py(0) - py(b.value), 2) << "\" fill=\""
         << groups[k].color << "\"/>\n";
      if (b.error > 0)
        os << "<path d=\"M" << format_fixed(xc, 2) << "," << format_fixed(py(b.value - b.error), 2) << "V"
           << format_fixed(py(b.value + b.error), 2) << "M" << format_fixed(xc - 4, 2) << ","
           << format_fixed(py(b.value - b.error), 2) << "h8"
           << (b.value + b.error <= axis.top ? "M" + format_fixed(xc - 4, 2) + "," + format_fixed(py(b.value + b.error), 2) + "h8"
                                             : std::string())
           << "\" stroke=\"black\" fill=\"none\"/>\n";
      if (b.value <= axis.top)
        continue;
      // Clipped: a break in the bar, a triangle above the frame, the value on a white label.
      clipped          = true;
      const double yb  = y0 + 0.06 * h;
      os << "<path d=\"M" << format_fixed(x - 1, 2) << "," << format_fixed(yb + 3, 2) << "l" << format_fixed(bw * 0.92 + 2, 2) << ",-6"
         << "v5l" << format_fixed(-(bw * 0.92 + 2), 2) << ",6z\" fill=\"white\" stroke=\"black\" "
            "stroke-width=\"0.8\"/>\n<path d=\"M"
         << format_fixed(xc - 5, 2) << "," << format_fixed(y0 - 1, 2) << "l5,-8l5,8z\" fill=\"black\"/>\n";
      const std::string v = format_fixed(b.value, 2) + (b.error > 0 ? " +- " + format_fixed(b.error, 2) : "");
      const double      lw = 7.2 * v.size() + 6;
      labels << "<g transform=\"translate(" << format_fixed(xc, 2) << "," << format_fixed(yb + 8, 2) << ") rotate(90)\">"
             << "<rect x=\"0\" y=\"-8\" width=\"" << format_fixed(lw, 2) << "\" height=\"16\" fill=\"white\" "
             << "stroke=\"" << groups[k].color << "\"/><text x=\"3\" y=\"4.5\" font-size=\"12\" "
             << "font-weight=\"bold\">" << v << "</text></g>\n";
    }
  os << labels.str();
  for (std::size_t i = 0; i < cats.size(); ++i)
    os << "<text x=\"" << format_fixed(x0 + (i + 0.5) * slot, 2) << "\" y=\"" << format_fixed(y0 + h + 18, 2)
       << "\" text-anchor=\"middle\">" << xml(cats[i]) << "</text>\n";
  const double ref = r.reference_kic / 1e6;
  if (ref > 0)
    os << "<line x1=\"" << format_fixed(x0, 2) << "\" x2=\"" << format_fixed(x0 + w, 2) << "\" y1=\"" << format_fixed(py(ref), 2)
       << "\" y2=\"" << format_fixed(py(ref), 2) << "\" stroke=\"black\" stroke-dasharray=\"6,4\"/>\n";
  double ly = y0 + 16;
  for (const auto& g : groups)
  {
    os << "<rect x=\"" << format_fixed(x0 + w + 16, 2) << "\" y=\"" << format_fixed(ly - 10, 2) << "\" width=\"22\" "
       << "height=\"10\" fill=\"" << g.color << "\"/>\n<text x=\"" << format_fixed(x0 + w + 44, 2) << "\" y=\""
       << format_fixed(ly, 2) << "\">" << xml(g.label) << "</text>\n";
    ly += 20;
  }
  if (ref > 0)
  {
    os << "<line x1=\"" << format_fixed(x0 + w + 16, 2) << "\" x2=\"" << format_fixed(x0 + w + 38, 2) << "\" y1=\""
       << format_fixed(ly - 5, 2) << "\" y2=\"" << format_fixed(ly - 5, 2) << "\" stroke=\"black\" "
       << "stroke-dasharray=\"6,4\"/>\n<text x=\"" << format_fixed(x0 + w + 44, 2) << "\" y=\"" << format_fixed(ly, 2)
       << "\">SCB reference " << format_fixed(ref, 2) << "</text>\n";
    ly += 20;
  }
  if (clipped)
    os << "<path d=\"M" << format_fixed(x0 + w + 22, 2) << "," << format_fixed(ly, 2) << "l5,-8l5,8z\" fill=\"black\"/>\n"
       << "<text x=\"" << format_fixed(x0 + w + 44, 2) << "\" y=\"" << format_fixed(ly, 2) << "\">outlier: bar clipped at "
       << format_fixed(axis.top, 2) << ", value written</text>\n";
  os << "</svg>\n";

  std::ostringstream csv, clip_text;
  csv << "specimen,method,ystar,kic_Pa_sqrt_m,kic_sd_Pa_sqrt_m,kic_interval95_half_width_Pa_sqrt_m,"
         "computed,flagged,clipped_at_axis_top,paper_kic_Pa_sqrt_m\n";
  for (std::size_t i = 0; i < r.methods.size(); ++i)
  {
    const auto& m  = r.methods[i];
    const auto& ms = r.summary[i];
    for (const auto& s : r.set.specimens)
    {
      const auto& res  = r.results.at(s.name).at(m.key);
      const bool  clip = res.computed && res.kic / 1e6 > axis.top;
      const auto  it =
          m.paper_key.empty() ? s.kic_published.end() : s.kic_published.find(m.paper_key);
      csv << s.name << "," << m.key << "," << g9(res.ystar > 0 ? res.ystar : nan_v) << ","
          << g9(res.computed ? res.kic : nan_v) << ",,"
          << g9(res.computed && res.kic_half_width > 0 ? res.kic_half_width : nan_v) << ","
          << (res.computed ? 1 : 0) << ","
          << (res.flags.empty() ? 0 : 1) << "," << (clip ? 1 : 0) << ","
          << g9(it != s.kic_published.end() ? it->second : nan_v) << "\n";
      if (clip)
        clip_text << (clip_text.tellp() > 0 ? "; " : "") << s.name << " " << m.label << " "
                  << format_fixed(res.kic / 1e6, 2) << (res.flags.empty() ? "" : " (flagged)");
    }
    csv << "mean," << m.key << ",," << g9(ms.n ? ms.mean : nan_v) << ","
        << g9(ms.n > 1 ? ms.sd : nan_v) << ",," << ms.n << ",,"
        << (ms.n && ms.mean / 1e6 > axis.top ? 1 : 0) << ","
        << g9(ms.has_paper ? ms.paper_mean : nan_v) << "\n";
    if (ms.n && ms.mean / 1e6 > axis.top)
      clip_text << (clip_text.tellp() > 0 ? "; " : "") << "mean of " << m.label << " "
                << format_fixed(ms.mean / 1e6, 2) << " +- " << format_fixed(ms.sd / 1e6, 2);
  }
  return drawn_figure(
      "kic_by_method",
      "Fig. 8: K_IC by specimen and method",
      os.str(),
      csv.str(),
      "K_IC of each specimen by each method that ran (error bar on a cell: its 95 % interval, "
      "where the method has one: the DEM G-method's over its packing seeds and regressions), "
      "with the mean and standard deviation over the specimens (error bar) per method" +
          std::string(r.reference_kic > 0
                          ? ", the values published by Xu et al. (grey) and the SCB reference "
                            "(dashed)"
                          : " (no reference K_IC: no SCB line)") +
          ". The axis (top " + format_fixed(axis.top, 2) + " MPa m^0.5) is set by the unflagged values" +
          (r.reference_kic > 0 ? ", the paper's and the SCB line" : "") + "; a bar above " +
          format_fixed(axis.outlier_above, 2) + " MPa m^0.5 is clipped at the top (triangle), its value written" +
          (clip_text.tellp() > 0 ? ": " + clip_text.str() : std::string(": none")) + ".");
}
} // namespace ccnbd::compare
