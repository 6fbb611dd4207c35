// The outputs of ccnbd ystar-table: CSV tables, the JSON summary and the charts
// (ystar_table_run.hpp).
#include "ccnbd/core/format.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/png.hpp"
#include "ccnbd/core/svg_plot.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/pipeline/ystar_table_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace ccnbd::pipeline
{
namespace
{

std::string join(const std::vector<std::string>& v)
{
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : "|") + x;
  return s.empty() ? "none" : s;
}

struct ErrorStats
{
  double max_abs = 0, rms = 0;
  int    n       = 0;
};

ErrorStats stats(const std::vector<HeldOutRow>& rows, double HeldOutRow::*col)
{
  ErrorStats e;
  double     s2 = 0;
  for (const auto& r : rows)
    if (r.*col > 0)
    {
      const double rel = r.*col / r.direct - 1;
      e.max_abs        = std::max(e.max_abs, std::abs(rel));
      s2 += rel * rel;
      ++e.n;
    }
  e.rms = e.n ? std::sqrt(s2 / e.n) : 0;
  return e;
}

nlohmann::json to_json(const ErrorStats& e)
{
  return {{"max_abs_relative_error", e.max_abs}, {"rms_relative_error", e.rms}, {"n", e.n}};
}

std::string checks_csv(const std::vector<HeldOutRow>& rows, const std::vector<Specimen>& refs)
{
  std::ostringstream os;
  os << "name,alpha0,alpha1,alphaB,Ymin_direct,Ymin_table,error_table,Ymin_uv,error_uv,"
        "Ymin_smooth,error_smooth,Ymin_wang2013,flags\n";
  for (const auto& r : rows)
  {
    double wang = 0;
    for (const auto& s : refs)
      if (s.name == r.name && s.ymin.count("wang2013"))
        wang = s.ymin.at("wang2013");
    const auto err = [&](double v) { return v > 0 ? format_g(v / r.direct - 1, 4) : std::string("nan"); };
    os << r.name << "," << format_g(r.alpha0, 6) << "," << format_g(r.alpha1, 6) << "," << format_g(r.alphaB, 6) << ","
       << format_g(r.direct, 6) << "," << (r.table > 0 ? format_g(r.table, 6) : "nan") << "," << err(r.table)
       << "," << format_g(r.uv, 6) << "," << err(r.uv) << "," << format_g(r.smooth, 6) << "," << err(r.smooth)
       << "," << (wang > 0 ? format_g(wang, 4) : "nan") << "," << join(r.flags) << "\n";
  }
  return os.str();
}

/// One chart per alphaB node: Y*_min against alpha1, one line per alpha0 (the table's nodes);
/// on the node nearest the references' alphaB also our direct Y*_min of the references and
/// Wang et al.'s published values.
void write_charts(const TableRunResult& r, const TableRunOptions& opt, const std::string& dir)
{
  const auto& T  = r.table;
  const auto  aB = T.grid.alphaB_nodes(), a0 = T.grid.alpha0_nodes();
  double      ref_aB = 0;
  for (const auto& s : opt.references)
    ref_aB += s.alphaB / double(opt.references.size());
  std::size_t near = 0;
  for (std::size_t k = 0; k < aB.size(); ++k)
    if (std::abs(aB[k] - ref_aB) < std::abs(aB[near] - ref_aB))
      near = k;
  for (std::size_t k = 0; k < aB.size(); ++k)
  {
    svg::Plot p;
    p.title  = "Y*_min (STCA, energy-averaged), alphaB = " + format_g(aB[k], 4);
    p.xlabel = "alpha1 = a1/R";
    p.ylabel = "Y*_min";
    for (std::size_t i = 0; i < a0.size(); ++i)
    {
      svg::Series s;
      s.label = "alpha0 = " + format_g(a0[i], 3);
      s.style = svg::Series::Style::line_points;
      for (const auto& row : T.rows)
        if (row.member.i0 == int(i) && row.member.iB == int(k))
        {
          s.x.push_back(row.member.alpha1);
          s.y.push_back(row.ymin_energy);
        }
      p.series.push_back(s);
    }
    if (k == near && !r.references.empty())
    {
      svg::Series ours, wang;
      ours.label = "Dazhou, ours (aB " + format_g(ref_aB, 3) + ")";
      wang.label = "Dazhou, Wang 2013";
      ours.style = wang.style = svg::Series::Style::points;
      ours.color = "#000000";
      wang.color = "#e377c2";
      for (const auto& h : r.references)
      {
        ours.x.push_back(h.alpha1);
        ours.y.push_back(h.direct);
        for (const auto& s : opt.references)
          if (s.name == h.name && s.ymin.count("wang2013"))
          {
            wang.x.push_back(h.alpha1);
            wang.y.push_back(s.ymin.at("wang2013"));
          }
      }
      p.series.push_back(ours);
      if (!wang.x.empty())
        p.series.push_back(wang);
      p.title += " (nearest to Dazhou)";
    }
    char name[64];
    std::snprintf(name, sizeof name, "ystar_table_aB_%.4f.svg", aB[k]);
    const std::string path = (std::filesystem::path(dir) / name).string();
    write_file_atomic(path, svg::to_svg(p));
    if (have_svg_to_png())
      png_from_svg(path);
  }
  // the cost: CPU seconds per member against its largest model
  svg::Plot c;
  c.title  = "Cost of the table: CPU time per geometry (one rank each)";
  c.xlabel = "largest model of the sweep [DoFs]";
  c.ylabel = "CPU time [s]";
  svg::Series s;
  s.label = "grid members (" + std::to_string(T.rows.size()) + ")";
  s.style = svg::Series::Style::points;
  for (const auto& row : T.rows)
  {
    s.x.push_back(double(row.max_dofs));
    s.y.push_back(row.cpu_s);
  }
  c.series.push_back(s);
  const std::string path = (std::filesystem::path(dir) / "ystar_table_cost.svg").string();
  write_file_atomic(path, svg::to_svg(c));
  if (have_svg_to_png())
    png_from_svg(path);
}
} // namespace

