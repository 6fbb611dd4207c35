#include "ccnbd/pipeline/ystar_study.hpp"

#include "ccnbd/core/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace ccnbd::pipeline
{
MeshStudy ystar_mesh_study(const Specimen&     s,
                           const ParameterSet& fp,
                           const ParameterSet& mp,
                           int                 n_levels,
                           const std::string&  workdir)
{
  MeshStudy    st;
  const double hf0 = mp.real("mesh.h_front"), hg0 = mp.real("mesh.h_global");
  for (int k = 0; k < n_levels; ++k)
  {
    ParameterSet m = mp;
    m.set("mesh.h_front", std::to_string(hf0 / std::pow(1.3, k)));
    m.set("mesh.h_global", std::to_string(hg0 / std::pow(1.3, k)));
    st.runs.push_back(fem::compute_ystar(
        s, fp, m, (std::filesystem::path(workdir) / ("level" + std::to_string(k))).string()));
  }
  const double fine                = st.runs.back().minima[0].ymin;
  st.cheapest_within_half_percent = n_levels - 1;
  for (int k = 0; k < n_levels; ++k)
  {
    const auto&    r = st.runs[k];
    MeshStudyLevel L;
    L.level    = k;
    L.h_front  = hf0 / std::pow(1.3, k);
    L.h_global = hg0 / std::pow(1.3, k);
    for (const auto& p : r.curve)
      L.max_dofs = std::max(L.max_dofs, p.n_dofs);
    L.wall_s          = r.wall_s;
    L.ymin_energy     = r.minima[0].ymin;
    L.error_vs_finest = r.minima[0].ymin / fine - 1;
    L.ymin_mid        = r.minima[1].ymin;
    L.ymin_meanK      = r.minima[2].ymin;
    L.ymin_compliance = r.minima[3].ymin;
    if (k < st.cheapest_within_half_percent && std::abs(L.error_vs_finest) <= 0.005 &&
        st.cheapest_within_half_percent == n_levels - 1)
      st.cheapest_within_half_percent = k;
    st.levels.push_back(L);
  }
  return st;
}

std::string MeshStudy::csv() const
{
  std::ostringstream csv;
  csv << "level,h_front_m,h_global_m,max_dofs,wall_s,ymin_energy,error_vs_finest,ymin_mid,"
         "ymin_meanK,ymin_compliance\n";
  for (const auto& L : levels)
    csv << L.level << "," << L.h_front << "," << L.h_global << "," << L.max_dofs << ","
        << L.wall_s << "," << L.ymin_energy << "," << L.error_vs_finest << "," << L.ymin_mid
        << "," << L.ymin_meanK << "," << L.ymin_compliance << "\n";
  return csv.str();
}

nlohmann::json MeshStudy::json() const
{
  nlohmann::json j;
  for (const auto& L : levels)
    j["levels"].push_back({{"level", L.level},
                           {"h_front_m", L.h_front},
                           {"max_dofs", L.max_dofs},
                           {"wall_s", L.wall_s},
                           {"ymin_energy", L.ymin_energy},
                           {"error_vs_finest", L.error_vs_finest}});
  j["cheapest_level_within_0.5_percent"] = cheapest_within_half_percent;
  return j;
}

std::string MeshStudy::svg(const std::string& specimen) const
{
  svg::Plot   chart;
  svg::Series err;
  chart.title  = specimen + ": |error of Y*_min| against the finest level vs wall time";
  chart.xlabel = "wall time of the sweep [s]";
  chart.ylabel = "|Y*_min / Y*_min(finest) - 1| [%]";
  err.label    = "energy-averaged Y*_min";
  err.style    = svg::Series::Style::line_points;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k)
  {
    err.x.push_back(levels[k].wall_s);
    err.y.push_back(100 * std::abs(levels[k].error_vs_finest));
  }
  chart.series.push_back(err);
  return svg::to_svg(chart);
}
} // namespace ccnbd::pipeline
