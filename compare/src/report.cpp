#include "ccnbd/compare/report.hpp"

#include "ccnbd/compare/kic.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/svg_plot.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ccnbd::compare
{
namespace
{
std::string fmt(double v, int digits)
{
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

std::string html_escape(const std::string& s)
{
  std::string o;
  for (char c : s)
    o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}
} // namespace

std::vector<Method> file_ystar_methods(const SpecimenSet& set)
{
  std::vector<Method> m;
  for (const auto& name : set.ymin_methods)
  {
    Method k;
    k.key       = name;
    k.label     = name == "isrm" ? "ISRM (Fowell 1995) Y*" :
                  name == "wang2013" ? "Wang et al. (2013) Y*" : "Y* '" + name + "' (file)";
    k.source    = "Eq. 1 with Y*_min from column Ymin_" + name + " of " + set.path;
    k.paper_key = name;
    k.run       = [name](const Specimen& s) {
      MethodResult r;
      r.computed = true;
      r.ystar    = s.ymin.at(name);
      r.kic      = kic_from_ystar(s.Pmax, s.B, s.D(), r.ystar);
      return r;
    };
    m.push_back(k);
  }
  return m;
}

Report build_report(const SpecimenSet& set, std::vector<Method> methods, double reference_kic,
                    const std::string& reference_source)
{
  const auto t0 = std::chrono::steady_clock::now();
  Report     r;
  r.set              = set;
  r.methods          = std::move(methods);
  r.reference_kic    = reference_kic;
  r.reference_source = reference_source;
  for (const auto& s : set.specimens)
    for (const auto& m : r.methods)
    {
      const auto   ts = std::chrono::steady_clock::now();
      MethodResult res;
      try
      {
        res = m.run(s);
      }
      catch (const std::exception& e)
      {
        res          = MethodResult{};
        res.computed = false;
        res.reason   = std::string("failed: ") + e.what();
      }
      res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      r.results[s.name][m.key] = res;
    }
  for (const auto& m : r.methods)
  {
    MethodSummary2 ms;
    ms.key = m.key;
    std::vector<double> k, paper;
    for (const auto& s : set.specimens)
    {
      const auto& res = r.results[s.name][m.key];
      if (res.computed)
        k.push_back(res.kic);
      if (!m.paper_key.empty())
        if (auto it = s.kic_published.find(m.paper_key); it != s.kic_published.end())
          paper.push_back(it->second);
    }
    ms.n = static_cast<int>(k.size());
    for (double v : k)
      ms.mean += v / k.size();
    for (double v : k)
      ms.sd += (v - ms.mean) * (v - ms.mean);
    ms.sd = k.size() > 1 ? std::sqrt(ms.sd / (k.size() - 1)) : 0.0;
    if (ms.n && reference_kic > 0)
      ms.vs_reference_percent = 100.0 * (ms.mean / reference_kic - 1.0);
    if (!paper.empty())
    {
      ms.has_paper = true;
      for (double v : paper)
        ms.paper_mean += v / paper.size();
    }
    r.summary.push_back(ms);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

nlohmann::json to_json(const Report& r)
{
  nlohmann::json j;
  j["specimen_file"]          = r.set.path;
  j["reference_kic_Pa_sqrt_m"] = r.reference_kic;
  j["reference_source"]       = r.reference_source;
  auto& methods               = j["methods"];
  methods                     = nlohmann::json::array();
  for (const auto& m : r.methods)
    methods.push_back({{"key", m.key}, {"label", m.label}, {"source", m.source}});
  auto& rows = j["specimens"];
  rows       = nlohmann::json::array();
  for (const auto& s : r.set.specimens)
  {
    nlohmann::json row = {{"specimen", s.name},
                          {"R_m", s.R},
                          {"B_m", s.B},
                          {"alpha0", s.alpha0},
                          {"alpha1", s.alpha1},
                          {"Pmax_N", s.Pmax}};
    for (const auto& m : r.methods)
    {
      const auto&    res = r.results.at(s.name).at(m.key);
      nlohmann::json c   = {{"computed", res.computed}, {"wall_s", res.wall_s}};
      if (res.computed)
      {
        c["kic_Pa_sqrt_m"] = res.kic;
        if (res.ystar > 0)
          c["ystar"] = res.ystar;
      }
      else
        c["reason"] = res.reason;
      c["flags"] = res.flags;
      if (!res.details.is_null())
        c["details"] = res.details;
      row["methods"][m.key] = c;
    }
    rows.push_back(row);
  }
  auto& sum = j["summary"];
  sum       = nlohmann::json::array();
  for (const auto& m : r.summary)
  {
    nlohmann::json e = {{"method", m.key}, {"n", m.n}};
    if (m.n)
    {
      e["kic_mean_Pa_sqrt_m"]       = m.mean;
      e["kic_sd_Pa_sqrt_m"]         = m.sd;
      e["vs_reference_percent"]     = m.vs_reference_percent;
    }
    if (m.has_paper)
    {
      e["paper_kic_mean_Pa_sqrt_m"]   = m.paper_mean;
      e["paper_vs_reference_percent"] = 100.0 * (m.paper_mean / r.reference_kic - 1.0);
    }
    sum.push_back(e);
  }
  j["wall_s"] = r.wall_s;
  return j;
}

namespace
{
// The cells of the main table, shared by Markdown and HTML.
struct Table
{
  std::vector<std::string>              header;
  std::vector<std::vector<std::string>> rows;
};

Table specimen_table(const Report& r)
{
  Table t;
  t.header = {"specimen", "R [mm]", "B [mm]", "alpha0", "alpha1", "P_max [N]"};
  for (const auto& m : r.methods)
    t.header.push_back(m.label + ": Y* / K_IC [MPa m^0.5]");
  for (const auto& s : r.set.specimens)
  {
    std::vector<std::string> row = {s.name,          fmt(1e3 * s.R, 1), fmt(1e3 * s.B, 2),
                                    fmt(s.alpha0, 3), fmt(s.alpha1, 3), fmt(s.Pmax, 1)};
    for (const auto& m : r.methods)
    {
      const auto& res = r.results.at(s.name).at(m.key);
      std::string cell =
        res.computed ? (res.ystar > 0 ? fmt(res.ystar, 3) + " / " : "") + fmt(res.kic / 1e6, 3)
                     : "not computed";
      if (!res.flags.empty())
        cell += " (flagged)";
      row.push_back(cell);
    }
    t.rows.push_back(row);
  }
  return t;
}

Table summary_table(const Report& r)
{
  Table t;
  t.header = {"method", "n", "mean K_IC [MPa m^0.5]", "SD", "vs SCB [%]", "paper mean",
              "paper vs SCB [%]"};
  for (std::size_t i = 0; i < r.methods.size(); ++i)
  {
    const auto& m = r.summary[i];
    t.rows.push_back(
      {r.methods[i].label, std::to_string(m.n), m.n ? fmt(m.mean / 1e6, 3) : "not computed",
       m.n ? fmt(m.sd / 1e6, 3) : "-", m.n ? fmt(m.vs_reference_percent, 1) : "-",
       m.has_paper ? fmt(m.paper_mean / 1e6, 3) : "-",
       m.has_paper ? fmt(100.0 * (m.paper_mean / r.reference_kic - 1.0), 1) : "-"});
  }
  return t;
}

Table stability_table(const Report& r)
{
  Table t;
  t.header = {"specimen", "method", "status"};
  for (const auto& s : r.set.specimens)
    for (const auto& m : r.methods)
    {
      const auto& res = r.results.at(s.name).at(m.key);
      if (!res.computed)
        t.rows.push_back({s.name, m.label, "not computed: " + res.reason});
      for (const auto& f : res.flags)
        t.rows.push_back({s.name, m.label, "flag: " + f});
    }
  return t;
}

std::string markdown(const Table& t)
{
  std::ostringstream os;
  for (std::size_t i = 0; i < t.header.size(); ++i)
    os << "| " << t.header[i] << " ";
  os << "|\n";
  for (std::size_t i = 0; i < t.header.size(); ++i)
    os << "|---";
  os << "|\n";
  for (const auto& row : t.rows)
  {
    for (const auto& c : row)
      os << "| " << c << " ";
    os << "|\n";
  }
  return os.str();
}

std::string html(const Table& t)
{
  std::ostringstream os;
  os << "<table>\n<tr>";
  for (const auto& h : t.header)
    os << "<th>" << html_escape(h) << "</th>";
  os << "</tr>\n";
  for (const auto& row : t.rows)
  {
    os << "<tr>";
    for (const auto& c : row)
      os << "<td" << (c.rfind("not computed", 0) == 0 ? " class=\"nc\"" : "") << ">"
         << html_escape(c) << "</td>";
    os << "</tr>\n";
  }
  os << "</table>\n";
  return os.str();
}

std::string methods_text(const Report& r, bool as_html)
{
  std::ostringstream os;
  for (const auto& m : r.methods)
    os << (as_html ? "<li><b>" + html_escape(m.label) + "</b>: " + html_escape(m.source) + "</li>\n"
                   : "* **" + m.label + "**: " + m.source + "\n");
  return os.str();
}
} // namespace

std::string to_markdown(const Report& r)
{
  std::ostringstream os;
  const auto         p = provenance();
  os << "# CCNBD fracture toughness: comparison report\n\n"
     << "Specimens: `" << r.set.path << "`. Reference K_IC by SCB: " << fmt(r.reference_kic / 1e6, 2)
     << " MPa m^0.5 (" << r.reference_source << ").\n\n## K_IC by specimen and method\n\n"
     << markdown(specimen_table(r)) << "\n## Summary against the SCB reference\n\n"
     << markdown(summary_table(r))
     << "\n'paper' columns: the values published by Xu et al. for the same specimens.\n\n"
     << "## Methods\n\n" << methods_text(r, false) << "\n## Figures\n\n";
  for (const auto& [file, caption] : r.figures)
    os << "![" << caption << "](" << file << ")\n\n" << caption << "\n\n";
  const auto st = stability_table(r);
  os << "## Stability: where a method failed or was flagged\n\n"
     << (st.rows.empty() ? std::string("Nothing failed or was flagged.\n") : markdown(st))
     << "\n## Provenance\n\n* toolkit " << p.toolkit_version << ", " << p.build_type << " build\n"
     << "* written " << p.time_utc << " on " << p.host << "\n* report wall time "
     << fmt(r.wall_s, 2) << " s\n";
  return os.str();
}

std::string to_html(const Report& r, const std::map<std::string, std::string>& svgs)
{
  std::ostringstream os;
  const auto         p = provenance();
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<title>CCNBD fracture toughness report</title>\n<style>\n"
        "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}\n"
        "table{border-collapse:collapse;margin:1em 0;font-size:14px}\n"
        "th,td{border:1px solid #bbb;padding:4px 8px;text-align:right}\n"
        "th{background:#eef}td:first-child,th:first-child{text-align:left}\n"
        "td.nc{color:#a00;font-style:italic}figure{margin:1em 0}"
        "figcaption{font-size:14px;color:#444}\n</style>\n</head>\n<body>\n"
     << "<h1>CCNBD fracture toughness: comparison report</h1>\n<p>Specimens: <code>"
     << html_escape(r.set.path) << "</code>. Reference K<sub>IC</sub> by SCB: "
     << fmt(r.reference_kic / 1e6, 2) << " MPa m<sup>0.5</sup> (" << html_escape(r.reference_source)
     << ").</p>\n<h2>K<sub>IC</sub> by specimen and method</h2>\n"
     << html(specimen_table(r)) << "<h2>Summary against the SCB reference</h2>\n"
     << html(summary_table(r))
     << "<p>'paper' columns: the values published by Xu et al. for the same specimens.</p>\n"
     << "<h2>Methods</h2>\n<ul>\n" << methods_text(r, true) << "</ul>\n<h2>Figures</h2>\n";
  for (const auto& [file, caption] : r.figures)
  {
    os << "<figure>\n";
    if (auto it = svgs.find(file); it != svgs.end())
      os << it->second;
    else
      os << "<img src=\"" << html_escape(file) << "\" alt=\"" << html_escape(caption) << "\">";
    os << "<figcaption>" << html_escape(caption) << "</figcaption>\n</figure>\n";
  }
  const auto st = stability_table(r);
  os << "<h2>Stability: where a method failed or was flagged</h2>\n"
     << (st.rows.empty() ? std::string("<p>Nothing failed or was flagged.</p>\n") : html(st))
     << "<h2>Provenance</h2>\n<ul><li>toolkit " << html_escape(p.toolkit_version) << ", "
     << p.build_type << " build</li><li>written " << p.time_utc << " on " << html_escape(p.host)
     << "</li><li>report wall time " << fmt(r.wall_s, 2) << " s</li></ul>\n</body>\n</html>\n";
  return os.str();
}

void write_report(Report& r, const std::string& dir, const std::string& command_line)
{
  // Fig. 8: K_IC by specimen and method, with the mean +- SD of each method and the SCB line.
  svg::BarChart c;
  c.title  = "Mode-I fracture toughness of the CCNBD specimens (Fig. 8)";
  c.ylabel = "K_IC [MPa m^0.5]";
  for (const auto& s : r.set.specimens)
    c.categories.push_back(s.name);
  c.categories.push_back("mean +- SD");
  std::ostringstream csv;
  csv << "specimen,method,ystar,kic_Pa_sqrt_m,computed\n";
  for (std::size_t i = 0; i < r.methods.size(); ++i)
  {
    const auto&   m = r.methods[i];
    svg::BarGroup g, paper;
    g.label     = m.label;
    g.color     = svg::palette_color(i);
    paper.label = "paper: " + m.label;
    paper.color = "#bbbbbb";
    bool any_paper = false;
    for (const auto& s : r.set.specimens)
    {
      const auto& res = r.results[s.name][m.key];
      g.values.push_back(res.computed ? res.kic / 1e6 : std::nan(""));
      g.errors.push_back(0);
      csv << s.name << "," << m.key << "," << res.ystar << "," << (res.computed ? res.kic : 0.0)
          << "," << (res.computed ? 1 : 0) << "\n";
      const auto it = m.paper_key.empty() ? s.kic_published.end() : s.kic_published.find(m.paper_key);
      any_paper     = any_paper || it != s.kic_published.end();
      paper.values.push_back(it != s.kic_published.end() ? it->second / 1e6 : std::nan(""));
      paper.errors.push_back(0);
    }
    g.values.push_back(r.summary[i].n ? r.summary[i].mean / 1e6 : std::nan(""));
    g.errors.push_back(r.summary[i].sd / 1e6);
    paper.values.push_back(r.summary[i].has_paper ? r.summary[i].paper_mean / 1e6 : std::nan(""));
    paper.errors.push_back(0);
    if (r.summary[i].n) // a method with no result would only leave a gap
      c.groups.push_back(g);
    if (any_paper)
      c.groups.push_back(paper);
  }
  c.reference_lines.push_back({r.reference_kic / 1e6, "SCB " + fmt(r.reference_kic / 1e6, 2)});
  const std::string fig8 = svg::to_svg(c);
  r.figures.insert(r.figures.begin(),
                   {"kic_by_method.svg", "K_IC of each specimen by each method that ran, with the "
                                         "mean and standard deviation per method, the values "
                                         "published by Xu et al. (grey) and the SCB reference "
                                         "(dashed). Data: kic_by_method.csv."});
  write_file_atomic(dir + "/kic_by_method.svg", fig8);
  write_file_atomic(dir + "/kic_by_method.csv", csv.str());
  write_json_summary(dir + "/results.json", to_json(r), command_line);
  write_file_atomic(dir + "/report.md", to_markdown(r));
  write_file_atomic(dir + "/report.html", to_html(r, {{"kic_by_method.svg", fig8}}));
}
} // namespace ccnbd::compare
