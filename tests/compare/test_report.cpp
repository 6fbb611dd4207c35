// The comparison report built end to end: from the Dazhou specimens with the file's Y* methods,
// and from the prepared DEM and FEM outputs of tests/compare/data/report-fixture (README there).
#include "ccnbd/compare/figures.hpp"
#include "ccnbd/compare/gmethod_run.hpp"
#include "ccnbd/compare/gmethod_study.hpp"
#include "ccnbd/core/csv.hpp"
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/compare/report.hpp"
#include "ccnbd/compare/stats.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <unistd.h>

using namespace ccnbd;
using namespace ccnbd::compare;
namespace fs = std::filesystem;

namespace
{
const std::string fixture = CCNBD_SOURCE_DIR "/tests/compare/data/report-fixture";

std::string slurp(const fs::path& p)
{
  std::ifstream      in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name)
{
  const auto dir = fs::temp_directory_path() / ("ccnbd-report-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Report dazhou(std::vector<Method> extra = {})
{
  const auto set     = read_specimens(CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv");
  auto       methods = file_ystar_methods(set);
  for (auto& m : extra)
    methods.push_back(m);
  return build_report(set, methods, 0.56e6, "SCB");
}

// True if every element opened in `html` is closed in order (void elements excepted).
bool balanced(const std::string& html)
{
  static const std::regex tag("<(/?)([a-zA-Z][a-zA-Z0-9]*)[^>]*?(/?)>");
  const std::vector<std::string> voids = {"meta", "img", "br", "hr", "link", "input"};
  std::vector<std::string>       stack;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), tag); it != std::sregex_iterator();
       ++it)
  {
    const std::string name = (*it)[2];
    if ((*it)[3] == "/" || std::find(voids.begin(), voids.end(), name) != voids.end())
      continue;
    if ((*it)[1] == "/")
    {
      if (stack.empty() || stack.back() != name)
        return false;
      stack.pop_back();
    }
    else
      stack.push_back(name);
  }
  return stack.empty();
}

// The cells of every <td> in the page.
std::vector<std::string> cells(const std::string& html)
{
  static const std::regex  td("<td[^>]*>([\\s\\S]*?)</td>");
  std::vector<std::string> c;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), td); it != std::sregex_iterator();
       ++it)
    c.push_back((*it)[1]);
  return c;
}

// The STCA stage from the fixture's `ccnbd ystar` output (what cmd_report's fem_stca reads).
Method fixture_stca()
{
  Method m;
  m.key   = "fem_stca";
  m.label = "our FEM, STCA Y*_min (fixture)";
  m.run   = [](const Specimen& s, const MethodContext&) {
    const auto   j = nlohmann::json::parse(slurp(fixture + "/ystar-C-8/ystar.json"));
    MethodResult r;
    r.computed = true;
    r.ystar    = j["minima"]["energy"]["ymin"].get<double>();
    r.kic      = kic_from_ystar(s.Pmax, s.B, s.D(), r.ystar);
    r.details  = {{"alpha_m", j["minima"]["energy"]["alpha_m"].get<double>()}};
    r.artifacts["front_K_csv"] = fixture + "/ystar-C-8/front_K.csv";
    return r;
  };
  return m;
}

// The G-method on the fixture's DEM run, its outputs into the report's folder.
Method fixture_gmethod()
{
  Method m;
  m.key       = "g_method";
  m.label     = "DEM G-method (fixture)";
  m.paper_key = "g_method";
  m.run       = [](const Specimen& s, const MethodContext& ctx) {
    const std::string dir = fixture + "/dem-C-8", gdir = ctx.out_dir + "/gmethod-" + s.name;
    const auto        g   = meshes::ChevronGeometry::of(s);
    GMethodOptions    go;
    go.E = 3.66e9, go.nu = 0.28, go.elastic_source = "test";
    const auto gm = run_gmethod(read_ae_events(dir + "/ae_events.csv"),
                                read_energy_samples(dir + "/energy.csv",
                                                    dir + "/force_displacement.csv", true),
                                g, go);
    write_gmethod_outputs(gm, go, g, gdir, "test");
    MethodResult r;
    r.computed = !gm.regression.groups.empty();
    r.kic      = gm.kic_plane_strain;
    for (const auto& w : gm.warnings)
      r.flag("G-method", w);
    for (const auto& [role, f] : std::vector<std::pair<std::string, std::string>>{
           {"energy_csv", dir + "/energy.csv"},
           {"ae_events_csv", dir + "/ae_events.csv"},
           {"force_displacement_csv", dir + "/force_displacement.csv"},
           {"gmethod_json", gdir + "/gmethod.json"},
           {"fronts_csv", gdir + "/fronts.csv"},
           {"energy_area_csv", gdir + "/energy_area.csv"},
           {"critical_front_csv", gdir + "/critical_front.csv"}})
      r.artifacts[role] = f;
    return r;
  };
  return m;
}
} // namespace

