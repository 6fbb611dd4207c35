#include "ccnbd/compare/report.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/compare/figures.hpp"
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/core/png.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/output.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

namespace ccnbd::compare
{
namespace
{
std::string html_escape(const std::string& s)
{
  std::string o;
  for (char c : s)
    o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;"
                                                                              : std::string(1, c);
  return o;
}

// Markdown table cells: a '|' in the text would split the cell.
namespace fs = std::filesystem;

// A cell that reads as a number ("0.624", "1.117 / 0.735", "-3.5"): right-aligned in HTML.
bool numeric(const std::string& c)
{
  return !c.empty() && (std::isdigit(static_cast<unsigned char>(c[0])) ||
                        (c.size() > 1 && c[0] == '-' && std::isdigit(static_cast<unsigned char>(c[1]))));
}

std::string md_cell(const std::string& s)
{
  std::string o;
  for (char c : s)
    o += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return o;
}
} // namespace

const MethodResult* MethodContext::earlier(const std::string& key) const
{
  if (!results_so_far)
    return nullptr;
  const auto it = results_so_far->find(key);
  return it == results_so_far->end() ? nullptr : &it->second;
}

Method pending_method(const std::string& key, const std::string& label, const std::string& why,
                      const std::string& paper_key)
{
  Method m;
  m.key       = key;
  m.label     = label;
  m.source    = why;
  m.paper_key = paper_key;
  m.run       = [why](const Specimen&, const MethodContext&) {
    return MethodResult::not_computed(why);
  };
  return m;
}

Machine this_machine(const std::string& backend_versions)
{
  Machine m;
  m.host     = provenance().host;
  m.cores    = std::thread::hardware_concurrency();
  m.versions = backend_versions;
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0)
    {
      m.cpu_model = trim(line.substr(line.find(':') + 1));
      break;
    }
  if (m.cpu_model.empty())
    m.cpu_model = "unknown (no model name in /proc/cpuinfo)";
  return m;
}

// Eq. 1 of the paper: K_IC = P_max / (B sqrt(D)) Y*_min, with Y*_min from the specimen file.
std::vector<Method> file_ystar_methods(const SpecimenSet&                          set,
                                       const std::map<std::string, ValidityRange>& validity)
{
  std::vector<Method> m;
  for (const auto& name : set.ymin_methods)
  {
    Method k;
    k.key       = name;
    k.label     = name == "isrm"     ? "ISRM (Fowell 1995) Y*"
                  : name == "wang2013" ? "Wang et al. (2013) Y*"
                  : name == "table"    ? "Open Y* table (ccnbd ystar-table)"
                                       : "Y* '" + name + "' (file)";
    k.source    = "Eq. 1 with Y*_min from column Ymin_" + name + " of " + set.path;
    k.paper_key = name;
    const auto range = validity.find(name);
    if (range != validity.end())
      k.source += "; validity range " + range->second.path;
    k.run = [name, range = range == validity.end() ? std::optional<ValidityRange>()
                                                   : std::optional(range->second)](
                const Specimen& s, const MethodContext&) {
      MethodResult r;
      if (!s.ymin.count(name)) // e.g. the Y* table outside its range (flagged where it was read)
      {
        r.flag("outside the Y* table's range",
               "no Y*_min '" + name + "' for " + s.name + " (outside the range of its table)");
        return r;
      }
      r.computed = true;
      if (range)
        for (const auto& v : validity_violations(s, *range))
          r.flag("outside the Y* table's range", v);
      r.ystar    = s.ymin.at(name);
      r.kic      = kic_from_ystar(s.Pmax, s.B, s.D(), r.ystar);
      return r;
    };
    m.push_back(k);
  }
  return m;
}

