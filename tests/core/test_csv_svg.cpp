#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/svg_plot.hpp"

#include <gtest/gtest.h>

using namespace ccnbd;

TEST(Csv, ReadsNumericTablesByColumnName)
{
  const auto t = parse_csv_table("# legend\nstep,force_N\n0,0\n10,2.5e3\n", "t.csv");
  EXPECT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.values("force_N"), (std::vector<double>{0, 2500}));
  EXPECT_EQ(t.lines[1], 4);
  EXPECT_EQ(t.find_column({"E_s_J", "force_N"}), 1);
  EXPECT_EQ(t.find_column({"nothing"}), -1);
  try
  {
    t.column("x_m");
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("t.csv: no column 'x_m' (columns: step, force_N)"),
              std::string::npos);
  }
}

TEST(Csv, BadCellsNameLineColumnAndValue)
{
  try
  {
    const auto t = parse_csv_table("step,force_N,mode\n0,1,shear\n1,nan,tensile\n", "t.csv");
    EXPECT_EQ(t.text[0][2], "shear"); // text cells are kept
    EXPECT_DOUBLE_EQ(t.at(0, 1), 1.0);
    t.values("force_N");
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("t.csv:3: field 'force_N': value 'nan' is not a finite"),
              std::string::npos);
  }
  EXPECT_THROW(parse_csv_table("a,b\n1\n", "t.csv"), InputError);
  EXPECT_THROW(parse_csv_table("", "t.csv"), InputError);
}

TEST(Svg, NiceTicks)
{
  const auto u = svg::nice_ticks(0, 1, 5);
  ASSERT_EQ(u.size(), 6u);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(u[k], 0.2 * k, 1e-12);
  const auto t = svg::nice_ticks(0.53, 0.77, 6);
  EXPECT_NEAR(t.front(), 0.55, 1e-12);
  EXPECT_NEAR(t[1] - t[0], 0.05, 1e-12);
  EXPECT_FALSE(svg::nice_ticks(3, 3).empty()); // a flat range is widened
}

TEST(Svg, PlotsAreWellFormedAndCarryTheirLabels)
{
  svg::Plot p;
  p.title  = "Force <vs> displacement";
  p.xlabel = "displacement [mm]";
  p.ylabel = "force [kN]";
  p.series.push_back({"DEM", {0, 1, 2}, {0, 3, 1}});
  const auto s = svg::to_svg(p);
  EXPECT_EQ(s.rfind("<svg", 0), 0u);
  EXPECT_NE(s.find("</svg>"), std::string::npos);
  EXPECT_NE(s.find("Force &lt;vs&gt; displacement"), std::string::npos);
  EXPECT_NE(s.find("displacement [mm]"), std::string::npos);
  EXPECT_NE(s.find("<polyline"), std::string::npos);
  svg::BarChart c;
  c.title      = "K_IC";
  c.categories = {"C-1", "C-8"};
  c.groups.push_back({"ISRM", {0.62, 0.62}, {0.01, 0.01}, ""});
  c.reference_lines.push_back({0.56, "SCB"});
  const auto b = svg::to_svg(c);
  EXPECT_NE(b.find("C-8"), std::string::npos);
  EXPECT_NE(b.find("SCB"), std::string::npos);
  EXPECT_EQ(std::count(b.begin(), b.end(), '<') - std::count(b.begin(), b.end(), '>') , 0);
}
