// The figures of the comparison report (issue 9), second part: critical fronts (Fig. 9), K along
// the fronts, the speed-accuracy charts, and the list of all figures.
#include "ccnbd/compare/figures.hpp"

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

// Fig. 9 (Xu et al., Sect. 5): the critical fronts of the methods on the crack plane.
Figure critical_fronts_figure(const Specimen& s, const std::map<std::string, MethodResult>& res)
{
  const std::string id    = "fig9_fronts_" + safe(s.name);
  const std::string title = "Fig. 9: critical fronts, " + s.name;
  const auto        g     = meshes::ChevronGeometry::of(s);
  svg::Plot         p;
  p.title        = s.name + ": critical crack fronts on the crack plane (x > 0 side)";
  p.xlabel       = "x along the crack [mm]";
  p.ylabel       = "z through the thickness [mm]";
  p.equal_aspect = true;
  p.width        = 900;
  p.height       = 460;
  p.xmin = 0, p.xmax = 1e3 * s.R, p.ymin = -0.5e3 * s.B, p.ymax = 0.5e3 * s.B;
  std::ostringstream csv;
  csv << "front,x_m,z_m\n";
  std::vector<std::string> notes;
  auto add = [&](const std::string& name, const Polyline& l, const std::string& color) {
    svg::Series ser;
    ser.label = name;
    ser.color = color;
    ser.style = svg::Series::Style::line_points;
    for (std::size_t i = 0; i < l.x.size(); ++i)
    {
      ser.x.push_back(1e3 * l.x[i]), ser.y.push_back(1e3 * l.z[i]);
      csv << "\"" << name << "\"," << g9(l.x[i]) << "," << g9(l.z[i]) << "\n";
    }
    p.series.push_back(ser);
  };
  auto absent = [&](const std::string& name, const std::string& why) {
    svg::Series ser;
    ser.label  = name + ": not computed";
    ser.color  = "#bbbbbb";
    ser.dashed = true;
    p.series.push_back(ser);
    notes.push_back(name + ": not computed (" + why + ")");
  };
  auto why = [&](const std::string& key) {
    const auto* m = find_result(res, key);
    return !m ? key + " not selected" : !m->reason.empty() ? key + ": " + m->reason
                                                            : key + " left no critical_front_csv";
  };
  // STCA: straight front at a_m = alpha_m R over the ligament width b(a_m).
  const auto* stca = find_result(res, "fem_stca");
  if (stca && !artifact(*stca, "critical_front_csv").empty())
    add("STCA at alpha_m (FEM)", read_front_polyline(artifact(*stca, "critical_front_csv")),
        "#1f77b4");
  else if (stca && stca->computed && stca->details.contains("alpha_m"))
  {
    const double a = stca->details["alpha_m"].get<double>() * s.R;
    const double h = g.ligament_half_width(a);
    add("STCA at alpha_m = " + format_fixed(a / s.R, 3) + " (FEM)", Polyline{{a, a}, {-h, h}}, "#1f77b4");
  }
  else
    absent("STCA at alpha_m", why("fem_stca"));
  for (const auto& [key, name, color] :
       {std::tuple<std::string, std::string, std::string>{"g_method", "DEM at peak force",
                                                          "#d62728"},
        {"fem_isok", "iso-K front", "#2ca02c"},
        {"cohesive", "cohesive model at peak", "#9467bd"}})
  {
    const auto* m = find_result(res, key);
    if (m && !artifact(*m, "critical_front_csv").empty())
    {
      // A method may leave a front file that holds no front (e.g. a DEM run whose AE never
      // reached beyond the notch): the figure says so instead of failing the report.
      try
      {
        add(name, read_front_polyline(artifact(*m, "critical_front_csv")), color);
      }
      catch (const InputError& e)
      {
        absent(name, e.what());
      }
    }
    else
      absent(name, why(key));
  }
  if (notes.size() == 4)
  {
    std::string t;
    for (const auto& x : notes)
      t += (t.empty() ? "" : "; ") + x;
    return not_computed(id, title, t);
  }
  svg::Series n;
  n.label  = "notch edge";
  n.color  = "#000000";
  n.dashed = true;
  for (int i = 0; i <= 40; ++i)
  {
    const double zz = -0.5 * s.B + s.B * i / 40.0;
    n.x.push_back(1e3 * g.notch_half_length(zz)), n.y.push_back(1e3 * zz);
  }
  p.series.push_back(n);
  return drawn_figure(
      id,
      title,
      svg::to_svg(p),
      csv.str(),
      "Critical crack fronts of " + s.name +
          " on the crack plane: the straight front of the STCA at the crack length of the "
          "minimum Y*, the DEM front at the peak force (G-method outline), the iso-K front of "
          "the smallest Y*, the cohesive model's front (opening = delta_c) at its peak load; "
          "dashed: the chevron notch edge (paper's Fig. 9a)." +
          (notes.empty() ? std::string()
                         : " " +
                               [&]
                               {
                                 std::string t;
                                 for (const auto& x : notes)
                                   t += x + ". ";
                                 return t;
                               }()));
}

