// The report's pieces that moved from cli/ into pipeline/ (issue 30), tested without spawning the
// executable: the given runs (--dem-run / --fem-run) and their errors, the STCA result of a
// `ccnbd ystar` folder (Eq. 1, the flags near alpha_m), the shared key=value overrides and the
// specimen lookup with its one error message, and the Y* mesh study.
#include "ccnbd/compare/kic.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/params.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/pipeline/report.hpp"
#include "ccnbd/pipeline/ystar_study.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace ccnbd;
namespace fs = std::filesystem;

namespace
{
SpecimenSet dazhou()
{
  return read_specimens(CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv");
}

fs::path scratch(const std::string& name)
{
  const auto d = fs::temp_directory_path() /
                 ("ccnbd-test-pipeline-" + std::to_string(::getpid()) + "-" + name);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text)
{
  std::ofstream(p) << text;
}

template <class F> std::string error_of(F&& f)
{
  try
  {
    f();
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ReportRuns, GivenRunsNameTheirSpecimenAndFolder)
{
  const auto set = dazhou();
  const auto dir = scratch("runs");
  write(dir / "summary.json", "{}");
  const auto m =
      pipeline::runs_by_specimen({"C-8=" + dir.string()}, set, "--dem-run", "summary.json");
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m.at("C-8"), dir.string());
  EXPECT_EQ(error_of([&] { pipeline::runs_by_specimen({"C-8"}, set, "--dem-run", "summary.json"); }),
            "--dem-run: 'C-8': expected SPECIMEN=DIR");
  const auto unknown = error_of(
      [&] { pipeline::runs_by_specimen({"C-99=" + dir.string()}, set, "--fem-run", "x"); });
  EXPECT_NE(unknown.find("--fem-run: value 'C-99' is not in"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("valid: C-1, C-8"), std::string::npos) << unknown;
  const auto missing = error_of(
      [&] { pipeline::runs_by_specimen({"C-8=" + dir.string()}, set, "--fem-run", "ystar.json"); });
  EXPECT_EQ(missing, "--fem-run: " + dir.string() + "/ystar.json does not exist");
}

TEST(ReportRuns, StcaOfAYstarFolderIsEquationOneWithTheFlagsNearTheMinimum)
{
  const auto dir = scratch("stca");
  write(dir / "ystar.json", R"({
    "minima": {"energy": {"ymin": 1.1193, "alpha_m": 0.534, "fitted": true},
               "mid": {"ymin": 1.02}},
    "curve": [{"alpha": 0.52, "converged": false, "flags": ["rings_disagree: spread 2 %"]},
              {"alpha": 0.70, "converged": false, "flags": ["near_alpha1: far away"]}],
    "wall_s": 12.5})");
  const auto s = dazhou().find("C-8", "test");
  const auto r = pipeline::stca_from_dir(s, dir.string());
  EXPECT_TRUE(r.computed);
  EXPECT_DOUBLE_EQ(r.ystar, 1.1193);
  EXPECT_DOUBLE_EQ(r.kic, compare::kic_from_ystar(s.Pmax, s.B, s.D(), 1.1193));
  EXPECT_DOUBLE_EQ(r.details.at("ymin_mid").get<double>(), 1.02);
  // the crack length within 0.05 of alpha_m brings its flags; the far one does not
  std::string flags;
  for (const auto& f : r.flags)
    flags += f.flag + ";";
  EXPECT_NE(flags.find("unconverged solve"), std::string::npos) << flags;
  EXPECT_NE(flags.find("rings_disagree"), std::string::npos) << flags;
  EXPECT_EQ(flags.find("near_alpha1"), std::string::npos) << flags;
  EXPECT_EQ(flags.find("alpha_m at range edge"), std::string::npos) << flags;
}

TEST(KeyValues, MeshKeysGoToTheMeshSetAndABadEntryNamesTheOption)
{
  ParameterSet main("main"), mesh("mesh");
  main.declare_integer("ystar.n_alpha", 14, Range::closed(1, 100), "crack lengths");
  mesh.declare_real("mesh.h_front", 5e-4, Range{0, 1, false, true}, "m", "front size");
  const auto keys =
      apply_key_values({"ystar.n_alpha=3", "mesh.h_front=1e-3"}, main, mesh, "--set");
  EXPECT_EQ(keys, (std::vector<std::string>{"ystar.n_alpha", "mesh.h_front"}));
  EXPECT_EQ(main.integer("ystar.n_alpha"), 3);
  EXPECT_DOUBLE_EQ(mesh.real("mesh.h_front"), 1e-3);
  EXPECT_EQ(error_of([&] { apply_key_values({"n_alpha"}, main, mesh, "--set", "ystar.n_alpha=14"); }),
            "--set 'n_alpha': expected key=value (e.g. ystar.n_alpha=14)");
  EXPECT_EQ(error_of([&] { apply_key_values({"=3"}, main, mesh, "--isok-set"); }),
            "--isok-set '=3': expected key=value");
  const auto range = error_of([&] { apply_key_values({"ystar.n_alpha=0"}, main, mesh, "--set"); });
  EXPECT_NE(range.find("ystar.n_alpha"), std::string::npos) << range;
}

TEST(SpecimenLookup, AnUnknownNameListsTheValidOnes)
{
  const auto set = dazhou();
  EXPECT_EQ(set.find("C-12", "--specimen").name, "C-12");
  EXPECT_EQ(error_of([&] { set.find("C-99", "--specimen"); }),
            "--specimen: value 'C-99' is not in " + set.path + " (valid: C-1, C-8, C-12, C-35)");
}

TEST(YstarMeshStudy, LevelsRefineByOnePointThreeAndTheFinestIsTheReference)
{
  auto fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "1");
  fp.set("ystar.alpha_min", "0.55");
  auto mp = fem::ystar_mesh_parameters();
  mp.set("mesh.h_front", "1.5e-3");
  mp.set("mesh.h_global", "9e-3");
  const auto st = pipeline::ystar_mesh_study(
      dazhou().find("C-8", "test"), fp, mp, 2, scratch("study").string());
  ASSERT_EQ(st.levels.size(), 2u);
  EXPECT_DOUBLE_EQ(st.levels[1].h_front, 1.5e-3 / 1.3);
  EXPECT_DOUBLE_EQ(st.levels[1].error_vs_finest, 0.0);
  EXPECT_GT(st.levels[1].max_dofs, st.levels[0].max_dofs);
  EXPECT_DOUBLE_EQ(st.levels[0].ymin_energy, st.runs[0].minima[0].ymin);
  const int expect = std::abs(st.levels[0].error_vs_finest) <= 0.005 ? 0 : 1;
  EXPECT_EQ(st.cheapest_within_half_percent, expect);
  const auto csv = st.csv();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_EQ(st.json()["levels"].size(), 2u);
  EXPECT_NE(st.svg("C-8").find("<svg"), std::string::npos);
}
