// ccnbd front ystar | stages | isok: Y* for curved crack fronts (front_commands.hpp).
#include "commands.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "front_commands.hpp"

#include "ccnbd/core/png.hpp"
#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/format.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/core/svg_plot.hpp"
#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/fem/isok.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace ccnbd::cli
{
namespace
{
namespace fs = std::filesystem;

struct Context
{
  Specimen     specimen;
  ParameterSet fp = fem::isok_parameters();
  ParameterSet mp = fem::ystar_mesh_parameters(); // the STCA sweep's default level
};

Context load(const FrontArgs& a, bool with_isok)
{
  Context c;
  if (!with_isok)
    c.fp = fem::curved_front_parameters();
  if (!a.params.empty())
    c.fp.parse_file(a.params);
  if (!a.mesh_params.empty())
    c.mp.parse_file(a.mesh_params);
  apply_key_values(a.sets, c.fp, c.mp, "--set", "mesh.h_front=0.5e-3");
  const auto  set = read_specimens(a.specimens);
  c.specimen = a.specimen.empty() && set.specimens.size() == 1
                   ? set.specimens.front()
                   : set.find(a.specimen, "--specimen");
  return c;
}

void write_svg(const std::string& path, const std::string& svg)
{
  write_file_atomic(path, svg);
  if (have_svg_to_png())
    png_from_svg(path);
}

/// The ligament (notch edges) and the given fronts in the crack plane, mm (paper Fig. 9).
svg::Plot ligament_plot(const meshes::ChevronGeometry&                        g,
                        const std::vector<std::pair<std::string, std::vector<fem::Point2>>>& fr,
                        const std::string&                                    title)
{
  svg::Plot p;
  p.title        = title;
  p.xlabel       = "x, cracking direction [mm]";
  p.ylabel       = "z, through the thickness [mm]";
  p.equal_aspect = true;
  svg::Series edge{"saw-cut edge (notch)", {}, {}, svg::Series::Style::line, "#000000", true};
  for (int k = 0; k <= 80; ++k)
  {
    const double z = -0.5 * g.B + g.B * k / 80.0;
    edge.x.push_back(1e3 * g.notch_half_length(z));
    edge.y.push_back(1e3 * z);
  }
  p.series.push_back(edge);
  for (const auto& [name, f] : fr)
  {
    svg::Series s;
    s.label = name;
    s.style = svg::Series::Style::line_points;
    for (const auto& q : f)
    {
      s.x.push_back(1e3 * q[0]);
      s.y.push_back(1e3 * q[1]);
    }
    p.series.push_back(s);
  }
  return p;
}

/// Y*_local = B sqrt(D)/P K_J against z along each front.
svg::Plot k_plot(const std::vector<fem::CurvedFrontResult>& rs, double scale, const std::string& t)
{
  svg::Plot p;
  p.title  = t;
  p.xlabel = "z [mm]";
  p.ylabel = "local Y* = K_J B sqrt(D)/P";
  for (const auto& r : rs)
  {
    svg::Series s;
    s.label = r.name + " (" + meshes::to_string(r.model) + ")";
    s.style = svg::Series::Style::line_points;
    for (const auto& q : r.eval.points)
    {
      s.x.push_back(1e3 * q.x[2]);
      s.y.push_back(scale * q.K_J);
    }
    p.series.push_back(s);
  }
  return p;
}

/// The full-thickness polyline of a 1/8-model front (z >= 0 half mirrored).
std::vector<fem::Point2> mirrored(const std::vector<fem::Point2>& half)
{
  std::vector<fem::Point2> f;
  for (std::size_t k = half.size(); k-- > 1;)
    f.push_back({half[k][0], -half[k][1]});
  f.insert(f.end(), half.begin(), half.end());
  return f;
}

std::vector<fem::Point2> straight_front(const meshes::ChevronGeometry& g, double a)
{
  const double zb = g.ligament_half_width(a);
  return {{a, -zb}, {a, 0.0}, {a, zb}};
}

double kic_of(const Specimen& s, double Y) { return s.Pmax / (s.B * std::sqrt(s.D())) * Y; }
} // namespace

void run_front_ystar(const FrontArgs& a, const std::string& front_csv, const std::string& cmd)
{
  fem::ensure_mpi();
  auto       c     = load(a, false);
  const auto front = meshes::read_front_csv(front_csv);
  const auto setup =
    fem::curved_front_setup(c.specimen, c.fp, c.mp, (fs::path(a.out) / "meshes").string());
  const auto r = fem::curved_front_ystar(setup, front, "front", front_csv);
  if (fem::mpi_rank() != 0)
    return;
  auto j          = fem::to_json(r);
  j["specimen"]   = c.specimen.name;
  j["kic_Pa_sqrt_m"] = {{"formula", "K_IC = P_max/(B sqrt(D)) Y*_energy (paper Eq. 1)"},
                        {"P_max_N", c.specimen.Pmax},
                        {"value", kic_of(c.specimen, r.Y_energy)}};
  write_json_summary((fs::path(a.out) / "front_ystar.json").string(), j, cmd);
  write_file_atomic((fs::path(a.out) / "front_K.csv").string(), fem::front_K_csv({r}, setup.scale));
  write_file_atomic((fs::path(a.out) / "parameters.toml").string(),
                    c.fp.to_string() + "\n" + c.mp.to_string());
  write_svg((fs::path(a.out) / "front.svg").string(),
            svg::to_svg(ligament_plot(setup.geometry, {{front_csv, r.front}},
                                      c.specimen.name + ": front on the ligament")));
  write_svg((fs::path(a.out) / "front_K.svg").string(),
            svg::to_svg(k_plot({r}, setup.scale, c.specimen.name + ": K along the front")));
  std::cout << c.specimen.name << ": curved front (" << meshes::to_string(r.model)
            << " model), area " << format_fixed(r.area_ligament * 1e6, 2) << " mm^2 (alpha_eq "
            << format_fixed(r.alpha_equivalent, 4) << "): Y*_energy = " << format_fixed(r.Y_energy, 4)
            << ", mid-thickness " << format_fixed(r.Y_mid, 4) << ", mean K_I " << format_fixed(r.Y_meanK, 4)
            << ", K non-uniformity " << format_fixed(100 * r.K_nonuniformity, 1) << " %; "
            << r.eval.stats.n_dofs << " DoFs, " << format_fixed(r.wall_s, 1) << " s\n";
}

void run_front_stages(const FrontArgs& a, const std::string& dir, const std::string& cmd)
{
  fem::ensure_mpi();
  auto       c     = load(a, false);
  const auto setup =
    fem::curved_front_setup(c.specimen, c.fp, c.mp, (fs::path(a.out) / "meshes").string());
  const auto& g   = setup.geometry;
  const auto  tab = read_csv_table((fs::path(dir) / "fronts.csv").string());
  const auto  ci = tab.column("stage"), cz = tab.column("z_m"), cx = tab.column("x_front_pos_m"),
             ce = tab.column("events_pos");
  std::vector<std::string>                               order;
  std::map<std::string, std::vector<std::array<double, 3>>> rows; // z, x, events
  for (std::size_t i = 0; i < tab.rows.size(); ++i)
  {
    std::string name = tab.text[i][ci];
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = name.substr(1, name.size() - 2);
    if (!rows.count(name))
      order.push_back(name);
    rows[name].push_back({tab.at(i, cz), tab.at(i, cx), tab.at(i, ce)});
  }
  nlohmann::json                 j;
  std::vector<fem::CurvedFrontResult> done;
  std::ostringstream             csv;
  csv << "stage,status,area_ligament_m2,alpha_equivalent,Y_energy,Y_mid,Y_meanK,model,"
         "K_nonuniformity,message\n";
  svg::Plot ya;
  ya.title  = c.specimen.name + ": Y* of the DEM stage fronts against the crack area";
  ya.xlabel = "cracked ligament area, one side [mm^2]";
  ya.ylabel = "Y* (energy-averaged)";
  svg::Series ys{"DEM stage fronts", {}, {}, svg::Series::Style::points};
  std::vector<std::pair<std::string, std::vector<fem::Point2>>> shapes;
  double                                                    y_curved = 0;
  for (const auto& name : order)
  {
    // the polyline as compare/ builds critical_front.csv: slices with events ahead of the notch
    std::vector<fem::Point2> f;
    for (const auto& r : rows[name])
      if (r[2] > 0 && r[1] > g.notch_half_length(r[0]) + 1e-4 * g.R) // (the mesher's snap)
      {
        if (f.empty() && -g.ligament_half_width(r[1]) < r[0])
          f.push_back({r[1], -g.ligament_half_width(r[1])});
        f.push_back({r[1], r[0]});
      }
    if (!f.empty() && g.ligament_half_width(f.back()[0]) > f.back()[1])
      f.push_back({f.back()[0], g.ligament_half_width(f.back()[0])});
    nlohmann::json e = {{"stage", name}};
    std::string    status = "computed", message;
    try
    {
      if (f.size() < 2)
        throw InputError("no front: fewer than 2 slices cracked beyond the notch");
      std::string tag = name;
      for (auto& ch : tag)
        if (!std::isalnum(static_cast<unsigned char>(ch)))
          ch = '_';
      auto r = fem::curved_front_ystar(setup, f, "stage_" + tag, dir + "/fronts.csv " + name);
      r.name = name;
      e.update(fem::to_json(r));
      csv << '"' << name << "\",computed," << r.area_ligament << "," << r.alpha_equivalent << ","
          << r.Y_energy << "," << r.Y_mid << "," << r.Y_meanK << "," << meshes::to_string(r.model)
          << "," << r.K_nonuniformity << ",\n";
      ys.x.push_back(1e6 * r.area_ligament);
      ys.y.push_back(r.Y_energy);
      shapes.push_back({name, r.front});
      if (name == "peak")
        y_curved = r.Y_energy;
      done.push_back(r);
    }
    catch (const InputError& err)
    {
      status  = "not computed";
      message = err.what();
      log::warning("front stages: stage '" + name + "' not computed: " + message);
      csv << '"' << name << "\",not computed,,,,,,,,\"" << message << "\"\n";
      if (f.size() >= 2)
        shapes.push_back({name + " (not computed)", f});
    }
    e["status"] = status;
    if (!message.empty())
      e["message"] = message;
    j["stages"].push_back(e);
  }
  ya.series.push_back(ys);
  if (fem::mpi_rank() != 0)
    return;
  j["specimen"] = c.specimen.name;
  j["gmethod_dir"] = dir;
  if (y_curved > 0)
    j["critical"] = {{"Y_curved", y_curved},
                     {"P_max_N", c.specimen.Pmax},
                     {"kic_Pa_sqrt_m", kic_of(c.specimen, y_curved)},
                     {"formula", "K_IC = P_max/(B sqrt(D)) Y*_curved (paper Eq. 1, peak front)"}};
  else
    j["critical"] = {{"status", "not computed: the peak front has no FEM result (see stages)"}};
  write_json_summary((fs::path(a.out) / "stages.json").string(), j, cmd);
  write_file_atomic((fs::path(a.out) / "stages.csv").string(), csv.str());
  write_file_atomic((fs::path(a.out) / "front_K.csv").string(), fem::front_K_csv(done, setup.scale));
  write_file_atomic((fs::path(a.out) / "parameters.toml").string(),
                    c.fp.to_string() + "\n" + c.mp.to_string());
  write_svg((fs::path(a.out) / "stages_ystar_area.svg").string(), svg::to_svg(ya));
  write_svg((fs::path(a.out) / "stages_fronts.svg").string(),
            svg::to_svg(ligament_plot(g, shapes, c.specimen.name + ": DEM stage fronts")));
  write_svg((fs::path(a.out) / "stages_K.svg").string(),
            svg::to_svg(k_plot(done, setup.scale, c.specimen.name + ": K along the stage fronts")));
  std::cout << c.specimen.name << ": " << done.size() << " of " << order.size()
            << " stage fronts computed";
  if (y_curved > 0)
    std::cout << "; peak: Y*_curved = " << format_fixed(y_curved, 4)
              << ", K_IC = " << format_fixed(kic_of(c.specimen, y_curved) * 1e-6, 4) << " MPa m^0.5";
  else
    std::cout << "; the peak front was not computed (stages.json says why)";
  std::cout << "\n";
}

void run_front_isok(const FrontArgs& a, const std::string& dem_front, const std::string& cmd)
{
  fem::ensure_mpi();
  auto       c     = load(a, true);
  const auto setup =
    fem::curved_front_setup(c.specimen, c.fp, c.mp, (fs::path(a.out) / "meshes").string());
  const auto&         g = setup.geometry;
  const int           n = int(c.fp.integer("isok.n_areas"));
  const double        lo = c.fp.real("isok.alpha_min"), hi = c.fp.real("isok.alpha_max");
  std::vector<double> alphas;
  for (int k = 0; k < n; ++k)
    alphas.push_back(n == 1 ? lo : lo + (hi - lo) * k / (n - 1.0));
  std::vector<fem::Point2> dem;
  if (!dem_front.empty())
    dem = meshes::read_front_csv(dem_front);
  const auto fam = fem::compute_isok_family(setup, fem::isok_options(c.fp), alphas, true);

  // the three critical fronts: STCA at alpha_m, iso-K at its minimum, the DEM's
  std::vector<fem::CurvedFrontResult>                           crit;
  std::vector<std::pair<std::string, std::vector<fem::Point2>>> shapes;
  nlohmann::json                                                j  = fem::to_json(fam);
  const double a_m = (fam.stca_min.alpha_m > 0 ? fam.stca_min.alpha_m : alphas[n / 2]) * g.R;
  auto         st  = fem::curved_front_ystar(setup, straight_front(g, a_m), "STCA_at_alpha_m",
                                    "straight front at alpha_m");
  st.name          = "STCA at alpha_m";
  crit.push_back(st);
  shapes.push_back({"STCA at alpha_m = " + format_fixed(a_m / g.R, 3), st.front});
  const std::size_t best = fam.lowest_member();
  auto              iso  = fam.members[best].result;
  iso.name = "iso-K (smallest Y*)";
  crit.push_back(iso);
  shapes.push_back({"iso-K at alpha_eq = " + format_fixed(fam.members[best].alpha_equivalent, 3),
                    mirrored(fam.members[best].front.nodes)});
  j["critical"]["stca"] = fem::to_json(st);
  j["critical"]["iso_k"] = fem::to_json(iso);
  if (!dem.empty())
  {
    try
    {
      auto d = fem::curved_front_ystar(setup, dem, "DEM_critical", dem_front);
      d.name = "DEM critical front";
      crit.push_back(d);
      shapes.push_back({"DEM critical front", d.front});
      j["critical"]["dem"] = fem::to_json(d);
    }
    catch (const InputError& err)
    {
      log::warning("front isok: the DEM front is not computed: " + std::string(err.what()));
      j["critical"]["dem"] = {{"status", "not computed"}, {"message", err.what()}};
      shapes.push_back({"DEM critical front (not computed)", dem});
    }
  }
  for (auto& [key, v] : j["critical"].items())
    if (v.contains("Y_energy"))
      v["kic_Pa_sqrt_m"] = kic_of(c.specimen, v["Y_energy"].get<double>());
  if (fem::mpi_rank() != 0)
    return;
  j["specimen"] = c.specimen.name;
  write_json_summary((fs::path(a.out) / "isok.json").string(), j, cmd);
  std::ostringstream fronts, ya;
  fronts << "alpha_equivalent,node,x_m,z_m\n";
  ya << "alpha_equivalent,area_ligament_m2,Y_iso_energy,Y_iso_mid,Y_stca_energy,Y_stca_mid,"
        "iterations,converged,residual_fit,residual_points\n";
  svg::Plot pa;
  pa.title  = c.specimen.name + ": Y* of the iso-K fronts and of straight fronts (same meshes)";
  pa.xlabel = "cracked ligament area, one side [mm^2]";
  pa.ylabel = "Y* (energy-averaged)";
  svg::Series si{"iso-K fronts", {}, {}, svg::Series::Style::line_points};
  svg::Series ss{"straight fronts (STCA)", {}, {}, svg::Series::Style::line_points};
  std::vector<fem::CurvedFrontResult> last;
  for (const auto& m : fam.members)
  {
    for (std::size_t i = 0; i < m.front.nodes.size(); ++i)
      fronts << m.alpha_equivalent << "," << i << "," << m.front.nodes[i][0] << ","
             << m.front.nodes[i][1] << "\n";
    ya << m.alpha_equivalent << "," << m.result.area_ligament << "," << m.result.Y_energy << ","
       << m.result.Y_mid << "," << m.stca.Y_energy << "," << m.stca.Y_mid << ","
       << m.front.iterations << "," << m.front.converged << "," << m.front.residual_fit << ","
       << m.front.residual_raw << "\n";
    si.x.push_back(1e6 * m.result.area_ligament);
    si.y.push_back(m.result.Y_energy);
    ss.x.push_back(1e6 * m.stca.area_ligament);
    ss.y.push_back(m.stca.Y_energy);
    last.push_back(m.result);
  }
  pa.series = {si, ss};
  write_file_atomic((fs::path(a.out) / "isok_fronts.csv").string(), fronts.str());
  write_file_atomic((fs::path(a.out) / "isok_ystar_area.csv").string(), ya.str());
  auto all = crit;
  all.insert(all.end(), last.begin(), last.end());
  write_file_atomic((fs::path(a.out) / "front_K.csv").string(), fem::front_K_csv(all, setup.scale));
  write_file_atomic((fs::path(a.out) / "parameters.toml").string(),
                    c.fp.to_string() + "\n" + c.mp.to_string());
  write_svg((fs::path(a.out) / "isok_ystar_area.svg").string(), svg::to_svg(pa));
  std::vector<std::pair<std::string, std::vector<fem::Point2>>> family;
  for (const auto& m : fam.members)
    family.push_back({"alpha_eq " + format_fixed(m.alpha_equivalent, 3), mirrored(m.front.nodes)});
  write_svg((fs::path(a.out) / "isok_family.svg").string(),
            svg::to_svg(ligament_plot(g, family, c.specimen.name + ": iso-K front family")));
  write_svg((fs::path(a.out) / "critical_fronts.svg").string(),
            svg::to_svg(ligament_plot(g, shapes, c.specimen.name +
                                                   ": critical fronts (cf. paper Fig. 9)")));
  write_svg((fs::path(a.out) / "critical_K.svg").string(),
            svg::to_svg(k_plot(crit, setup.scale, c.specimen.name + ": K along each front")));
  std::cout << c.specimen.name << ": iso-K family of " << fam.members.size() << " areas, "
            << fam.solves << " solves, " << fam.not_converged << " not converged; Y*_min,iso = "
            << format_fixed(fam.iso_min.ymin, 4) << " at alpha_eq " << format_fixed(fam.iso_min.alpha_m, 4)
            << (fam.iso_min.interior ? "" : " (edge of the range, not fitted)")
            << "; STCA on the same meshes " << format_fixed(fam.stca_min.ymin, 4) << " at alpha_m "
            << format_fixed(fam.stca_min.alpha_m, 4);
  if (crit.size() > 2)
    std::cout << "; DEM critical front Y* = " << format_fixed(crit[2].Y_energy, 4);
  std::cout << "; " << format_fixed(fam.wall_s, 1) << " s\n";
}

void run_front_isok_near(const FrontArgs& a, double alpha_m, const std::string& cmd)
{
  fem::ensure_mpi();
  auto       c     = load(a, true);
  const auto setup =
    fem::curved_front_setup(c.specimen, c.fp, c.mp, (fs::path(a.out) / "meshes").string());
  const auto r = fem::isok_ymin_near(setup, alpha_m, fem::isok_options(c.fp));
  if (fem::mpi_rank() != 0)
    return;
  auto j               = fem::to_json(r);
  j["specimen"]        = c.specimen.name;
  j["alpha_m_stca"]    = alpha_m;
  j["kic_Pa_sqrt_m"]   = kic_of(c.specimen, r.ymin);
  write_json_summary((fs::path(a.out) / "isok_near.json").string(), j, cmd);
  std::cout << c.specimen.name << ": Y*_min,iso = " << format_fixed(r.ymin, 4) << " at alpha_eq "
            << format_fixed(r.alpha_eq, 3) << (r.fitted ? "" : " (not a fitted minimum)") << ", "
            << r.members.size() << " areas, " << r.solves << " solves, " << r.not_converged
            << " not converged, " << format_fixed(r.cpu_s, 1) << " s CPU, " << format_fixed(r.wall_s, 1)
            << " s wall\n";
}

namespace
{
void add_common(CLI::App* cmd, FrontArgs& a)
{
  cmd->add_option("-s,--specimens", a.specimens, "specimen CSV file (docs/specimen-format.md)")
    ->required()
    ->check(CLI::ExistingFile);
  cmd->add_option("--specimen", a.specimen, "specimen name (may be left out for a one-row file)");
  cmd->add_option("-o,--out", a.out, "output folder")->required();
  cmd->add_option("--params", a.params, "FEM parameter file (TOML; see parameters.toml)");
  cmd->add_option("--mesh-params", a.mesh_params, "mesh parameter file (section [mesh])");
  cmd->add_option("--set", a.sets, "override one parameter: key=value (repeatable)");
}

void add_front(CLI::App& app, Common& common)
{
  auto* front = app.add_subcommand(
    "front",
    "Y* = K B sqrt(D)/P for curved crack fronts by 3D FEM (deal.II, 1/8 model for symmetric "
    "fronts, 1/4 otherwise): a front polyline, the DEM's stage fronts, and the iso-K front "
    "family that FEM predicts on its own (docs/fem-curved.md).");
  front->require_subcommand(1);

  struct Opt
  {
    FrontArgs   a;
    std::string front, dir, dem_front;
  };
  auto  o1 = std::make_shared<Opt>();
  auto* ys = front->add_subcommand(
    "ystar",
    "K along one front polyline (CSV x_m,z_m or x_mm,z_mm, from the lower to the upper saw-cut "
    "edge, or to the disc faces z = +-B/2 where the front has run past a1; or z >= 0 for a "
    "symmetric front), energy-averaged and mid-thickness Y*, K_IC = P_max/(B "
    "sqrt(D)) Y*. Writes front_ystar.json, front_K.csv, front.svg, front_K.svg, "
    "parameters.toml.");
  add_common(ys, o1->a);
  ys->add_option("--front", o1->front, "front polyline CSV")->required()->check(CLI::ExistingFile);
  ys->callback([o1, &common] { run_front_ystar(o1->a, o1->front, common.command_line); });

  auto  o2 = std::make_shared<Opt>();
  auto* sg = front->add_subcommand(
    "stages",
    "Y* of the six stage fronts of a G-method folder (fronts.csv of `ccnbd gmethod`) against "
    "the crack area; the peak front gives Y*_curved and K_IC. Fronts outside the ligament are "
    "reported as not computed, with the reason. Writes stages.json, stages.csv, front_K.csv, SVGs.");
  add_common(sg, o2->a);
  sg->add_option("dir", o2->dir, "G-method output folder")->required()->check(CLI::ExistingDirectory);
  sg->callback([o2, &common] { run_front_stages(o2->a, o2->dir, common.command_line); });

  auto  o3 = std::make_shared<Opt>();
  auto* ik = front->add_subcommand(
    "isok",
    "The iso-K front family: from the straight front at isok.alpha_min, fronts relaxed to "
    "uniform K (nodes advanced by (K/K_mean)^n, remeshed) at isok.n_areas crack areas; Y*(area), "
    "Y*_min,iso, iterations and residual non-uniformity of K (not converged: flagged), the STCA "
    "on the same meshes, and the critical fronts on the ligament (paper Fig. 9). Writes "
    "isok.json, isok_ystar_area.csv, isok_fronts.csv, front_K.csv, SVGs.");
  add_common(ik, o3->a);
  ik->add_option("--dem-front", o3->dem_front, "the DEM's critical_front.csv, compared")
    ->check(CLI::ExistingFile);
  ik->callback([o3, &common] { run_front_isok(o3->a, o3->dem_front, common.command_line); });

  auto  o4 = std::make_shared<Opt>();
  auto  am = std::make_shared<double>(0.0);
  auto* nr = front->add_subcommand(
    "isok-near",
    "Y*_min,iso on a budget (fem::isok_ymin_near): iso-K fronts at 3 crack areas around the "
    "STCA's alpha_m (one more beyond an end while the minimum is there, at most 5), each "
    "started from its neighbour's front; the fitted minimum, flags, solves and CPU time. Writes "
    "isok_near.json.");
  add_common(nr, o4->a);
  nr->add_option("--alpha-m", *am, "the STCA's alpha_m (ccnbd ystar)")->required();
  nr->callback([o4, am, &common] { run_front_isok_near(o4->a, *am, common.command_line); });
}
} // namespace

static const Registrar registrar("45-front", add_front);
} // namespace ccnbd::cli