// K along the front at P_max: K(z) = Y*_local(z) P_max / (B sqrt(D)) (Eq. 1, pointwise).
Figure front_K_figure(const Report& r)
{
  const std::string id = "front_K", title = "K along the critical fronts";
  svg::Plot         p;
  p.title  = "Stress intensity along the front at the test's P_max";
  p.xlabel = "z from mid-thickness [mm]";
  p.ylabel = "K [MPa m^0.5]";
  p.width  = 900;
  std::ostringstream csv;
  csv << "specimen,method,alpha,z_m,K_Pa_sqrt_m\n";
  std::vector<std::string> missing;
  for (const auto& s : r.set.specimens)
    for (const auto& m : r.methods)
    {
      const auto& res  = r.results.at(s.name).at(m.key);
      const auto  path = artifact(res, "front_K_csv");
      if (path.empty())
        continue;
      const auto t  = read_csv_table(path);
      const auto z  = t.values("z_m");
      const int  ac = t.find_column({"alpha"});
      const int  yc = t.find_column({"Ystar_local"});
      const int  kc = t.find_column({"K_I_Pa_sqrt_m", "K_J_Pa_sqrt_m", "K_Pa_sqrt_m"});
      if (yc < 0 && kc < 0)
        throw InputError(path + ": no column Ystar_local or K_I_Pa_sqrt_m");
      // The sampled crack length nearest to the method's alpha_m (all rows if none).
      double alpha = nan_v;
      if (ac >= 0)
      {
        const double target = res.details.value("alpha_m", nan_v);
        double       best   = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < t.rows.size(); ++i)
          if (std::isfinite(target) && std::abs(t.at(i, ac) - target) < best)
            best = std::abs(t.at(i, ac) - target), alpha = t.at(i, ac);
      }
      // One curve per front (a curved-front file may hold several in a "front" column).
      const int                fc = t.find_column({"front"});
      std::vector<std::string> fronts;
      for (std::size_t i = 0; i < t.rows.size(); ++i)
        if (const auto n = fc >= 0 ? t.text[i][fc] : std::string();
            std::find(fronts.begin(), fronts.end(), n) == fronts.end())
          fronts.push_back(n);
      for (const auto& front : fronts)
      {
        std::vector<std::pair<double, double>> pts;
        for (std::size_t i = 0; i < t.rows.size(); ++i)
          if ((!std::isfinite(alpha) || t.at(i, ac) == alpha) && (fc < 0 || t.text[i][fc] == front))
            pts.push_back({z[i], yc >= 0 ? t.at(i, yc) * s.Pmax / (s.B * std::sqrt(s.D()))
                                         : t.at(i, kc)});
        std::sort(pts.begin(), pts.end());
        // Colour by specimen, line style by method, a short name for people in the legend.
        svg::Series ser;
        const auto  si = static_cast<std::size_t>(&s - r.set.specimens.data());
        const std::string who = m.key == "fem_stca"     ? "STCA"
                                : m.key == "fem_curved" ? "DEM front"
                                : m.key == "fem_isok"   ? "iso-K"
                                : m.key == "cohesive"   ? "cohesive"
                                                        : m.key;
        // The legend has room for ~18 characters: the front's own name goes to the CSV only.
        ser.label  = s.name + " " + who + (fronts.size() > 1 ? " " + std::to_string(&front - fronts.data() + 1) : "");
        ser.color  = svg::palette_color(si);
        ser.dashed = m.key != "fem_stca";
        ser.style  = m.key == "fem_isok" ? svg::Series::Style::line_points : svg::Series::Style::line;
        for (const auto& [zz, k] : pts)
        {
          ser.x.push_back(1e3 * zz), ser.y.push_back(1e-6 * k);
          csv << s.name << "," << m.key << (front.empty() ? "" : " " + front) << "," << g9(alpha)
              << "," << g9(zz) << "," << g9(k) << "\n";
        }
        p.series.push_back(ser);
      }
    }
  if (p.series.empty())
  {
    std::string why = "no method left K along a front";
    for (const auto& s : r.set.specimens)
      if (const auto* f = find_result(r.results.at(s.name), "fem_stca"); f && !f->reason.empty())
        return not_computed(id, title, why + " (fem_stca: " + f->reason + ")");
    return not_computed(id, title, why + " (fem_stca not selected)");
  }
  return drawn_figure(
      id,
      title,
      svg::to_svg(p),
      csv.str(),
      "Stress intensity along the crack front (from J, 1/8 model: mid-thickness z = 0 "
      "to the ligament edge) at the crack length sampled nearest to each method's "
      "critical alpha_m, scaled to the test's P_max: K = Y*_local P_max/(B sqrt(D)). "
      "Colour: the specimen; solid: the straight front (STCA), dashed: the curved fronts "
      "(points: iso-K). A front with constant K is iso-K; the STCA front is not.");
}

