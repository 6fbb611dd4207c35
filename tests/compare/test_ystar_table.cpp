// The Y*_min table (compare/ystar_table.hpp): the grid covers the validity range with valid,
// cuttable geometries only; the file reads back; the interpolation and both closed forms
// reproduce data of their own form; a bad file is a clear error.
#include "ccnbd/compare/ystar_table.hpp"
#include "ccnbd/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ccnbd;
using namespace ccnbd::compare;

namespace
{
const std::string range_file = CCNBD_SOURCE_DIR "/data/isrm-ccnbd-validity.csv";

/// A table filled with ln Y = f(alpha0, alpha1, alphaB).
template <class F>
YstarTable synthetic(const TableGrid& g, const F& f)
{
  YstarTable t;
  t.grid  = g;
  t.range = read_validity_range(range_file);
  t.comments = {"synthetic"};
  for (const auto& m : table_members(g, t.range))
  {
    TableRow r;
    r.member      = m;
    r.ymin_energy = std::exp(f(m.alpha0, m.alpha1, m.alphaB));
    r.ymin_mid = r.ymin_meanK = r.ymin_energy;
    r.alpha_m_energy = r.alpha_m_mid = r.alpha_m_meanK = 0.5 * (m.alpha0 + m.alpha1);
    t.rows.push_back(r);
  }
  return t;
}
} // namespace

TEST(YstarTable, DefaultGridCoversTheValidityRangeWithCuttableGeometries)
{
  const auto range = read_validity_range(range_file);
  const auto grid  = table_grid(ystar_table_parameters());
  const auto ms    = table_members(grid, range);
  EXPECT_GE(ms.size(), 435u); // Fan et al. (2011) recalibrated 435 geometries
  double a1min = 1, a1max = 0, aBmin = 2, aBmax = 0;
  for (const auto& m : ms)
  {
    Specimen s;
    s.alpha0 = m.alpha0, s.alpha1 = m.alpha1, s.alphaB = m.alphaB;
    EXPECT_TRUE(validity_violations(s, range).empty()) << m.id;
    // a circular saw from the faces: a1^2 - a0^2 >= B^2/4
    EXPECT_GE(m.alpha1 * m.alpha1 - m.alpha0 * m.alpha0, 0.25 * m.alphaB * m.alphaB) << m.id;
    EXPECT_GE(m.alpha1 - m.alpha0, 0.1 - 1e-12) << m.id;
    a1min = std::min(a1min, m.alpha1), a1max = std::max(a1max, m.alpha1);
    aBmin = std::min(aBmin, m.alphaB), aBmax = std::max(aBmax, m.alphaB);
  }
  EXPECT_DOUBLE_EQ(a1min, 0.4);
  EXPECT_DOUBLE_EQ(a1max, 0.8);
  EXPECT_DOUBLE_EQ(aBmax, 1.04);
  EXPECT_LE(aBmin, 0.30);
  // the curved edge alphaB = 1.1729 alpha1^1.6666 is a grid line
  EXPECT_NEAR(alpha1_upper(0.5, grid, range), std::pow(0.5 / 1.1729, 1 / 1.6666), 1e-9);
}

TEST(YstarTable, CsvRoundTripAndInterpolationAtTheNodes)
{
  TableGrid g;
  g.n_alpha0 = 3, g.n_alphaB = 4;
  const auto t = synthetic(g, [](double a0, double a1, double aB)
                           { return -0.3 + 0.4 * a0 + 1.7 * a1 + 0.2 * aB * aB; });
  const auto back = parse_ystar_table(to_csv(t), "mem.csv", t.range);
  ASSERT_EQ(back.rows.size(), t.rows.size());
  for (std::size_t i = 0; i < t.rows.size(); ++i)
  {
    const auto& m = t.rows[i].member;
    EXPECT_EQ(back.rows[i].member.n1, m.n1);
    EXPECT_NEAR(back.rows[i].ymin_energy / t.rows[i].ymin_energy, 1, 1e-6);
    const auto L = ystar_table_value(back, m.alpha0, m.alpha1, m.alphaB);
    ASSERT_TRUE(L.inside) << m.id << ": " << L.reason;
    EXPECT_NEAR(L.ymin / t.rows[i].ymin_energy, 1, 2e-6) << m.id;
  }
}

TEST(YstarTable, InterpolationOffTheGridOfSmoothData)
{
  const auto f = [](double a0, double a1, double aB)
  { return -0.2 + 0.5 * a0 - 0.8 * a0 * a0 + 1.4 * a1 + 0.3 * a1 * a1 + 0.25 * aB - 0.1 * aB * aB; };
  const auto t = synthetic(TableGrid{}, f);
  double     worst = 0;
  for (double a0 : {0.07, 0.13, 0.22, 0.29})
    for (double aB : {0.33, 0.55, 0.81, 1.01})
    {
      const double lo = alpha1_lower(a0, aB, t.grid), hi = alpha1_upper(aB, t.grid, t.range);
      for (double s : {0.1, 0.45, 0.9})
      {
        const double a1 = lo + s * (hi - lo);
        const auto   L  = ystar_table_value(t, a0, a1, aB);
        ASSERT_TRUE(L.inside) << L.reason;
        worst = std::max(worst, std::abs(L.ymin / std::exp(f(a0, a1, aB)) - 1));
      }
    }
  EXPECT_LT(worst, 1e-3); // the alpha1 ceiling and the saw bound bend the t lines
}