Report build_report(const SpecimenSet& set, std::vector<Method> methods, double reference_kic,
                    const std::string& reference_source, const MethodContext& context)
{
  const auto t0 = std::chrono::steady_clock::now();
  Report     r;
  r.set              = set;
  r.methods          = std::move(methods);
  for (auto& m : r.methods)
    if (m.label.empty())
      m.label = m.key;
  r.reference_kic    = reference_kic;
  r.reference_source = reference_source;
  const std::size_t n = set.specimens.size() * r.methods.size();
  std::size_t       k = 0;
  for (const auto& s : set.specimens)
  {
    auto& row = r.results[s.name];
    for (const auto& m : r.methods)
    {
      ++k;
      const auto    ts  = std::chrono::steady_clock::now();
      MethodContext ctx = context;
      ctx.results_so_far = &row;
      MethodResult res;
      try
      {
        res = m.run(s, ctx);
      }
      catch (const std::exception& e)
      {
        res = MethodResult::not_computed(std::string("failed: ") + e.what());
      }
      res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - ts).count();
      if (!res.cached && res.compute_wall_s == 0)
        res.compute_wall_s = res.wall_s;
      log::info("report: stage " + std::to_string(k) + "/" + std::to_string(n) + ": " + m.key +
                " on " + s.name + ": " +
                (res.computed ? "K_IC " + format_fixed(res.kic / 1e6, 3) + " MPa m^0.5"
                              : "not computed (" + res.reason + ")") +
                (res.cached ? ", cached" : "") + ", " + format_fixed(res.wall_s, 2) + " s");
      row[m.key] = res;
    }
  }
  for (const auto& m : r.methods)
  {
    MethodSummary2 ms;
    ms.key = m.key;
    std::vector<double> kv, paper;
    for (const auto& s : set.specimens)
    {
      const auto& res = r.results[s.name][m.key];
      if (res.computed)
        kv.push_back(res.kic);
      if (!m.paper_key.empty())
        if (auto it = s.kic_published.find(m.paper_key); it != s.kic_published.end())
          paper.push_back(it->second);
    }
    ms.n = static_cast<int>(kv.size());
    for (double v : kv)
      ms.mean += v / kv.size();
    for (double v : kv)
      ms.sd += (v - ms.mean) * (v - ms.mean);
    ms.sd = kv.size() > 1 ? std::sqrt(ms.sd / (kv.size() - 1)) : 0.0;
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

std::vector<StabilityRow> stability_rows(const Report& r)
{
  std::vector<StabilityRow> rows;
  for (const auto& s : r.set.specimens)
    for (const auto& m : r.methods)
    {
      const auto& res = r.results.at(s.name).at(m.key);
      if (!res.computed)
        rows.push_back({m.label, s.name, "not computed", res.reason});
      for (const auto& f : res.flags)
        rows.push_back({m.label, s.name, f.flag, f.reason});
    }
  return rows;
}

nlohmann::json to_json(const Report& r)
{
  nlohmann::json j;
  j["specimen_file"]           = r.set.path;
  j["reference_kic_Pa_sqrt_m"] = r.reference_kic;
  j["reference_source"]        = r.reference_source;
  auto& methods                = j["methods"];
  methods                      = nlohmann::json::array();
  for (const auto& m : r.methods)
    methods.push_back({{"key", m.key}, {"label", m.label}, {"source", m.source}});
  auto& rows = j["specimens"];
  rows       = nlohmann::json::array();
  for (const auto& s : r.set.specimens)
  {
    nlohmann::json row = {{"specimen", s.name}, {"R_m", s.R},           {"B_m", s.B},
                          {"alpha0", s.alpha0}, {"alpha1", s.alpha1}, {"Pmax_N", s.Pmax}};
    for (const auto& m : r.methods)
    {
      const auto&    res = r.results.at(s.name).at(m.key);
      nlohmann::json c   = {{"computed", res.computed},
                            {"wall_s", res.wall_s},
                            {"compute_wall_s", res.compute_wall_s},
                            {"cached", res.cached}};
      if (res.computed)
      {
        c["kic_Pa_sqrt_m"] = res.kic;
        if (res.kic_half_width > 0)
          c["kic_interval95_half_width_Pa_sqrt_m"] = res.kic_half_width;
        if (res.ystar > 0)
          c["ystar"] = res.ystar;
      }
      else
        c["reason"] = res.reason;
      if (res.seed >= 0)
        c["seed"] = res.seed;
      c["flags"] = nlohmann::json::array();
      for (const auto& f : res.flags)
        c["flags"].push_back({{"flag", f.flag}, {"reason", f.reason}});
      if (!res.artifacts.empty())
        c["files"] = res.artifacts;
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
      e["kic_mean_Pa_sqrt_m"]   = m.mean;
      e["kic_sd_Pa_sqrt_m"]     = m.sd;
      if (r.reference_kic > 0)
        e["vs_reference_percent"] = m.vs_reference_percent;
    }
    if (m.has_paper)
    {
      e["paper_kic_mean_Pa_sqrt_m"]   = m.paper_mean;
      if (r.reference_kic > 0)
        e["paper_vs_reference_percent"] = 100.0 * (m.paper_mean / r.reference_kic - 1.0);
    }
    sum.push_back(e);
  }
  j["findings"] = report_findings(r);
  auto& st = j["stability"];
  st       = nlohmann::json::array();
  for (const auto& s : stability_rows(r))
    st.push_back({{"method", s.method}, {"specimen", s.specimen}, {"flag", s.flag},
                  {"reason", s.reason}});
  auto& figs = j["figures"];
  figs       = nlohmann::json::array();
  for (const auto& f : r.figures)
  {
    nlohmann::json e = {{"id", f.id}, {"title", f.title}, {"computed", f.computed()}};
    if (f.computed())
      e["svg"] = f.id + ".svg", e["csv"] = f.id + ".csv";
    else
      e["reason"] = f.reason;
    figs.push_back(e);
  }
  j["machine"] = {{"host", r.machine.host},
                  {"cpu_model", r.machine.cpu_model},
                  {"cores", r.machine.cores},
                  {"versions", r.machine.versions}};
  j["inputs"] = nlohmann::json::array();
  for (const auto& [role, path] : r.inputs)
    j["inputs"].push_back({{"role", role}, {"path", path}});
  j["wall_s"] = r.wall_s;
  return j;
}

namespace
{
// The cells of the tables, shared by Markdown and HTML.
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
    std::vector<std::string> row = {s.name,          format_fixed(1e3 * s.R, 1), format_fixed(1e3 * s.B, 2),
                                    format_fixed(s.alpha0, 3), format_fixed(s.alpha1, 3), format_fixed(s.Pmax, 1)};
    for (const auto& m : r.methods)
    {
      const auto& res = r.results.at(s.name).at(m.key);
      std::string cell =
        res.computed ? (res.ystar > 0 ? format_fixed(res.ystar, 3) + " / " : "") + format_fixed(res.kic / 1e6, 3) +
                           (res.kic_half_width > 0 ? " +- " + format_fixed(res.kic_half_width / 1e6, 3) : "")
                     : "not computed: " + res.reason;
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
  t.header = {"method", "n", "mean K_IC [MPa m^0.5]", "SD [MPa m^0.5]", "vs SCB [%]",
              "paper mean [MPa m^0.5]", "paper vs SCB [%]"};
  for (std::size_t i = 0; i < r.methods.size(); ++i)
  {
    const auto& m  = r.summary[i];
    const auto  nc = "not computed: no specimen computed";
    t.rows.push_back(
      {r.methods[i].label, std::to_string(m.n), m.n ? format_fixed(m.mean / 1e6, 3) : nc,
       m.n > 1 ? format_fixed(m.sd / 1e6, 3) : m.n ? "not computed: n = 1" : nc,
       !(r.reference_kic > 0) ? "no reference" : m.n ? format_fixed(m.vs_reference_percent, 1) : nc,
       m.has_paper ? format_fixed(m.paper_mean / 1e6, 3) : "not published",
       !(r.reference_kic > 0) ? "no reference"
       : m.has_paper          ? format_fixed(100.0 * (m.paper_mean / r.reference_kic - 1.0), 1)
                              : "not published"});
  }
  return t;
}

// One row per method and cause (the flag), the cells it hit and its first reason: the full list,
// one row per flag and cell, is results.json "stability".
Table stability_table(const Report& r)
{
  Table t;
  t.header = {"method", "flag", "specimens", "rows", "first reason"};
  std::vector<std::pair<std::string, std::string>>    keys;
  std::map<std::pair<std::string, std::string>, std::vector<StabilityRow>> by;
  for (const auto& s : stability_rows(r))
  {
    const auto k = std::make_pair(s.method, s.flag);
    if (!by.count(k))
      keys.push_back(k);
    by[k].push_back(s);
  }
  for (const auto& k : keys)
  {
    const auto&              rows = by[k];
    std::vector<std::string> specimens;
    for (const auto& x : rows)
      if (std::find(specimens.begin(), specimens.end(), x.specimen) == specimens.end())
        specimens.push_back(x.specimen);
    std::string sp;
    for (const auto& x : specimens)
      sp += (sp.empty() ? "" : ", ") + x;
    t.rows.push_back({k.first, k.second, sp, std::to_string(rows.size()), rows.front().reason});
  }
  return t;
}

// What the flags' thresholds are, below the stability table.
const char* stability_thresholds =
    "One row per method and flag; every row with its reason is in results.json \"stability\". "
    "Thresholds: poor R^2: a G-method regression group with R^2 < 0.95, or R^2 falling by more "
    "than 0.02 from the narrower group; too few AE events: < 50 up to the peak; energy imbalance: "
    "> 2 % of the boundary work; calibration not reproduced: the seeds' mean DEM peak force more "
    "than 2 % off the calibration target; P_max off the test: more than 10 % off another "
    "specimen's test.";

std::string link(const Report& r, const std::string& path)
{
  if (r.dir.empty())
    return path;
  std::error_code ec;
  const auto      rel = std::filesystem::relative(path, r.dir, ec);
  return ec || rel.empty() || rel.string().rfind("..", 0) == 0 ? fs::absolute(path).string()
                                                                : rel.string();
}

// Provenance per stage: wall time now and when computed, cache, seed, the parameters used.
Table stages_table(const Report& r)
{
  Table t;
  t.header = {"specimen", "method", "status", "wall time this run [s]", "wall time computed [s]",
              "seed", "parameters"};
  for (const auto& s : r.set.specimens)
    for (const auto& m : r.methods)
    {
      const auto& res = r.results.at(s.name).at(m.key);
      const auto  it  = res.artifacts.find("parameters");
      t.rows.push_back(
        {s.name, m.key,
         !res.computed ? "not computed" : res.cached ? "computed (cached)" : "computed",
         format_fixed(res.wall_s, 2), format_fixed(res.compute_wall_s, 2),
         res.seed >= 0 ? std::to_string(res.seed) : "none (deterministic)",
         it == res.artifacts.end() ? "none recorded" : link(r, it->second)});
    }
  return t;
}

std::string markdown(const Table& t)
{
  std::ostringstream os;
  for (const auto& h : t.header)
    os << "| " << md_cell(h) << " ";
  os << "|\n";
  for (std::size_t i = 0; i < t.header.size(); ++i)
    os << "|---";
  os << "|\n";
  for (const auto& row : t.rows)
  {
    for (const auto& c : row)
      os << "| " << md_cell(c) << " ";
    os << "|\n";
  }
  return os.str();
}

std::string html(const Table& t, int link_column = -1)
{
  std::ostringstream os;
  os << "<table>\n<tr>";
  for (const auto& h : t.header)
    os << "<th>" << html_escape(h) << "</th>";
  os << "</tr>\n";
  for (const auto& row : t.rows)
  {
    os << "<tr>";
    for (std::size_t i = 0; i < row.size(); ++i)
    {
      const auto& c  = row[i];
      const bool  nc = c.rfind("not computed", 0) == 0;
      os << "<td" << (nc ? " class=\"nc\"" : numeric(c) ? "" : " class=\"t\"") << ">";
      if (static_cast<int>(i) == link_column && c.rfind("none", 0) != 0)
        os << "<a href=\"" << html_escape(c) << "\">" << html_escape(c) << "</a>";
      else
        os << html_escape(c);
      os << "</td>";
    }
    os << "</tr>\n";
  }
  os << "</table>\n";
  return os.str();
}

std::string methods_text(const Report& r, bool as_html)
{
  std::ostringstream os;
  for (const auto& m : r.methods)
    os << (as_html ? "<li><b>" + html_escape(m.label) + "</b> (<code>" + m.key +
                       "</code>): " + html_escape(m.source) + "</li>\n"
                   : "* **" + m.label + "** (`" + m.key + "`): " + m.source + "\n");
  return os.str();
}

std::string provenance_lines(const Report& r, bool as_html)
{
  const auto               p = provenance();
  std::vector<std::string> l = {
    "toolkit " + p.toolkit_version + ", " + p.build_type + " build",
    "written " + p.time_utc + " on " + r.machine.host + " (" + r.machine.cpu_model + ", " +
      std::to_string(r.machine.cores) + " cores)",
    "wall time of the methods in this run " + format_fixed(r.wall_s, 2) + " s (per stage below)"};
  if (!r.machine.versions.empty())
    l.push_back("libraries: " + r.machine.versions);
  for (const auto& [role, path] : r.inputs)
    l.push_back(role + ": " + path);
  std::ostringstream os;
  for (const auto& x : l)
    os << (as_html ? "<li>" + html_escape(x) + "</li>\n" : "* " + x + "\n");
  return os.str();
}
} // namespace

/// Whether any method has published values for these specimens (the 'paper' columns).
bool any_paper(const Report& r)
{
  for (const auto& m : r.summary)
    if (m.has_paper)
      return true;
  return false;
}

/// The report's first lines on the reference: the SCB K_IC and its source, or that there is none.
std::string reference_sentence(const Report& r, bool as_html)
{
  if (!(r.reference_kic > 0))
    return "No reference K_IC (no reference file): the methods are compared with each other "
           "only; no SCB line, no gap to a straight-notch method" +
           std::string(r.reference_source.empty() ? "." : " (" + r.reference_source + ").");
  const std::string v = format_fixed(r.reference_kic / 1e6, 2);
  if (as_html)
    return "Reference K<sub>IC</sub> by SCB: " + v + " MPa m<sup>0.5</sup> (" +
           html_escape(r.reference_source) + ").";
  return "Reference K_IC by SCB: " + v + " MPa m^0.5 (" + r.reference_source + ").";
}

std::string to_markdown(const Report& r)
{
  std::ostringstream os;
  os << "# CCNBD fracture toughness: comparison report\n\n"
     << "Specimens: `" << r.set.path << "`. " << reference_sentence(r, false) << "\n\n## Findings\n\n";
  for (const auto& x : report_findings(r))
    os << "* " << x << "\n";
  os << "\n## K_IC by specimen and method\n\n"
     << markdown(specimen_table(r)) << "\n## Summary" << (r.reference_kic > 0 ? " against the SCB reference" : "") << "\n\n"
     << markdown(summary_table(r))
     << (any_paper(r) ? "\n'paper' columns: the values published by Xu et al. for the same specimens.\n\n" : "\n")
     << "## Methods\n\n" << methods_text(r, false) << "\n## Figures\n\n";
  for (const auto& f : r.figures)
  {
    os << "### " << f.title << "\n\n";
    if (f.computed())
      os << "![" << f.title << "](" << f.id << ".svg)\n\n" << f.caption << " Data: `" << f.id
         << ".csv`.\n\n";
    else
      os << "not computed: " << f.reason << "\n\n";
  }
  const auto st = stability_table(r);
  os << "## Stability: where a method failed or was flagged\n\n"
     << (st.rows.empty() ? std::string("Nothing failed or was flagged.\n")
                         : markdown(st) + "\n" + stability_thresholds + "\n")
     << "\n## Provenance\n\n" << provenance_lines(r, false) << "\n" << markdown(stages_table(r));
  return os.str();
}

std::string to_html(const Report& r)
{
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<title>CCNBD fracture toughness report</title>\n<style>\n"
        "body{font-family:sans-serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222}\n"
        "table{border-collapse:collapse;margin:1em 0;font-size:14px}\n"
        "th,td{border:1px solid #bbb;padding:4px 8px;text-align:right;vertical-align:top}\n"
        "th{background:#eef}td:first-child,th:first-child{text-align:left}\n"
        "td.t{text-align:left}td.nc{text-align:left}\n"
        "td.nc,p.nc{color:#a00;font-style:italic}figure{margin:1em 0}\n"
        "figure svg{max-width:100%;height:auto}\n"
        "figcaption{font-size:14px;color:#444;max-width:900px}\n</style>\n</head>\n<body>\n"
     << "<h1>CCNBD fracture toughness: comparison report</h1>\n<p>Specimens: <code>"
     << html_escape(r.set.path) << "</code>. " << reference_sentence(r, true)
     << "</p>\n<h2>Findings</h2>\n<ul>\n";
  for (const auto& x : report_findings(r))
    os << "<li>" << html_escape(x) << "</li>\n";
  os << "</ul>\n<h2>K<sub>IC</sub> by specimen and method</h2>\n"
     << html(specimen_table(r)) << "<h2>Summary" << (r.reference_kic > 0 ? " against the SCB reference" : "") << "</h2>\n"
     << html(summary_table(r))
     << (any_paper(r) ? "<p>'paper' columns: the values published by Xu et al. for the same specimens.</p>\n" : "")
     << "<h2>Methods</h2>\n<ul>\n" << methods_text(r, true) << "</ul>\n<h2>Figures</h2>\n";
  for (std::size_t i = 0; i < r.figures.size(); ++i)
  {
    const auto& f = r.figures[i];
    os << "<h3>" << html_escape(f.title) << "</h3>\n";
    if (!f.computed())
    {
      os << "<p class=\"nc\">not computed: " << html_escape(f.reason) << "</p>\n";
      continue;
    }
    os << "<figure>\n" << uniquify_svg_ids(f.svg, "f" + std::to_string(i)) << "<figcaption>"
       << html_escape(f.caption) << " Data: <a href=\"" << html_escape(f.id) << ".csv\">"
       << html_escape(f.id) << ".csv</a>.</figcaption>\n</figure>\n";
  }
  const auto st = stability_table(r);
  os << "<h2>Stability: where a method failed or was flagged</h2>\n"
     << (st.rows.empty() ? std::string("<p>Nothing failed or was flagged.</p>\n")
                         : html(st) + "<p>" + html_escape(stability_thresholds) + "</p>\n")
     << "<h2>Provenance</h2>\n<ul>\n" << provenance_lines(r, true) << "</ul>\n"
     << html(stages_table(r), 6) << "</body>\n</html>\n";
  return os.str();
}

void write_report(Report& r, const std::string& dir, const std::string& command_line, bool png)
{
  r.dir = dir;
  if (r.figures.empty() || r.figures.front().id != "kic_by_method")
    r.figures.insert(r.figures.begin(), kic_by_method_figure(r));
  for (const auto& f : r.figures)
    if (f.computed())
    {
      write_file_atomic(dir + "/" + f.id + ".svg", f.svg);
      write_file_atomic(dir + "/" + f.id + ".csv", f.csv);
    }
  if (png)
  {
    if (!have_svg_to_png())
      log::info("report: rsvg-convert not found, no PNG copies of the figures");
    else
      for (const auto& f : r.figures)
        if (f.computed())
          png_from_svg(dir + "/" + f.id + ".svg");
  }
  write_json_summary(dir + "/results.json", to_json(r), command_line);
  write_file_atomic(dir + "/report.md", to_markdown(r));
  write_file_atomic(dir + "/report.html", to_html(r));
}
} // namespace ccnbd::compare