TEST(Report, EveryCellIsFilledOrSaysWhyNot)
{
  Method failing;
  failing.key   = "broken";
  failing.label = "a method that throws";
  failing.run   = [](const Specimen&, const MethodContext&) -> MethodResult {
    throw std::runtime_error("no mesh");
  };
  const auto r = dazhou({failing, pending_method("cohesive", "cohesive", "not in this build")});
  for (const auto& s : r.set.specimens)
  {
    EXPECT_TRUE(r.results.at(s.name).at("isrm").computed);
    const auto& b = r.results.at(s.name).at("broken");
    EXPECT_FALSE(b.computed);
    EXPECT_EQ(b.reason, "failed: no mesh");
    EXPECT_EQ(r.results.at(s.name).at("cohesive").reason, "not in this build");
  }
  ASSERT_EQ(r.summary.size(), 4u);
  EXPECT_NEAR(r.summary[0].mean, 0.623e6, 0.001e6);
  EXPECT_NEAR(r.summary[1].vs_reference_percent, 28.0, 0.2);
  EXPECT_TRUE(r.summary[1].has_paper);
  EXPECT_EQ(r.summary[2].n, 0);
  const auto md = to_markdown(r);
  EXPECT_NE(md.find("| C-8 |"), std::string::npos);
  // The stability table: one row per method and flag, the cells it hit, their count.
  EXPECT_NE(md.find("| a method that throws | not computed | C-1, C-8, C-12, C-35 | 4 | failed: no mesh |"),
            std::string::npos)
      << md;
  EXPECT_EQ(stability_rows(r).size(), 8u); // two methods not computed on four specimens
}

