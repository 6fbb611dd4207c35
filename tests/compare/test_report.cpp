// The comparison report built end to end from the Dazhou specimens with the methods that exist.
#include "ccnbd/compare/report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <unistd.h>

using namespace ccnbd;
using namespace ccnbd::compare;

namespace
{
std::string slurp(const std::filesystem::path& p)
{
  std::ifstream      in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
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
} // namespace

TEST(Report, EveryCellIsFilledOrSaysWhyNot)
{
  Method failing;
  failing.key   = "broken";
  failing.label = "a method that throws";
  failing.run   = [](const Specimen&) -> MethodResult { throw std::runtime_error("no mesh"); };
  const auto r  = dazhou({failing});
  for (const auto& s : r.set.specimens)
  {
    EXPECT_TRUE(r.results.at(s.name).at("isrm").computed);
    const auto& b = r.results.at(s.name).at("broken");
    EXPECT_FALSE(b.computed);
    EXPECT_EQ(b.reason, "failed: no mesh");
  }
  ASSERT_EQ(r.summary.size(), 3u);
  EXPECT_NEAR(r.summary[0].mean, 0.623e6, 0.001e6);
  EXPECT_NEAR(r.summary[1].vs_reference_percent, 28.0, 0.2);
  EXPECT_TRUE(r.summary[1].has_paper);
  EXPECT_EQ(r.summary[2].n, 0);
  const auto md = to_markdown(r);
  EXPECT_NE(md.find("| C-8 |"), std::string::npos);
  EXPECT_NE(md.find("not computed: failed: no mesh"), std::string::npos);
}

TEST(Report, FilesAgreeWithTheTablesAndTheHtmlIsWellFormed)
{
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path() / ("ccnbd-report-" + std::to_string(getpid()));
  fs::remove_all(dir);
  auto r = dazhou();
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