std::vector<Figure> report_figures(const Report& r, const FigureInputs& in)
{
  std::vector<Figure> f;
  f.push_back(force_displacement_figure(r));
  bool any_dem = false;
  for (const auto& s : r.set.specimens)
    if (const auto* dem = find_result(r.results.at(s.name), "g_method"))
    {
      any_dem = true;
      f.push_back(energy_partition_figure(s, *dem));
      f.push_back(fracture_outline_figure(s, *dem));
      f.push_back(energy_area_figure(s, *dem));
    }
  if (!any_dem)
    for (const auto& [id, title] :
         {std::pair<std::string, std::string>{"fig4_energy", "Fig. 4: energy partitions"},
          {"fig6_outlines", "Fig. 6: fracture outlines"},
          {"fig7_energy_area", "Fig. 7: fracture energy against area"}})
      f.push_back(not_computed(id, title, "method g_method not selected (--methods)"));
  for (const auto& s : r.set.specimens)
    f.push_back(critical_fronts_figure(s, r.results.at(s.name)));
  f.push_back(front_K_figure(r));
  f.push_back(fem_convergence_figure(in.fem_convergence_csv));
  // The study is of C-8: its reference lines are the SCB value and the paper's C-8 G-method K_IC.
  std::vector<std::pair<double, std::string>> refs;
  if (r.reference_kic > 0)
    refs.push_back({r.reference_kic, "SCB"});
  for (const auto& s : r.set.specimens)
    if (const auto it = s.kic_published.find("g_method"); s.name == "C-8" && it != s.kic_published.end())
      refs.push_back({it->second, "paper G, C-8"});
  f.push_back(dem_resolution_figure(in.dem_resolution_csv, refs));
  return f;
}
} // namespace ccnbd::compare