TEST(Report, FilesAgreeWithTheTablesAndTheHtmlIsWellFormed)
{
  const auto dir = scratch("dazhou");
  auto       r   = dazhou();
  write_report(r, dir.string(), "test");
  for (const char* f : {"report.md", "report.html", "results.json", "kic_by_method.csv",
                        "kic_by_method.svg"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto j = nlohmann::json::parse(slurp(dir / "results.json"));
  ASSERT_EQ(j["specimens"].size(), 4u);
  for (const auto& row : j["specimens"])
    for (const auto& [key, cell] : row["methods"].items())
    {
      const auto& res = r.results.at(row["specimen"]).at(key);
      EXPECT_EQ(cell["computed"].get<bool>(), res.computed);
      if (res.computed)
        EXPECT_DOUBLE_EQ(cell["kic_Pa_sqrt_m"].get<double>(), res.kic);
    }
  const auto html = slurp(dir / "report.html");
  EXPECT_TRUE(balanced(html));
  EXPECT_NE(html.find("<svg"), std::string::npos) << "figures are embedded";
  EXPECT_NE(html.find("0.717"), std::string::npos);
  fs::remove_all(dir);
}

// The whole report from prepared DEM and FEM outputs: every figure drawn or said why not, every
// cell filled, results.json as the tables, ids unique in the page.
TEST(Report, FromPreparedRunsEveryFigureAndCell)
{
  const auto    dir = scratch("fixture");
  const auto    set = read_specimens(fixture + "/c8.csv");
  auto          methods = file_ystar_methods(set);
  MethodContext ctx;
  ctx.out_dir = dir.string();
  methods.push_back(fixture_stca());
  methods.push_back(fixture_gmethod());
  // A plug point as the lead will wire fem_curved: it reads the earlier g_method's front.
  Method curved;
  curved.key = "fem_curved";
  curved.run = [](const Specimen&, const MethodContext& c) {
    const auto* dem = c.earlier("g_method");
    if (!dem || !dem->artifacts.count("critical_front_csv"))
      return MethodResult::not_computed("no DEM critical front");
    const auto front = read_front_polyline(dem->artifacts.at("critical_front_csv"));
    return MethodResult::not_computed("Y* of a " + std::to_string(front.x.size()) +
                                      "-point front: not in this build");
  };
  methods.push_back(curved);
  methods.push_back(pending_method("fem_isok", "our FEM, iso-K front", "not in this build"));
  auto r    = build_report(set, methods, 0.56e6, "SCB", ctx);
  r.machine = this_machine("test");
  FigureInputs in;
  in.fem_convergence_csv = fixture + "/convergence.csv";
  r.figures              = report_figures(r, in);
  write_report(r, dir.string(), "test");

  const auto& res = r.results.at("C-8");
  ASSERT_TRUE(res.at("g_method").computed) << res.at("g_method").reason;
  EXPECT_GT(res.at("g_method").kic, 0);
  EXPECT_NE(res.at("fem_curved").reason.find("-point front"), std::string::npos);
  std::set<std::string> drawn, not_drawn;
  for (const auto& f : r.figures)
  {
    (f.computed() ? drawn : not_drawn).insert(f.id);
    if (f.computed())
    {
      EXPECT_TRUE(fs::exists(dir / (f.id + ".svg"))) << f.id;
      EXPECT_FALSE(slurp(dir / (f.id + ".csv")).empty()) << f.id;
    }
    else
      EXPECT_FALSE(f.reason.empty()) << f.id;
  }
  for (const char* id : {"kic_by_method", "force_displacement", "fig4_energy_C-8",
                         "fig6_outlines_C-8", "fig7_energy_area_C-8", "fig9_fronts_C-8",
                         "front_K", "fem_convergence"})
    EXPECT_TRUE(drawn.count(id)) << id;
  EXPECT_TRUE(not_drawn.count("dem_resolution"));
  // Fig. 9: STCA and DEM fronts drawn, the iso-K front marked not computed.
  const auto fig9 = slurp(dir / "fig9_fronts_C-8.csv");
  EXPECT_NE(fig9.find("\"DEM at peak force\""), std::string::npos);
  EXPECT_NE(fig9.find("\"STCA at alpha_m = 0.529 (FEM)\""), std::string::npos);
  const auto fig9svg = slurp(dir / "fig9_fronts_C-8.svg");
  EXPECT_NE(fig9svg.find("iso-K front: not computed"), std::string::npos);

  const auto html = slurp(dir / "report.html");
  EXPECT_TRUE(balanced(html));
  for (const auto& c : cells(html))
    EXPECT_FALSE(c.empty()) << "an empty table cell";
  std::set<std::string> ids;
  static const std::regex id("id=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), id); it != std::sregex_iterator();
       ++it)
    EXPECT_TRUE(ids.insert((*it)[1]).second) << "duplicate id " << (*it)[1];
  EXPECT_GT(ids.size(), 5u);
  EXPECT_NE(html.find("not computed: not in this build"), std::string::npos);

  const auto j = nlohmann::json::parse(slurp(dir / "results.json"));
  const auto& cell = j["specimens"][0]["methods"]["g_method"];
  EXPECT_DOUBLE_EQ(cell["kic_Pa_sqrt_m"].get<double>(), res.at("g_method").kic);
  EXPECT_EQ(cell["flags"].size(), res.at("g_method").flags.size());
  EXPECT_EQ(j["stability"].size(), stability_rows(r).size());
  EXPECT_EQ(j["figures"].size(), r.figures.size());
  EXPECT_EQ(j["machine"]["cores"].get<unsigned>(), r.machine.cores);
  EXPECT_FALSE(j["machine"]["cpu_model"].get<std::string>().empty());
  // The table's K_IC of the G-method is the JSON's, to the printed digits.
  char k[32];
  std::snprintf(k, sizeof k, "%.3f", cell["kic_Pa_sqrt_m"].get<double>() / 1e6);
  EXPECT_NE(html.find(std::string("<td>") + k), std::string::npos) << k;
  fs::remove_all(dir);
}

TEST(ReportFigures, SvgIdsAreMadeUniqueAndPanelsStack)
{
  const std::string a = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50\">"
                        "<clipPath id=\"c\"/><g clip-path=\"url(#c)\"/></svg>\n";
  const auto        u = uniquify_svg_ids(a, "f1");
  EXPECT_NE(u.find("id=\"f1-c\""), std::string::npos);
  EXPECT_NE(u.find("url(#f1-c)"), std::string::npos);
  EXPECT_EQ(u.find("id=\"c\""), std::string::npos);
  const auto s = stack_svgs({a, a});
  EXPECT_NE(s.find("height=\"100\""), std::string::npos);
  EXPECT_NE(s.find("<svg x=\"0\" y=\"50\""), std::string::npos);
  EXPECT_NE(s.find("url(#p0-c)"), std::string::npos);
  EXPECT_NE(s.find("url(#p1-c)"), std::string::npos);
  EXPECT_TRUE(balanced(s));
}

TEST(ReportFigures, SpeedAccuracyFromAStudyOrNotComputed)
{
  const auto none = dem_resolution_figure("");
  EXPECT_FALSE(none.computed());
  EXPECT_NE(none.reason.find("--dem-resolution"), std::string::npos);
  // The hand-made study_runs.csv of `ccnbd gmethod study` (fixture): per level the mean and
  // sample SD over the seeds, computed here from the rows.
  const auto runs = fixture + "/study_runs.csv";
  const auto f    = dem_resolution_figure(runs);
  ASSERT_TRUE(f.computed()) << f.reason;
  const auto                                 t = read_csv_table(runs);
  std::map<std::string, std::vector<double>> k, w;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
  {
    k[t.text[i][t.column("level")]].push_back(t.at(i, t.column("kic_plane_strain_Pa_sqrt_m")));
    w[t.text[i][t.column("level")]].push_back(t.at(i, t.column("wall_s")));
  }
  const auto dir = scratch("study");
  write_file_atomic((dir / "fig.csv").string(), f.csv);
  const auto out = read_csv_table((dir / "fig.csv").string());
  ASSERT_EQ(out.rows.size(), 3u);
  for (std::size_t i = 0; i < out.rows.size(); ++i)
  {
    const auto& v = k[out.text[i][0]];
    double      m = 0, sd = 0, wm = 0;
    for (double x : v)
      m += x / v.size();
    for (double x : v)
      sd += (x - m) * (x - m) / (v.size() - 1);
    for (double x : w[out.text[i][0]])
      wm += x / v.size();
    EXPECT_NEAR(out.at(i, out.column("kic_mean_Pa_sqrt_m")), m, 1e-6 * m) << out.text[i][0];
    EXPECT_NEAR(out.at(i, out.column("kic_sd_Pa_sqrt_m")), std::sqrt(sd), 1e-6 * m);
    EXPECT_NEAR(out.at(i, out.column("wall_mean_s")), wm, 1e-9 * wm);
    // the 95 % interval of the mean: t(0.975, n - 1) sd / sqrt(n), none for one run
    const double hw = v.size() > 1 ? student_t_quantile(0.975, v.size() - 1.0) * std::sqrt(sd) /
                                         std::sqrt(double(v.size()))
                                   : 0.0;
    EXPECT_NEAR(out.at(i, out.column("kic_half_width95_Pa_sqrt_m")), hw, 1e-6 * m);
  }
  EXPECT_EQ(out.text[2][0], "fine"); // coarse to fine, the finest last
  // two runs at the finest level: t(0.975, 1) = 12.706 times its SD 0.0071 / sqrt(2)
  EXPECT_NE(f.caption.find("finest level fine: 0.585 +- 0.064 (95 %)"), std::string::npos)
      << f.caption;
  EXPECT_NE(f.svg.find("finest, +- 95 %"), std::string::npos);
  EXPECT_NE(f.caption.find("K_IC ~ r^"), std::string::npos) << f.caption; // the exponent
  EXPECT_NE(f.caption.find("Study: "), std::string::npos) << f.caption;
  // study_levels.csv as the study writes it gives the same levels.
  std::vector<StudyRun> rv;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
  {
    StudyRun r;
    r.level        = t.text[i][t.column("level")];
    r.radius_mean  = t.at(i, t.column("radius_mean_m"));
    r.kic          = t.at(i, t.column("kic_plane_strain_Pa_sqrt_m"));
    r.wall_seconds = t.at(i, t.column("wall_s"));
    rv.push_back(r);
  }
  write_file_atomic((dir / "study_levels.csv").string(), levels_csv(summarize_study(rv)));
  const auto g = dem_resolution_figure((dir / "study_levels.csv").string());
  ASSERT_TRUE(g.computed()) << g.reason;
  write_file_atomic((dir / "fig-levels.csv").string(), g.csv);
  const auto gl = read_csv_table((dir / "fig-levels.csv").string());
  ASSERT_EQ(gl.rows.size(), out.rows.size());
  for (std::size_t i = 0; i < gl.rows.size(); ++i)
    for (std::size_t c = 1; c < gl.columns.size(); ++c) // study_levels.csv has 6 digits
      EXPECT_NEAR(gl.at(i, c), out.at(i, c), 1e-5 * std::abs(out.at(i, c))) << gl.columns[c];
  // Bad files: an error naming the file and what is wrong, no figure.
  write_file_atomic((dir / "bad.csv").string(), "level,particles\nl0,100\n");
  EXPECT_THROW(dem_resolution_figure((dir / "bad.csv").string()), InputError);
  write_file_atomic((dir / "nan.csv").string(),
                    "level,kic_mean_Pa_sqrt_m,wall_mean_s\nl0,-1,10\n");
  try
  {
    dem_resolution_figure((dir / "nan.csv").string());
    ADD_FAILURE() << "no error";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("nan.csv:2: level 'l0': kic_mean_Pa_sqrt_m = -1"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(dem_resolution_figure((dir / "missing.csv").string()), InputError);
  fs::remove_all(dir);
}

TEST(ReportFigures, MissingRunsAreNotComputedWithTheReason)
{
  const auto   set = read_specimens(fixture + "/c8.csv");
  MethodResult dem = MethodResult::not_computed("failed: scene not found");
  const auto   f   = energy_partition_figure(set.specimens[0], dem);
  EXPECT_FALSE(f.computed());
  EXPECT_EQ(f.reason, "no DEM run (g_method: failed: scene not found)");
  const auto r = dazhou();
  for (const auto& fig : report_figures(r, {}))
    EXPECT_FALSE(fig.computed()) << fig.id;
  const auto figs = report_figures(r, {});
  const auto k    = std::find_if(figs.begin(), figs.end(), [](auto& f) { return f.id == "front_K"; });
  ASSERT_NE(k, figs.end());
  EXPECT_EQ(k->reason, "no method left K along a front (fem_stca not selected)");
}

// A DEM run whose critical_front.csv holds no front (the default report's C-12, 2026-12-14:
// "a front needs at least 2 points, found 0") is shown as not computed in Fig. 9, with the
// reason; the report does not fail.
TEST(Report, Fig9SaysWhenTheDemFrontFileHoldsNoFront)
{
  const auto dir  = scratch("emptyfront");
  const auto path = (dir / "critical_front.csv").string();
  {
    std::ofstream o(path);
    o << "x_m,z_m\n";
  }
  const auto   s = read_specimens(CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv").specimens.at(1);
  MethodResult dem;
  dem.computed                        = true;
  dem.kic                             = 0.7e6;
  dem.artifacts["critical_front_csv"] = path;
  MethodResult stca;
  stca.computed           = true;
  stca.details["alpha_m"] = 0.53;
  const auto fig = critical_fronts_figure(s, {{"g_method", dem}, {"fem_stca", stca}});
  EXPECT_TRUE(fig.computed());
  EXPECT_NE(fig.svg.find("DEM at peak force: not computed"), std::string::npos);
  EXPECT_NE(fig.caption.find("DEM at peak force: not computed"), std::string::npos) << fig.caption;
  EXPECT_NE(fig.caption.find("at least 2 points"), std::string::npos) << fig.caption;
  fs::remove_all(dir);
}

TEST(Report, Fig9DrawsTheIsoKAndCohesiveFrontsWhenGiven)
{
  const auto dir = scratch("isokcohesive");
  auto       write = [&](const std::string& name, double x) {
    const auto    path = (dir / name).string();
    std::ofstream o(path);
    o << "x_m,z_m\n" << x << ",-0.0125\n" << x + 0.002 << ",0\n" << x << ",0.0125\n";
    return path;
  };
  const auto   s = read_specimens(CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv").specimens.at(1);
  MethodResult isok, coh, stca;
  isok.computed = coh.computed = stca.computed = true;
  isok.artifacts["critical_front_csv"]         = write("isok.csv", 0.026);
  coh.artifacts["critical_front_csv"]          = write("coh.csv", 0.022);
  stca.details["alpha_m"]                      = 0.53;
  const auto fig = critical_fronts_figure(
      s, {{"fem_isok", isok}, {"cohesive", coh}, {"fem_stca", stca}});
  ASSERT_TRUE(fig.computed()) << fig.reason;
  EXPECT_NE(fig.csv.find("\"iso-K front\",0.026,"), std::string::npos) << fig.csv;
  EXPECT_NE(fig.csv.find("\"cohesive model at peak\",0.022,"), std::string::npos) << fig.csv;
  // the method not given is marked, with the reason, in the legend and the caption
  EXPECT_NE(fig.svg.find("DEM at peak force: not computed"), std::string::npos);
  EXPECT_NE(fig.caption.find("g_method not selected"), std::string::npos) << fig.caption;
  fs::remove_all(dir);
}

namespace
{
// A method with the given K_IC per specimen [MPa m^0.5] (NaN: not computed), flagged where asked.
Method fixed_method(const std::string& key, std::map<std::string, double> kic,
                    std::set<std::string> flagged)
{
  Method m;
  m.key   = key;
  m.label = key;
  m.run   = [kic, flagged](const Specimen& s, const MethodContext&) {
    const auto it = kic.find(s.name);
    if (it == kic.end())
      return MethodResult::not_computed("not in this test");
    MethodResult r;
    r.computed = true;
    r.kic      = it->second * 1e6;
    if (flagged.count(s.name))
      r.flag("test", "flagged by the test");
    return r;
  };
  return m;
}
} // namespace

// Fig. 8 (issue 9): the last clean report's "FEM on the DEM front" cell of C-35 (5.92, flagged)
// set the axis and squeezed every other bar below 1 MPa m^0.5. The axis now comes from the
// unflagged values; the outlier and the mean it drags up are clipped, marked and written.
TEST(ReportFigures, Fig8AxisIsNotSetByAFlaggedOutlier)
{
  const auto r = dazhou({fixed_method("fem_curved", {{"C-8", 0.847}, {"C-35", 5.92}}, {"C-35"}),
                         fixed_method("cohesive",
                                      {{"C-1", 0.759}, {"C-8", 0.772}, {"C-12", 0.753}, {"C-35", 0.794}},
                                      {"C-1", "C-8", "C-12", "C-35"})});
  const auto axis = kic_axis(r);
  // The largest unflagged bar is fem_curved on C-8 (the paper's values and ours are below it).
  EXPECT_NEAR(axis.top, 1.1 * 0.847, 1e-12);
  EXPECT_NEAR(axis.outlier_above, 1.5 * 0.847, 1e-12);
  const auto f = kic_by_method_figure(r);
  ASSERT_TRUE(f.computed());
  EXPECT_NE(f.csv.find("C-35,fem_curved,,5920000,,,1,1,1,"), std::string::npos) << f.csv;
  EXPECT_NE(f.csv.find("C-8,fem_curved,,847000,,,1,0,0,"), std::string::npos) << f.csv;
  EXPECT_NE(f.csv.find("C-35,cohesive,,794000,,,1,1,0,"), std::string::npos) << f.csv; // in range
  EXPECT_NE(f.csv.find("mean,fem_curved,,3383500,"), std::string::npos) << f.csv;
  EXPECT_NE(f.svg.find(">5.92</text>"), std::string::npos);
  EXPECT_NE(f.svg.find(">3.38 +- 3.59</text>"), std::string::npos);
  EXPECT_NE(f.svg.find("outlier: bar clipped at 0.93"), std::string::npos);
  EXPECT_NE(f.caption.find("C-35 fem_curved 5.92 (flagged)"), std::string::npos) << f.caption;
  EXPECT_TRUE(balanced(f.svg));
  // Without outliers every bar sets the axis, as before, and nothing is clipped.
  const auto plain = dazhou();
  double     top   = 0.56;
  for (const auto& m : plain.summary)
    top = std::max(top, (m.mean + m.sd) / 1e6);
  for (const auto& s : plain.set.specimens)
    for (const auto& [key, v] : s.kic_published)
      top = std::max(top, v / 1e6);
  EXPECT_NEAR(kic_axis(plain).top, 1.1 * top, 1e-12);
  const auto pf = kic_by_method_figure(plain);
  EXPECT_EQ(pf.svg.find("outlier"), std::string::npos);
  EXPECT_NE(pf.caption.find("value written: none"), std::string::npos) << pf.caption;
}
