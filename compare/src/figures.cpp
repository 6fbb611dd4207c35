// The figures of the comparison report (issue 9): each from the files its run left behind, with
// the CSV behind it; "not computed: <reason>" where the data is missing.
#include "ccnbd/compare/figures.hpp"
#include "ccnbd/core/dem_run_contract.hpp"

#include "figures_util.hpp"

#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/numbers.hpp"
#include "ccnbd/core/svg_plot.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

namespace ccnbd::compare
{
using namespace figures_detail;

Polyline read_front_polyline(const std::string& path)
{
  const auto t = read_csv_table(path);
  Polyline   p;
  p.x = t.values("x_m");
  p.z = t.values("z_m");
  if (p.x.size() < 2)
    throw InputError(path + ": a front needs at least 2 points, found " +
                     std::to_string(p.x.size()));
  return p;
}

std::string uniquify_svg_ids(const std::string& svg, const std::string& prefix)
{
  std::string out = svg;
  for (const std::string open : {"id=\"", "url(#", "href=\"#"})
  {
    std::size_t pos = 0;
    while ((pos = out.find(open, pos)) != std::string::npos)
    {
      pos += open.size();
      out.insert(pos, prefix + "-");
      pos += prefix.size() + 1;
    }
  }
  return out;
}

std::string stack_svgs(const std::vector<std::string>& panels)
{
  // Each panel keeps its own viewport (nested <svg x y width height viewBox>).
  int                      W = 0, H = 0;
  std::vector<std::string> bodies;
  std::vector<int>         ys;
  for (std::size_t k = 0; k < panels.size(); ++k)
  {
    const auto& p  = panels[k];
    auto        at = [&](const std::string& key) {
      const auto pos = p.find(key + "=\"");
      return pos == std::string::npos ? 0 : std::atoi(p.c_str() + pos + key.size() + 2);
    };
    const int w = at("width"), h = at("height");
    std::string body = uniquify_svg_ids(p, "p" + std::to_string(k));
    const std::string head = "<svg xmlns=\"http://www.w3.org/2000/svg\" ";
    if (body.rfind(head, 0) == 0)
      body.replace(0, head.size(), "<svg x=\"0\" y=\"" + std::to_string(H) + "\" ");
    bodies.push_back(body);
    W = std::max(W, w);
    H += h;
  }
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" viewBox=\"0 0 " << W << " " << H << "\" font-family=\"sans-serif\" font-size=\"13\">\n";
  for (const auto& b : bodies)
    os << b;
  os << "</svg>\n";
  return os.str();
}

Figure force_displacement_figure(const Report& r)
{
  const std::string id = "force_displacement", title = "DEM force against displacement";
  svg::Plot         p;
  p.title  = "DEM force against platen displacement, test P_max dashed";
  p.xlabel = "platen displacement [mm]";
  p.ylabel = "force [kN]";
  p.width  = 900;
  std::ostringstream csv;
  csv << "specimen,displacement_m,force_N\n";
  std::vector<std::string> missing;
  std::size_t              k = 0;
  for (const auto& s : r.set.specimens)
  {
    const auto* dem = find_result(r.results.at(s.name), "g_method");
    const auto  path = dem ? artifact(*dem, "force_displacement_csv") : "";
    if (path.empty())
    {
      missing.push_back(s.name + ": " + (dem ? missing_dem(*dem, dem_run::force_displacement_csv)
                                             : "g_method not selected"));
      continue;
    }
    const auto t = read_csv_table(path);
    const auto d = t.values(dem_run::col::displacement), f = t.values(dem_run::col::force);
    for (std::size_t i = 0; i < d.size(); ++i)
      csv << s.name << "," << g9(d[i]) << "," << g9(f[i]) << "\n";
    auto ser  = series(s.name + " DEM", d, f, 1e3, 1e-3);
    ser.color = svg::palette_color(k);
    p.series.push_back(ser);
    svg::Series pm;
    pm.label  = s.name + " test P_max";
    pm.color  = ser.color;
    pm.dashed = true;
    pm.x      = {0, 1e3 * *std::max_element(d.begin(), d.end())};
    pm.y      = {1e-3 * s.Pmax, 1e-3 * s.Pmax};
    p.series.push_back(pm);
    ++k;
  }
  if (p.series.empty())
    return not_computed(id, title, missing.empty() ? "no specimens" : missing.front());
  return drawn_figure(
      id,
      title,
      svg::to_svg(p),
      csv.str(),
      "Force on the loading platens against their displacement in the DEM test of "
      "each specimen; dashed: the peak load P_max of the laboratory test (the specimen "
      "file gives no measured curve)." +
          (missing.empty() ? std::string() : " Not computed: " + missing.front() + "."));
}

// Fig. 4 (Xu et al., Sect. 4.2): the energy books of Eqs. 4-8, the AE rate (events per
// displacement increment) and the loading force against the displacement.
Figure energy_partition_figure(const Specimen& s, const MethodResult& dem)
{
  const std::string id    = "fig4_energy_" + safe(s.name);
  const std::string title = "Fig. 4: energy partitions, AE rate and force, " + s.name;
  const auto        epath = artifact(dem, "energy_csv"), apath = artifact(dem, "ae_events_csv");
  if (epath.empty())
    return not_computed(id, title, missing_dem(dem, dem_run::energy_csv));
  if (apath.empty())
    return not_computed(id, title, missing_dem(dem, dem_run::ae_events_csv));
  const auto e = read_csv_table(epath);
  const auto d = e.values(dem_run::col::displacement);
  if (d.size() < 2)
    return not_computed(id, title, epath + ": fewer than 2 energy samples");
  const int fcol = e.find_column({dem_run::col::force, dem_run::col::force_legacy});
  const struct
  {
    const char* col;
    const char* label;
  } books[] = {{dem_run::col::E_w, "boundary work E_w"},      {dem_run::col::E_c, "contact strain E_c"},
               {dem_run::col::E_b, "bond strain E_b"},        {dem_run::col::E_k, "kinetic E_k"},
               {dem_run::col::E_f, "friction E_f"},           {dem_run::col::E_d, "damping E_d"},
               {dem_run::col::E_s, "E_s + E_d (Eq. 8)"}};
  const double dmax = *std::max_element(d.begin(), d.end());
  // AE: the cumulative count of events against the displacement (a rate's last bins, where the
  // crack runs through, hold ~50 000 events/mm and flatten everything before the peak).
  const auto          ae = read_csv_table(apath);
  auto                ad = ae.values(dem_run::col::displacement);
  std::sort(ad.begin(), ad.end());
  auto cumulative = [&](double x) {
    return static_cast<double>(std::upper_bound(ad.begin(), ad.end(), x) - ad.begin());
  };
  std::vector<double> bx, bcum;
  for (std::size_t i = 0; i < d.size(); ++i)
    bx.push_back(d[i]), bcum.push_back(cumulative(d[i]));
  std::vector<std::string> cols = {dem_run::col::displacement};
  if (fcol >= 0)
    cols.push_back(dem_run::col::force);
  svg::Plot pe, pa, pf;
  for (auto* p : {&pe, &pa, &pf})
  {
    p->width = 900, p->height = 300, p->xmin = 0, p->xmax = 1e3 * dmax;
    p->xlabel = "platen displacement [mm]";
  }
  pe.title  = s.name + ": energy partitions (Eqs. 4-8)";
  pe.ylabel = "energy [J]";
  std::vector<std::vector<double>> colv;
  for (const auto& b : books)
    if (e.find_column({b.col}) >= 0)
    {
      colv.push_back(e.values(b.col));
      cols.push_back(b.col);
      pe.series.push_back(series(b.label, d, colv.back(), 1e3, 1.0));
    }
  if (e.find_column({dem_run::col::E_s}) >= 0 && e.find_column({dem_run::col::E_d}) >= 0)
  {
    const auto res = e.values(dem_run::col::E_s), damp = e.values(dem_run::col::E_d);
    colv.emplace_back();
    for (std::size_t i = 0; i < res.size(); ++i)
      colv.back().push_back(res[i] - damp[i]);
    cols.push_back("E_s_fracture_J");
    pe.series.push_back(series("fracture E_s", d, colv.back(), 1e3, 1.0));
  }
  pa.title  = s.name + ": acoustic emission (" + std::to_string(ad.size()) + " events)";
  pa.ylabel = "cumulative AE events";
  pa.series.push_back(series("AE (broken bonds)", bx, bcum, 1e3, 1.0));
  pa.series.back().color = "#555555";
  pa.ymin = 0;
  pf.title  = s.name + ": loading force";
  pf.ylabel = "force [kN]";
  std::vector<double> f;
  if (fcol >= 0)
  {
    f = e.values(e.columns[fcol]);
    pf.series.push_back(series("DEM force", d, f, 1e3, 1e-3));
    pf.series.back().color = "#000000";
  }
  std::ostringstream csv;
  for (std::size_t c = 0; c < cols.size(); ++c)
    csv << (c ? "," : "") << cols[c];
  csv << ",ae_cumulative_events\n";
  for (std::size_t i = 0; i < d.size(); ++i)
  {
    csv << g9(d[i]);
    if (fcol >= 0)
      csv << "," << g9(f[i]);
    for (const auto& v : colv)
      csv << "," << g9(v[i]);
    csv << "," << g9(bcum[i]) << "\n";
  }
  return drawn_figure(
      id,
      title,
      stack_svgs({svg::to_svg(pe), svg::to_svg(pa), svg::to_svg(pf)}),
      csv.str(),
      "Energy books of the DEM test of " + s.name +
          " (Eqs. 4-8), the cumulative count of AE events (broken bonds) and the force, as in "
          "the paper's Fig. 4. The Eq. 8 residual (E_w less the strain, kinetic, friction and "
          "ejected particles' energies) holds the fracture energy E_s and the damping work E_d; "
          "the G-method (Fig. 7) uses E_s alone, the residual less E_d, drawn here too. "
          "From " +
          epath + " and " + apath + ".");
}

// Fig. 6 (Xu et al., Sect. 4.3): the fracture outline on the crack plane at the six stages.
Figure fracture_outline_figure(const Specimen& s, const MethodResult& dem)
{
  const std::string id    = "fig6_outlines_" + safe(s.name);
  const std::string title = "Fig. 6: fracture outlines at six stages, " + s.name;
  const auto        path  = artifact(dem, "fronts_csv");
  if (path.empty())
    return not_computed(id, title, missing_dem(dem, "gmethod/fronts.csv"));
  const auto               t  = read_csv_table(path);
  const auto               sc = t.column("stage");
  const auto               z = t.values("z_m"), xp = t.values("x_front_pos_m"),
            xn = t.values("x_front_neg_m"), nx = t.values("notch_x_m");
  // Stage names as written ("60% of peak", quoted in the file).
  auto stage = [&](std::size_t i) {
    std::string n = t.text[i][sc];
    if (n.size() >= 2 && n.front() == '"' && n.back() == '"')
      n = n.substr(1, n.size() - 2);
    return n;
  };
  std::vector<std::string> stages;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    if (std::find(stages.begin(), stages.end(), stage(i)) == stages.end())
      stages.push_back(stage(i));
  svg::Plot p;
  p.title        = s.name + ": fracture outline on the crack plane at six stages";
  p.xlabel       = "x along the crack [mm]";
  p.ylabel       = "z through the thickness [mm]";
  p.equal_aspect = true;
  p.width        = 900;
  p.height       = 380;
  p.xmin = -1e3 * s.R, p.xmax = 1e3 * s.R, p.ymin = -0.5e3 * s.B, p.ymax = 0.5e3 * s.B;
  for (std::size_t k = 0; k < stages.size(); ++k)
  {
    svg::Series pos, neg;
    pos.label = stages[k];
    pos.style = neg.style = svg::Series::Style::line_points;
    pos.color = neg.color = svg::palette_color(k);
    for (std::size_t i = 0; i < t.rows.size(); ++i)
      if (stage(i) == stages[k])
      {
        pos.x.push_back(1e3 * xp[i]), pos.y.push_back(1e3 * z[i]);
        neg.x.push_back(1e3 * xn[i]), neg.y.push_back(1e3 * z[i]);
      }
    p.series.push_back(pos);
    p.series.push_back(neg);
  }
  const auto g = meshes::ChevronGeometry::of(s);
  for (double sign : {1.0, -1.0})
  {
    svg::Series n;
    n.label  = sign > 0 ? "notch edge" : "";
    n.color  = "#000000";
    n.dashed = true;
    for (int i = 0; i <= 40; ++i)
    {
      const double zz = -0.5 * s.B + s.B * i / 40.0;
      n.x.push_back(sign * 1e3 * g.notch_half_length(zz)), n.y.push_back(1e3 * zz);
    }
    p.series.push_back(n);
  }
  (void)nx;
  return drawn_figure(
      id,
      title,
      svg::to_svg(p),
      read_text_file(path, "fracture outlines"),
      "Front of the fracture on the crack plane y = 0 (both sides of the centre) at "
      "60, 75, 90, 95 and 100 % of the peak force and at 95 % after it, by the "
      "G-method's outline rule (docs/gmethod.md), as in the paper's Fig. 6; dashed: the "
      "chevron notch edge. From " +
          path + ".");
}

// Fig. 7 (Xu et al., Sect. 4.3, Eqs. 2-3): E_s against A with the regression G = dE_s/dA.
Figure energy_area_figure(const Specimen& s, const MethodResult& dem)
{
  const std::string id    = "fig7_energy_area_" + safe(s.name);
  const std::string title = "Fig. 7: fracture energy against area, " + s.name;
  const auto path = artifact(dem, "energy_area_csv"), jpath = artifact(dem, "gmethod_json");
  if (path.empty() || jpath.empty())
    return not_computed(id, title, missing_dem(dem, "gmethod/energy_area.csv and gmethod.json"));
  const auto t = read_csv_table(path);
  const auto A = t.values("area_m2"), E = t.values("E_s_J");
  const auto j = nlohmann::json::parse(read_text_file(jpath, "G-method summary"));
  svg::Plot  p;
  p.title  = s.name + ": accumulated fracture energy against fracture area";
  p.xlabel = "fracture area A [mm^2]";
  p.ylabel = "fracture energy E_s [J] (less E_d)";
  p.width  = 900;
  p.series.push_back(series("DEM samples", A, E, 1e6, 1.0, svg::Series::Style::points));
  // Every regression group's fit (thin), then the G the method uses (bold): the weighted mean
  // slope drawn through the centroid of the widest group's samples, over that window.
  std::vector<double>   fit(A.size(), nan_v);
  const double          G_used   = j.value("G_J_per_m2", nan_v);
  const auto            groups   = j.value("groups", nlohmann::json::array());
  const nlohmann::json* widest   = nullptr;
  std::string           fit_text = "no regression group", slopes;
  for (const auto& g : groups)
  {
    if (!widest || g.value("n", 0) > widest->value("n", 0))
      widest = &g;
    const double G = g.value("G_J_per_m2", 0.0), c = g.value("intercept_J", 0.0);
    const auto   i0 = std::min<std::size_t>(g.value("first_sample", 0), A.size() - 1);
    const auto   i1 = std::min<std::size_t>(g.value("last_sample", 0), A.size() - 1);
    svg::Series  l;
    l.x     = {1e6 * A[i0], 1e6 * A[i1]};
    l.y     = {c + G * A[i0], c + G * A[i1]};
    l.color = "#9ecae1";
    l.label = &g == &groups.front() ? "fits of the " + std::to_string(groups.size()) + " groups"
                                    : "";
    slopes += (slopes.empty() ? "" : ", ") + format_fixed(G, 1);
    p.series.push_back(l);
  }
  if (widest && std::isfinite(G_used))
  {
    const auto i0 = std::min<std::size_t>(widest->value("first_sample", 0), A.size() - 1);
    const auto i1 = std::min<std::size_t>(widest->value("last_sample", 0), A.size() - 1);
    double     ma = 0, me = 0;
    for (std::size_t i = i0; i <= i1; ++i)
      ma += A[i] / (i1 - i0 + 1), me += E[i] / (i1 - i0 + 1);
    for (std::size_t i = i0; i <= i1; ++i)
      fit[i] = me + G_used * (A[i] - ma);
    svg::Series l;
    l.x      = {1e6 * A[i0], 1e6 * A[i1]};
    l.y      = {fit[i0], fit[i1]};
    l.color  = "#d62728";
    l.label  = "G used: " + format_fixed(G_used, 1) + " J/m^2";
    p.series.push_back(l);
    fit_text = "G = " + format_fixed(G_used, 1) + " J/m^2 +- " +
               format_fixed(j.value("G_standard_uncertainty_J_per_m2", 0.0), 1) +
               " (standard uncertainty, the nested groups taken as fully correlated), the "
               "inverse-variance weighted mean of the groups' slopes, drawn through the centroid "
               "of the widest group's samples (" +
               std::to_string(widest->value("n", 0)) + " samples)";
  }
  if (j.contains("peak"))
  {
    const double pa   = j["peak"].value("area_m2", nan_v);
    const long   step = j["peak"].value("step", -1L);
    const auto   st   = t.values("step");
    for (std::size_t i = 0; i < st.size(); ++i)
      if (static_cast<long>(st[i]) == step)
      {
        svg::Series pk;
        pk.label = "peak force";
        pk.style = svg::Series::Style::points;
        pk.color = "#000000";
        pk.x     = {1e6 * pa};
        pk.y     = {E[i]};
        p.series.push_back(pk);
        break;
      }
  }
  std::ostringstream csv;
  csv << "step,area_m2,E_s_J,G_used_line_E_s_J,G_used_J_per_m2\n";
  const auto st = t.values("step");
  for (std::size_t i = 0; i < A.size(); ++i)
    csv << g9(st[i]) << "," << g9(A[i]) << "," << g9(E[i]) << "," << g9(fit[i]) << ","
        << g9(G_used) << "\n";
  return drawn_figure(
      id,
      title,
      svg::to_svg(p),
      csv.str(),
      "Accumulated fracture energy E_s against the fracture area A in the DEM test of " + s.name +
          " (E_s: the Eq. 8 residual less the damping work E_d); thin: each regression group's "
          "fit around the peak (slopes " + slopes + " J/m^2); bold: the G the method uses, " +
          fit_text + " (Eqs. 2-3; paper's Fig. 7). From " +
          path + ".");
}

} // namespace ccnbd::compare