nlohmann::json write_ystar_table_outputs(const TableRunResult& r, const TableRunOptions& opt,
                                         const std::vector<std::string>& header)
{
  namespace fs = std::filesystem;
  const fs::path out(opt.out);
  compare::YstarTable t = r.table;
  t.comments            = header;
  write_file_atomic((out / "ystar_table.csv").string(), compare::to_csv(t));
  std::ostringstream uv;
  for (const auto& h : header)
    uv << "# " << h << "\n";
  uv << "# Y*_min = u exp(v alpha1) (ISRM form), least squares on ln Y*_min along each line\n"
        "alpha0,alphaB,u,v,n_nodes,max_relative_error,rms_relative_error\n";
  for (const auto& L : r.uv.lines)
    uv << format_g(L.alpha0, 6) << "," << format_g(L.alphaB, 6) << "," << format_g(L.u, 7) << "," << format_g(L.v, 7) << ","
       << L.n << "," << format_g(L.max_error, 4) << "," << format_g(L.rms_error, 4) << "\n";
  write_file_atomic((out / "uv_table.csv").string(), uv.str());
  std::ostringstream cost;
  cost << "# CPU and wall time of each geometry (one MPI rank each; differ from run to run)\n"
          "alpha0,alpha1,alphaB,max_dofs,cpu_s,wall_s\n";
  for (const auto& row : r.table.rows)
    cost << format_g(row.member.alpha0, 8) << "," << format_g(row.member.alpha1, 8) << ","
         << format_g(row.member.alphaB, 8) << "," << row.max_dofs << "," << format_g(row.cpu_s, 5) << ","
         << format_g(row.wall_s, 5) << "\n";
  write_file_atomic((out / "ystar_table_cost.csv").string(), cost.str());
  write_file_atomic((out / "held_out.csv").string(), checks_csv(r.held_out, opt.references));
  write_file_atomic((out / "references.csv").string(), checks_csv(r.references, opt.references));
  write_charts(r, opt, out.string());
  std::size_t flagged = 0, edge = 0;
  for (const auto& row : r.table.rows)
  {
    flagged += !row.flags.empty();
    edge += !row.interior;
  }
  nlohmann::json j = {
    {"what", "Y*_min of the CCNBD over the validity range, ccnbd ystar (STCA, energy-averaged) "
             "per geometry"},
    {"geometries", r.table.rows.size()},
    {"geometries_flagged", flagged},
    {"minimum_at_range_edge", edge},
    {"cpu_s_total_grid", r.cpu_s_total},
    {"cpu_s_per_geometry_mean", r.cpu_s_total / double(std::max<std::size_t>(1, r.table.rows.size()))},
    {"cpu_s_per_geometry_max", r.cpu_s_max},
    {"mpi_ranks", fem::mpi_size()},
    {"this_invocation",
     {{"grid_computed", r.grid_report.n_computed},
      {"grid_reused", r.grid_report.n_finished_before},
      {"checks_computed", r.extra_report.n_computed},
      {"checks_reused", r.extra_report.n_finished_before},
      {"wall_s", r.grid_report.wall_s + r.extra_report.wall_s}}},
    {"closed_form_isrm_uv", compare::to_json(r.uv)},
    {"closed_form_smooth", compare::to_json(r.smooth)},
    {"held_out",
     {{"n", r.held_out.size()},
      {"seed", opt.seed},
      {"table_interpolation", to_json(stats(r.held_out, &HeldOutRow::table))},
      {"isrm_uv", to_json(stats(r.held_out, &HeldOutRow::uv))},
      {"smooth", to_json(stats(r.held_out, &HeldOutRow::smooth))}}},
    {"references",
     {{"n", r.references.size()},
      {"table_interpolation", to_json(stats(r.references, &HeldOutRow::table))},
      {"isrm_uv", to_json(stats(r.references, &HeldOutRow::uv))},
      {"smooth", to_json(stats(r.references, &HeldOutRow::smooth))}}},
    {"files",
     {"ystar_table.csv", "ystar_table_cost.csv", "uv_table.csv", "held_out.csv", "references.csv", "ystar_table_aB_*.svg",
      "ystar_table_cost.svg", "parameters.toml", "members/", "checks/"}}};
  write_json_summary((out / "ystar_table.json").string(), j, opt.command_line);
  return j;
}
} // namespace ccnbd::pipeline
