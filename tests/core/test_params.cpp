#include "ccnbd/core/error.hpp"
#include "ccnbd/core/params.hpp"

#include <gtest/gtest.h>

using namespace ccnbd;

namespace
{
ParameterSet make()
{
  ParameterSet p("test scene");
  p.declare_real("disc.radius", 0.05, Range::positive(), "m", "disc radius");
  p.declare_integer("run.seed", 42, Range::closed(0, 1e9), "random seed");
  p.declare_text("run.law", "linear", {"linear", "hertz"}, "contact law");
  return p;
}

std::string error_of(const std::string& text)
{
  auto p = make();
  try
  {
    p.parse_text(text, "scene.toml");
  }
  catch (const InputError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(Params, DefaultsAndOverrides)
{
  auto p = make();
  EXPECT_DOUBLE_EQ(p.real("disc.radius"), 0.05);
  p.parse_text("# comment\n[disc]\nradius = 0.02  # m\n[run]\nseed = 7\nlaw = \"hertz\"\n", "f");
  EXPECT_DOUBLE_EQ(p.real("disc.radius"), 0.02);
  EXPECT_EQ(p.integer("run.seed"), 7);
  EXPECT_EQ(p.text("run.law"), "hertz");
}

TEST(Params, UnknownKeyNamesFileLineAndValidKeys)
{
  const auto e = error_of("[disc]\nradius = 0.02\nradiu = 3\n");
  EXPECT_NE(e.find("scene.toml:3: unknown key 'disc.radiu' in test scene (valid keys: disc.radius, "
                   "run.seed, run.law)"),
            std::string::npos)
    << e;
}

TEST(Params, OutOfRangeNonNumericNaNAndNonInteger)
{
  EXPECT_NE(error_of("[disc]\nradius = -1\n")
              .find("scene.toml:2: key 'disc.radius': value -1 is out of range (valid range (0, "
                    "inf) m)"),
            std::string::npos);
  EXPECT_NE(error_of("[disc]\nradius = big\n").find("value 'big' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("[disc]\nradius = nan\n").find("value 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("[run]\nseed = 1.5\n").find("key 'run.seed': value '1.5' is not a whole number"),
            std::string::npos);
  EXPECT_NE(error_of("[run]\nlaw = \"cubic\"\n").find("value 'cubic' is not one of: linear, hertz"),
            std::string::npos);
  EXPECT_NE(error_of("[disc\n").find("scene.toml:1: malformed section header"), std::string::npos);
  EXPECT_NE(error_of("radius 3\n").find("expected 'key = value'"), std::string::npos);
}

TEST(Params, WritesItselfBackAsAFileThatParsesToTheSameValues)
{
  auto p = make();
  p.set("disc.radius", "0.0123");
  p.set("run.seed", "99");
  const std::string text = p.to_string();
  EXPECT_NE(text.find("# disc radius [m] range (0, inf)"), std::string::npos) << text;
  EXPECT_NE(text.find("(default)"), std::string::npos) << text;
  auto q = make();
  q.parse_text(text, "roundtrip");
  EXPECT_DOUBLE_EQ(q.real("disc.radius"), 0.0123);
  EXPECT_EQ(q.integer("run.seed"), 99);
  EXPECT_EQ(q.text("run.law"), "linear");
}