TEST(YstarTable, OutsideTheRangeIsFlaggedWithTheNearestValidNeighbour)
{
  const auto t = synthetic(TableGrid{}, [](double, double a1, double) { return a1; });
  const auto L = ystar_table_value(t, 0.2, 0.85, 0.9);
  EXPECT_FALSE(L.inside);
  EXPECT_EQ(L.ymin, 0);
  EXPECT_NE(L.reason.find("alpha1 = 0.85 outside [0.4929, 0.8]"), std::string::npos) << L.reason;
  EXPECT_DOUBLE_EQ(L.nearest_alpha1, 0.8);
  EXPECT_NEAR(L.nearest_ymin, std::exp(0.8), 1e-5);
  const auto M = ystar_table_value(t, 0.02, 0.5, 1.2);
  EXPECT_FALSE(M.inside);
  EXPECT_NE(M.reason.find("alpha0 = 0.02"), std::string::npos) << M.reason;
  EXPECT_NE(M.reason.find("alphaB = 1.2"), std::string::npos) << M.reason;
  EXPECT_DOUBLE_EQ(M.nearest_alpha0, 0.05);
  EXPECT_DOUBLE_EQ(M.nearest_alphaB, 1.04);
}

TEST(YstarTable, ClosedFormsRecoverDataOfTheirOwnForm)
{
  // u exp(v alpha1) with u, v bilinear in (alpha0, alphaB): exact on every line and between
  const auto lnu = [](double a0, double aB) { return -0.4 + 0.3 * a0 + 0.2 * aB + 0.5 * a0 * aB; };
  const auto v   = [](double a0, double aB) { return 1.2 - 0.6 * a0 + 0.4 * aB - 0.2 * a0 * aB; };
  TableGrid  g;
  const auto t  = synthetic(g, [&](double a0, double a1, double aB) { return lnu(a0, aB) + v(a0, aB) * a1; });
  const auto uv = fit_uv(t);
  EXPECT_LT(uv.max_error, 1e-12);
  ASSERT_EQ(uv.lines.size(), std::size_t(g.n_alpha0 * g.n_alphaB));
  EXPECT_NEAR(uv.lines[7].v, v(uv.lines[7].alpha0, uv.lines[7].alphaB), 1e-10);
  // between lines the bilinear interpolation of u, v is exact only at the nodes: check a node
  const auto& L = uv.lines[10];
  EXPECT_NEAR(uv_value(uv, t, L.alpha0, 0.6, L.alphaB), std::exp(lnu(L.alpha0, L.alphaB) + 0.6 * v(L.alpha0, L.alphaB)), 1e-10);
  // a cubic ln Y is recovered exactly by the smooth fit of degree 3, not by degree 2
  const auto cubic = [](double a0, double a1, double aB)
  { return 0.1 + a0 * a1 * aB - 0.7 * a1 * a1 * a1 + 0.3 * aB * aB; };
  const auto t3 = synthetic(g, cubic);
  const auto s3 = fit_smooth(t3, 3), s2 = fit_smooth(t3, 2);
  EXPECT_LT(s3.max_error, 1e-10);
  EXPECT_GT(s2.max_error, 1e-4);
  EXPECT_NEAR(smooth_value(s3, 0.17, 0.61, 0.77), std::exp(cubic(0.17, 0.61, 0.77)), 1e-9);
  EXPECT_THROW(fit_smooth(t3, 9), InputError);
}

TEST(YstarTable, BadFilesAndGridsAreClearErrors)
{
  const auto range = read_validity_range(range_file);
  try
  {
    parse_ystar_table("alpha0,alpha1\n0.1,0.5\n", "t.csv", range);
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("t.csv: no '# grid:' line"), std::string::npos) << e.what();
  }
  TableGrid  g;
  g.n_alpha0 = 2, g.n_alphaB = 2;
  auto t     = synthetic(g, [](double, double a1, double) { return a1; });
  t.rows.pop_back();
  try
  {
    parse_ystar_table(to_csv(t), "short.csv", range);
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("ends at alpha1"), std::string::npos) << e.what();
  }
  ParameterSet p = ystar_table_parameters();
  p.set("table.alpha0_max", "0.35");
  try
  {
    table_grid(p);
    FAIL();
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("table.alpha0_max = 0.35 must be <= table.alpha1_min - 0.1 = 0.3"),
              std::string::npos)
        << e.what();
  }
}
