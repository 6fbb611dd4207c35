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

// Ordinary TOML (toml++): literal strings, `_` in numbers, dotted keys, inline tables,
// booleans for yes/no keys, comments; the values land where the flat subset puts them.
TEST(Params, OrdinaryTomlIsRead)
{
  ParameterSet p = make();
  p.declare_text("run.snapshots", "yes", {"yes", "no"}, "write snapshots");
  p.parse_text("# a scene\ndisc.radius = 2.5e-2   # m, a dotted key\n"
               "run = { seed = 1_000, law = 'hertz', snapshots = false }\n",
               "scene.toml");
  EXPECT_DOUBLE_EQ(p.real("disc.radius"), 0.025);
  EXPECT_EQ(p.integer("run.seed"), 1000);
  EXPECT_EQ(p.text("run.law"), "hertz");
  EXPECT_EQ(p.text("run.snapshots"), "no");
  ParameterSet q = make();
  q.parse_text("[disc]\nradius = 0.02\n\n[run]\nseed = 7\nlaw = \"linear\"\n", "scene.toml");
  EXPECT_EQ(q.integer("run.seed"), 7);
  // Integers given as floats are accepted where whole.
  ParameterSet r = make();
  r.parse_toml("[run]\nseed = 12.0\n", "scene.toml");
  EXPECT_EQ(r.integer("run.seed"), 12);
}

// The TOML path keeps the messages: file and line, key, the value as written, the valid range;
// unknown keys list the valid ones; a value of the wrong type or an array is refused.
TEST(Params, TomlErrorsNameFileLineKeyValueAndRange)
{
  const auto unknown = error_of("[disc]\nradius = 0.02\n\n[run]\nsed = 7\n");
  EXPECT_NE(unknown.find("scene.toml:5: unknown key 'run.sed' in test scene (valid keys: "
                         "disc.radius, run.seed, run.law)"),
            std::string::npos)
      << unknown;
  const auto range = error_of("[run]\nlaw = \"linear\"\nseed = -1_000\n");
  EXPECT_NE(range.find("scene.toml:3: key 'run.seed': value -1_000 is out of range (valid range "
                       "[0, 1e+09])"),
            std::string::npos)
      << range;
  const auto whole = error_of("[run]\nseed = 2.5\n");
  EXPECT_NE(whole.find("scene.toml:2: key 'run.seed': value '2.5' is not a whole number"),
            std::string::npos)
      << whole;
  const auto nan = error_of("[disc]\nradius = nan\n");
  EXPECT_NE(nan.find("key 'disc.radius': value 'nan' is not a finite number"), std::string::npos)
      << nan;
  const auto text_for_number = error_of("[disc]\nradius = \"0.02\"\n");
  EXPECT_NE(text_for_number.find("scene.toml:2: key 'disc.radius': value '0.02' is text, a number "
                                 "is expected (valid range (0, inf) m)"),
            std::string::npos)
      << text_for_number;
  const auto number_for_text = error_of("[run]\nlaw = 3\n");
  EXPECT_NE(number_for_text.find("key 'run.law': value 3 is a number, text is expected (one of: "
                                 "linear, hertz)"),
            std::string::npos)
      << number_for_text;
  const auto choice = error_of("[run]\nlaw = 'cubic'\n");
  EXPECT_NE(choice.find("value 'cubic' is not one of: linear, hertz"), std::string::npos) << choice;
  const auto array = error_of("[disc]\nradius = [0.01, 0.02]\n");
  EXPECT_NE(array.find("scene.toml:2: key 'disc.radius': value [0.01, 0.02] is an array; each key "
                       "holds one number or text"),
            std::string::npos)
      << array;
  const auto unknown_array = error_of("[disc]\nradii = [1, 2]\n");
  EXPECT_NE(unknown_array.find("unknown key 'disc.radii'"), std::string::npos) << unknown_array;
}

// A file that is neither TOML nor the flat subset gets both complaints; a flat-subset file
// (bare words) still reads as before, and TOML alone refuses it with line and column.
TEST(Params, FlatSubsetStillReadsAndBadSyntaxNamesBoth)
{
  const auto both = error_of("[disc\nradius = 1\n");
  EXPECT_NE(both.find("scene.toml:1: malformed section header '[disc' (as TOML: scene.toml:1:"),
            std::string::npos)
      << both;
  EXPECT_NE(both.find("not TOML"), std::string::npos) << both;
  ParameterSet p = make();
  p.parse_text("[run]\nlaw = hertz\nseed = 3\n", "old.toml");
  EXPECT_EQ(p.text("run.law"), "hertz");
  EXPECT_EQ(p.integer("run.seed"), 3);
  ParameterSet q = make();
  try
  {
    q.parse_toml("[run]\nlaw = hertz\n", "old.toml");
    FAIL() << "bare word accepted as TOML";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("old.toml:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not TOML"), std::string::npos) << e.what();
  }
}
