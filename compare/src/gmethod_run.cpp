#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/core/dem_run_contract.hpp"

#include "ccnbd/compare/kic.hpp"
#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/png.hpp"
#include "ccnbd/core/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace ccnbd::compare
{
namespace
{
int require(const CsvTable& t, const std::vector<std::string>& names)
{
  const int c = t.find_column(names);
  if (c < 0)
    t.column(names.front()); // throws, naming the columns the file has
  return c;
}
} // namespace

std::vector<AeEvent> read_ae_events(const std::string& path)
{
  const auto t  = read_csv_table(path);
  const int  cs = require(t, {dem_run::col::step}), cx = require(t, {dem_run::col::x}), cy = require(t, {dem_run::col::y}),
            cz = require(t, {dem_run::col::z});
  const int            ce = t.find_column({dem_run::col::energy}); // optional
  std::vector<AeEvent> ev;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    ev.push_back({static_cast<long>(t.at(i, cs)), t.at(i, cx), t.at(i, cy), t.at(i, cz),
                  ce >= 0 ? t.at(i, ce) : 0.0});
  return ev;
}

std::vector<EnergySample> read_energy_samples(const std::string& path,
                                              const std::string& force_path,
                                              bool               subtract_damping)
{
  const auto t  = read_csv_table(path);
  const int  cs = require(t, {dem_run::col::step});
  int        cf = t.find_column({dem_run::col::force, dem_run::col::force_legacy});
  // Forces from a separate force-displacement table, by step.
  std::vector<std::pair<long, double>> forces;
  if (cf < 0)
  {
    if (force_path.empty())
      require(t, {dem_run::col::force}); // throws
    const auto f  = read_csv_table(force_path);
    const int  fs = require(f, {dem_run::col::step}), ff = require(f, {dem_run::col::force, dem_run::col::force_legacy});
    for (std::size_t i = 0; i < f.rows.size(); ++i)
      forces.emplace_back(static_cast<long>(f.at(i, fs)), f.at(i, ff));
    std::stable_sort(forces.begin(), forces.end());
    if (forces.empty())
      throw InputError(force_path + ": no rows");
  }
  const auto force_at = [&](long step) {
    auto it = std::upper_bound(forces.begin(), forces.end(),
                               std::make_pair(step, std::numeric_limits<double>::infinity()));
    return it == forces.begin() ? forces.front().second : std::prev(it)->second;
  };
  const int  ces = t.find_column({dem_run::col::E_s, dem_run::col::E_s_legacy});
  std::vector<int> parts;
  if (ces < 0)
    for (const char* n : {dem_run::col::E_w, dem_run::col::E_c, dem_run::col::E_b, dem_run::col::E_k, dem_run::col::E_f})
      parts.push_back(require(t, {n}));
  const int cd = subtract_damping ? t.find_column({dem_run::col::E_d}) : -1;
  std::vector<EnergySample> s;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
  {
    EnergySample e;
    e.step            = static_cast<long>(t.at(i, cs));
    e.force           = cf >= 0 ? t.at(i, cf) : force_at(e.step);
    e.fracture_energy = ces >= 0 ? t.at(i, ces)
                                 : t.at(i, parts[0]) - (t.at(i, parts[1]) + t.at(i, parts[2]) +
                                                        t.at(i, parts[3]) + t.at(i, parts[4]));
    if (cd >= 0)
      e.fracture_energy -= t.at(i, cd);
    s.push_back(e);
  }
  return s;
}

// The straight front of the same crack area (ChevronGeometry::straight_front_for_area).
double equivalent_straight_front(const meshes::ChevronGeometry& g, double A)
{
  return g.straight_front_for_area(A);
}

// Sect. 3-4.3: the area follows the AE outline at every energy sample; G is the slope of E_s
// against that area around the peak (Table 3); K_IC by Eq. 3.
GMethodReport run_gmethod(std::vector<AeEvent>           events,
                          std::vector<EnergySample>      samples,
                          const meshes::ChevronGeometry& g,
                          const GMethodOptions&          opt)
{
  if (!(opt.E > 0) || !(opt.nu > -1 && opt.nu < 0.5))
    throw InputError("G-method: need E > 0 (got " + std::to_string(opt.E) +
                     " Pa) and -1 < nu < 0.5 (got " + std::to_string(opt.nu) + ")");
  GMethodReport r;
  r.n_events = events.size();
  std::stable_sort(events.begin(), events.end(),
                   [](const AeEvent& a, const AeEvent& b) { return a.step < b.step; });
  std::stable_sort(samples.begin(), samples.end(),
                   [](const EnergySample& a, const EnergySample& b) { return a.step < b.step; });
  if (events.size() < static_cast<std::size_t>(opt.min_events))
    r.warnings.push_back("too few AE events: " + std::to_string(events.size()) + " (fewer than " +
                         std::to_string(opt.min_events) + "); the outline is unreliable");
  // The spacing of events on the crack does not change as it grows (each bond across the
  // plane breaks once), so the gap G of the outline rule is taken once, from all events, and
  // kept for every sample: the outline then only grows with the events.
  OutlineRule rule = opt.rule;
  if (rule.max_gap <= 0)
    rule.max_gap = detect_outline(events, g, opt.rule).max_gap;
  r.max_gap = rule.max_gap;
  std::vector<AeEvent> upto;
  std::size_t          next = 0;
  std::vector<Outline> outlines;
  double               area_max = 0;
  for (auto& s : samples)
  {
    while (next < events.size() && events[next].step <= s.step)
      upto.push_back(events[next++]);
    outlines.push_back(detect_outline(upto, g, rule));
    const double a = outlines.back().cracked_area;
    // A crack does not heal: the area is the running maximum of the outline's area.
    if (a < area_max)
    {
      ++r.area_decreases;
      r.max_area_drop = std::max(r.max_area_drop, 1.0 - a / area_max);
    }
    area_max = std::max(area_max, a);
    s.area   = area_max;
  }
  if (r.max_area_drop > 0.02)
    r.warnings.push_back("the outline area fell " + std::to_string(r.area_decreases) +
                         " times as events arrived (at most by " +
                         std::to_string(100 * r.max_area_drop) +
                         " %); the running maximum is used");
  r.samples    = samples;
  r.regression = regress_energy_area(samples, opt.n_groups, opt.min_half_width, opt.max_fraction);
  r.warnings.insert(r.warnings.end(), r.regression.warnings.begin(), r.regression.warnings.end());
  if (!r.regression.groups.empty())
  {
    r.kic_plane_strain =
      kic_from_energy_release_rate(std::max(0.0, r.regression.G_mean), opt.E, opt.nu,
                                   Condition::plane_strain);
    r.kic_plane_stress =
      kic_from_energy_release_rate(std::max(0.0, r.regression.G_mean), opt.E, opt.nu,
                                   Condition::plane_stress);
    if (r.regression.G_mean <= 0)
      r.warnings.push_back("G <= 0: the fracture energy does not grow with the area");
  }
  // The six stages of Fig. 5/6.
  if (!samples.empty())
  {
    const int    peak = r.regression.peak_index;
    const double pmax = samples[peak].force;
    for (double frac : {0.60, 0.75, 0.90, 0.95})
    {
      Stage st;
      st.name = std::to_string(static_cast<int>(std::lround(100 * frac))) + "% of peak";
      for (int i = 0; i <= peak; ++i)
        if (samples[i].force >= frac * pmax)
        {
          st.sample = i;
          break;
        }
      r.stages.push_back(st);
    }
    r.stages.push_back({"peak", peak, {}});
    Stage post{"post-peak 95%", -1, {}};
    for (int i = peak; i < static_cast<int>(samples.size()); ++i)
      if (samples[i].force <= 0.95 * pmax)
      {
        post.sample = i;
        break;
      }
    r.stages.push_back(post);
    const long peak_step = samples[peak].step;
    r.events_to_peak     = static_cast<std::size_t>(
      std::count_if(events.begin(), events.end(),
                    [&](const AeEvent& e) { return e.step <= peak_step; }));
    r.peak_alpha_equivalent =
      equivalent_straight_front(g, 0.5 * samples[peak].area) / g.R;
    if (r.events_to_peak < static_cast<std::size_t>(opt.min_events))
      r.warnings.push_back("too few AE events up to the peak: " +
                           std::to_string(r.events_to_peak) + " (fewer than " +
                           std::to_string(opt.min_events) +
                           "); the critical front at the peak is unreliable");
    for (auto& st : r.stages)
      if (st.sample >= 0)
        st.outline = outlines[st.sample];
      else
        r.warnings.push_back("stage '" + st.name + "' not reached by the run");
  }
  return r;
}

nlohmann::json to_json(const GMethodReport& r, const GMethodOptions& o)
{
  nlohmann::json j;
  j["method"] = "G-method (Xu et al., Sect. 3 and 4.3): G = dE_s/dA around the peak force, "
                "K_IC = sqrt(G E/(1-nu^2)) (plane strain) or sqrt(G E) (plane stress), Eq. 3";
  j["outline_rule"] = {{"description",
                        "per thickness slice and side: events connected to the notch edge by gaps "
                        "<= gap_factor x median spacing; front x_f = x_b + (1-b)/(b-a)(x_b-x_a) "
                        "from the a- and b-quantiles of |x|; area integrates max(0, x_f - n(z))"},
                       {"slices", o.rule.slices},
                       {"quantile_a", o.rule.quantile_lo},
                       {"quantile_b", o.rule.quantile},
                       {"min_events", o.rule.min_events},
                       {"gap_factor", o.rule.gap_factor},
                       {"notch_area", "excluded: the area is the newly cracked area"}};
  j["energy"] = o.subtract_damping
                  ? "E_s = E_w - (E_c + E_b + E_k + E_f + E_d): Eq. 8 less the damping work E_d"
                  : "E_s = E_w - (E_c + E_b + E_k + E_f): Eq. 8";
  j["n_events"]      = r.n_events;
  j["outline_max_gap_m"] = r.max_gap;
  j["raw_area_decreases"] = r.area_decreases;
  j["raw_area_max_relative_drop"] = r.max_area_drop;
  j["E_Pa"]          = o.E;
  j["nu"]            = o.nu;
  j["elastic_source"] = o.elastic_source;
  auto& groups       = j["groups"];
  groups             = nlohmann::json::array();
  for (const auto& g : r.regression.groups)
    groups.push_back({{"group", g.index},
                      {"first_sample", g.first},
                      {"last_sample", g.last},
                      {"n", g.fit.n},
                      {"G_J_per_m2", g.fit.slope},
                      {"G_standard_error_J_per_m2", g.fit.slope_se},
                      {"intercept_J", g.fit.intercept},
                      {"R2", g.fit.r2},
                      {"F", g.fit.f_stat},
                      {"p", g.fit.p_value},
                      {"residual_variance_J2", g.fit.variance}});
  j["G_J_per_m2"]                = r.regression.G_mean;
  j["G_sd_over_groups_J_per_m2"] = r.regression.G_sd;
  j["G_unweighted_mean_J_per_m2"] = r.regression.G_unweighted;
  j["G_standard_uncertainty_J_per_m2"] = r.regression.G_se;
  j["G_uncertainty_rule"] =
      "the groups' windows are nested, so their slopes are taken as fully correlated: "
      "sum w_k se_k / sum w_k with the weights of G";
  j["G_combination"] = "inverse-variance (1/se^2) weighted mean of the groups' slopes";
  j["kic_plane_strain_Pa_sqrt_m"] = r.kic_plane_strain;
  j["kic_plane_stress_Pa_sqrt_m"] = r.kic_plane_stress;
  if (!r.samples.empty())
  {
    const auto& pk             = r.samples[r.regression.peak_index];
    j["peak"] = {{"step", pk.step},
                 {"force_N", pk.force},
                 {"area_m2", pk.area},
                 {"events_up_to_peak", r.events_to_peak},
                 {"alpha_equivalent", r.peak_alpha_equivalent},
                 {"alpha_equivalent_rule",
                  "a/R of the straight front whose one-side ligament area is half the fracture "
                  "area at the peak, area_m2 (a0/R: nothing cracked)"}};
  }
  auto& st = j["stages"];
  st       = nlohmann::json::array();
  for (const auto& s : r.stages)
    st.push_back({{"stage", s.name},
                  {"sample", s.sample},
                  {"step", s.sample >= 0 ? r.samples[s.sample].step : -1},
                  {"area_m2", s.outline.cracked_area}});
  if (!o.resolution.is_null())
  {
    j["resolution"] = o.resolution;
    const double cut = o.resolution.value("G_clean_cut_J_per_m2", 0.0);
    if (cut > 0)
      j["resolution"]["G_over_G_clean_cut"] = r.regression.G_mean / cut;
  }
  j["warnings"] = r.warnings;
  return j;
}

void write_gmethod_outputs(const GMethodReport&           r,
                           const GMethodOptions&          o,
                           const meshes::ChevronGeometry& g,
                           const std::string&             dir,
                           const std::string&             command_line)
{
  write_file_atomic(dem_run::path(dir, dem_run::energy_area_csv), [&](std::ostream& os) {
    os << "step,force_N,area_m2,E_s_J\n";
    char b[160];
    for (const auto& s : r.samples)
    {
      std::snprintf(b, sizeof b, "%ld,%.9g,%.9g,%.9g\n", s.step, s.force, s.area, s.fracture_energy);
      os << b;
    }
  });
  write_file_atomic(dem_run::path(dir, dem_run::fronts_csv), [&](std::ostream& os) {
    os << "# fracture outline at the paper's six stages; x of the front on both sides\n"
          "stage,step,z_m,x_front_pos_m,x_front_neg_m,notch_x_m,events_pos,events_neg\n";
    for (const auto& s : r.stages)
      for (std::size_t k = 0; k < s.outline.z.size(); ++k)
        os << '"' << s.name << "\"," << r.samples[s.sample].step << "," << s.outline.z[k] << ","
           << s.outline.front_pos[k] << "," << -s.outline.front_neg[k] << ","
           << g.notch_half_length(s.outline.z[k]) << "," << s.outline.events_pos[k] << ","
           << s.outline.events_neg[k] << "\n";
  });
  // The critical front at the peak as a polyline in the crack plane: the mean of the two sides'
  // fronts per slice (symmetric_outline), as the FEM models equal cracks on both sides, over the
  // longest run of adjacent cracked slices (critical_front_outline).
  for (const auto& s : r.stages)
    if (s.name == "peak" && s.sample >= 0)
      write_file_atomic(dem_run::path(dir, dem_run::critical_front_csv), [&](std::ostream& os) {
        os << "# critical front at peak force (G-method outline, mean of the +x and -x sides' "
              "fronts per slice, longest run of adjacent cracked slices),\n# crack plane y = 0, from notch edge to notch edge\nx_m,z_m\n";
        for (const auto& p : front_polyline(critical_front_outline(s.outline, g), g, +1))
          os << p[0] << "," << p[1] << "\n";
      });
  // Fig. 6: the outlines, in mm, over the notch.
  svg::Plot fig6;
  fig6.title        = "Fracture outlines at six stages (G-method)";
  fig6.xlabel       = "x, cracking direction [mm]";
  fig6.ylabel       = "z, through the thickness [mm]";
  fig6.equal_aspect = true;
  fig6.width        = 900;
  fig6.height       = 520;
  svg::Series notch{"notch edge", {}, {}, svg::Series::Style::line, "#000000", true};
  svg::Series notch2{"", {}, {}, svg::Series::Style::line, "#000000", true};
  for (int k = 0; k <= 60; ++k)
  {
    const double z = -0.5 * g.B + g.B * k / 60.0;
    notch.x.push_back(1e3 * g.notch_half_length(z));
    notch.y.push_back(1e3 * z);
    notch2.x.push_back(-1e3 * g.notch_half_length(z));
    notch2.y.push_back(1e3 * z);
  }
  fig6.series.push_back(notch);
  fig6.series.push_back(notch2);
  std::size_t stage_number = 0;
  for (const auto& s : r.stages)
  {
    if (s.sample < 0)
      continue;
    const std::string color = svg::palette_color(stage_number++);
    for (int side : {+1, -1})
    {
      svg::Series line{side > 0 ? s.name : "", {}, {}, svg::Series::Style::line_points, color,
                       false};
      for (const auto& p : front_polyline(s.outline, g, side))
      {
        line.x.push_back(1e3 * p[0]);
        line.y.push_back(1e3 * p[1]);
      }
      fig6.series.push_back(line);
    }
  }
  write_file_atomic(dir + "/fronts.svg", svg::to_svg(fig6));
  // Fig. 7: energy against area with the regression line of the widest group.
  svg::Plot fig7;
  fig7.title  = "Accumulated fracture energy against fracture area";
  fig7.xlabel = "fracture area [mm^2]";
  fig7.ylabel = "E_s [mJ]";
  svg::Series data{"DEM", {}, {}, svg::Series::Style::points, "", false};
  for (const auto& s : r.samples)
  {
    data.x.push_back(1e6 * s.area);
    data.y.push_back(1e3 * s.fracture_energy);
  }
  fig7.series.push_back(data);
  if (!r.regression.groups.empty())
  {
    const auto& w = r.regression.groups.back();
    svg::Series fit{"fit, group " + std::to_string(w.index) + ": G = " +
                      std::to_string(static_cast<int>(std::lround(w.fit.slope))) + " J/m^2",
                    {}, {}, svg::Series::Style::line, "#d62728", true};
    for (int i : {w.first, w.last})
    {
      fit.x.push_back(1e6 * r.samples[i].area);
      fit.y.push_back(1e3 * (w.fit.slope * r.samples[i].area + w.fit.intercept));
    }
    fig7.series.push_back(fit);
  }
  write_file_atomic(dir + "/energy_area.svg", svg::to_svg(fig7));
  if (have_svg_to_png()) // PNG copies of Figs. 6 and 7 for people
    for (const char* f : {"/fronts.svg", "/energy_area.svg"})
      png_from_svg(dir + f);
  write_json_summary(dem_run::path(dir, dem_run::gmethod_json), to_json(r, o), command_line);
}
} // namespace ccnbd::compare
