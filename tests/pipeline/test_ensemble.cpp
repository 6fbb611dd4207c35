// The ensemble runner (pipeline/ensemble.hpp) on one rank: each member once, a finished member
// never recomputed, --max-members stops and resumes to the same files, a changed input is
// recomputed, a broken member file is a clear error, a failing member is retried. Identity over
// rank counts is tested with mpirun in tests/cli (ystar-table np 1 vs np 2).
#include "ccnbd/core/error.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/pipeline/ensemble.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace ccnbd;
using namespace ccnbd::pipeline;
namespace fs = std::filesystem;

namespace
{
std::vector<EnsembleMember> members(int n, const std::string& tag = "v1")
{
  std::vector<EnsembleMember> m;
  for (int i = 0; i < n; ++i)
    m.push_back({"m" + std::to_string(i), tag + " input " + std::to_string(i)});
  return m;
}

std::string slurp(const fs::path& p)
{
  std::ifstream     in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string fresh(const std::string& name)
{
  const auto d = fs::temp_directory_path() / ("ccnbd-ensemble-" + name);
  fs::remove_all(d);
  return d.string();
}
} // namespace

TEST(Ensemble, EachMemberOnceAndResumeRecomputesNothing)
{
  EnsembleOptions o;
  o.folder  = fresh("once");
  int calls = 0;
  const auto f = [&](std::size_t i) { ++calls; return nlohmann::json{{"square", i * i}}; };
  auto r = run_ensemble(members(5), f, o);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.n_computed, 5u);
  EXPECT_EQ(calls, 5);
  r = run_ensemble(members(5), f, o);
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(r.n_finished_before, 5u);
  EXPECT_EQ(read_member(o.folder, members(5)[3])->at("square"), 9);
}

TEST(Ensemble, StoppedAndResumedGivesTheFilesOfAnUninterruptedRun)
{
  const auto f = [](std::size_t i) { return nlohmann::json{{"value", 0.1 * double(i)}}; };
  EnsembleOptions whole, parts;
  whole.folder = fresh("whole");
  parts.folder = fresh("parts");
  run_ensemble(members(7), f, whole);
  parts.max_new = 3;
  auto r        = run_ensemble(members(7), f, parts);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.n_computed, 3u);
  r = run_ensemble(members(7), f, parts); // three more
  EXPECT_EQ(r.n_finished_before, 3u);
  parts.max_new = -1;
  r             = run_ensemble(members(7), f, parts);
  EXPECT_TRUE(r.complete);
  for (const auto& m : members(7))
    EXPECT_EQ(slurp(fs::path(whole.folder) / (m.id + ".json")),
              slurp(fs::path(parts.folder) / (m.id + ".json")))
        << m.id;
}

TEST(Ensemble, ChangedInputsAreRecomputedBrokenFilesRefused)
{
  EnsembleOptions o;
  o.folder     = fresh("keys");
  int   calls  = 0;
  const auto f = [&](std::size_t) { ++calls; return nlohmann::json{{"x", 1}}; };
  run_ensemble(members(2, "v1"), f, o);
  run_ensemble(members(2, "v2"), f, o);
  EXPECT_EQ(calls, 4);
  std::ofstream(fs::path(o.folder) / "m1.json") << "{\"key\": \"v2 input 1\", \"res";
  try
  {
    run_ensemble(members(2, "v2"), f, o);
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("m1.json is not valid JSON"), std::string::npos) << e.what();
  }
}

TEST(Ensemble, AFailingMemberLeavesItsMessageAndIsRetried)
{
  EnsembleOptions o;
  o.folder  = fresh("fail");
  bool fail = true;
  const auto f = [&](std::size_t i)
  {
    if (i == 1 && fail)
      throw std::runtime_error("mesh failed");
    return nlohmann::json{{"i", i}};
  };
  auto r = run_ensemble(members(3), f, o);
  EXPECT_FALSE(r.complete);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_EQ(r.failed[0], "m1: mesh failed");
  EXPECT_EQ(slurp(fs::path(o.folder) / "m1.error.txt"), "mesh failed\n");
  fail = false;
  r    = run_ensemble(members(3), f, o);
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.n_computed, 1u);
  EXPECT_FALSE(fs::exists(fs::path(o.folder) / "m1.error.txt"));
}

// share_out / map_over_ranks / root_first on one rank (the np 1 vs np 2 equality is shown by
// cli.report_np1_np2 and cli.dem_calibrate_np1_np2 under mpirun).
TEST(Ensemble, ShareOutKeepsMemberOrderAndEachFailure)
{
  std::vector<std::size_t> order;
  const auto               out = pipeline::share_out(
      4,
      [&](std::size_t i) -> nlohmann::json
      {
        order.push_back(i);
        EXPECT_TRUE(fem::rank_local()) << "each member runs its FEM on its rank alone";
        if (i == 1)
          throw InputError("bad member");
        if (i == 2)
          throw std::runtime_error("broken member");
        return {{"twice", 2 * i}};
      },
      "test");
  EXPECT_FALSE(fem::rank_local());
  EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3}));
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].result.at("twice"), 0);
  EXPECT_EQ(out[3].result.at("twice"), 6);
  EXPECT_TRUE(out[1].failed() && out[1].input_error);
  EXPECT_EQ(out[1].error, "bad member");
  EXPECT_TRUE(out[2].failed() && !out[2].input_error);
}

TEST(Ensemble, MapOverRanksThrowsTheFirstFailureWithItsType)
{
  const auto r = pipeline::map_over_ranks(3, [](std::size_t i) -> nlohmann::json { return i; }, "m");
  EXPECT_EQ(r, (std::vector<nlohmann::json>{0, 1, 2}));
  try
  {
    pipeline::map_over_ranks(
        3,
        [](std::size_t i) -> nlohmann::json
        {
          if (i >= 1)
            throw InputError("value " + std::to_string(i));
          return i;
        },
        "runs");
    FAIL() << "no exception";
  }
  catch (const InputError& e)
  {
    EXPECT_STREQ(e.what(), "runs: member 1: value 1");
  }
  EXPECT_THROW(pipeline::map_over_ranks(
                   1, [](std::size_t) -> nlohmann::json { throw std::runtime_error("x"); }, "m"),
               std::runtime_error);
}

TEST(Ensemble, RootFirstRunsOnceOnOneRankAndPassesItsError)
{
  int n = 0;
  pipeline::root_first([&] { ++n; });
  EXPECT_EQ(n, 1);
  EXPECT_THROW(pipeline::root_first([] { throw InputError("no"); }), InputError);
}
