// Regression statistics against hand-computed values and against Table 3 of the paper.
#include "ccnbd/compare/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace ccnbd::compare;

TEST(Stats, LinearFitMatchesHandComputation)
{
  // x = 1..6, y as below. By hand: mean x = 3.5, mean y = 6.98333, Sxx = 17.5, Sxy = 34.35,
  // slope = Sxy/Sxx = 1.962857, intercept = 0.113333, SSE = 0.124190, Syy = 67.546833,
  // R^2 = 1 - SSE/Syy = 0.998161, variance = SSE/4 = 0.0310476, F = (Syy - SSE)/var = 2171.64.
  const auto f = linear_fit({1, 2, 3, 4, 5, 6}, {2.1, 3.9, 6.2, 7.8, 10.1, 11.8});
  EXPECT_EQ(f.n, 6);
  EXPECT_NEAR(f.slope, 1.9628571428571426, 1e-12);
  EXPECT_NEAR(f.intercept, 0.11333333333333506, 1e-12);
  EXPECT_NEAR(f.r2, 0.9981614575806389, 1e-12);
  EXPECT_NEAR(f.variance, 0.031047619047619025, 1e-12);
  EXPECT_NEAR(f.f_stat, 2171.636503067486, 1e-8);
  // p from the Student t density integrated numerically (t^2 = F, 4 degrees of freedom).
  EXPECT_NEAR(f.p_value, 1.2683669787200795e-06, 1e-4 * 1.27e-6);
}

TEST(Stats, FDistributionKnownQuantiles)
{
  // Tabulated 5 % and 1 % critical values of F(1, 10) and F(2, 20).
  EXPECT_NEAR(f_distribution_upper_tail(4.9646, 1, 10), 0.05, 2e-5);
  EXPECT_NEAR(f_distribution_upper_tail(10.044, 1, 10), 0.01, 2e-5);
  EXPECT_NEAR(f_distribution_upper_tail(3.4928, 2, 20), 0.05, 2e-5);
  // F(2, d2): closed form p = (1 + 2f/d2)^(-d2/2).
  for (double f : {0.5, 2.0, 30.0})
    EXPECT_NEAR(f_distribution_upper_tail(f, 2, 7), std::pow(1 + 2 * f / 7, -3.5), 1e-13);
  EXPECT_NEAR(incomplete_beta(2, 3, 0.4), 0.5248, 1e-12); // = sum_{j=2..4} C(4,j) x^j (1-x)^(4-j)
}

TEST(Stats, PValuesOfTable3)
{
  // Table 3 gives R^2 and F per group; the number of samples follows from them,
  // n - 2 = F (1 - R^2) / R^2 (uncertain by the rounding of R^2 to 4 decimals: +-1 % in group 1,
  // +-2.5 % in group 2). With that n our p value must reproduce the paper's to within the
  // spread that this uncertainty in n causes.
  std::ifstream in(CCNBD_SOURCE_DIR "/data/reference-table3.csv");
  ASSERT_TRUE(in);
  std::string line;
  int         checked = 0;
  while (std::getline(in, line))
  {
    if (line.empty() || line[0] == '#' || line.rfind("group", 0) == 0)
      continue;
    std::stringstream ss(line);
    std::string       cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ','))
      v.push_back(std::stod(cell));
    const double r2 = v[2], F = v[3], p = v[4];
    if (p == 0)
    {
      // The paper prints 0: below double precision.
      EXPECT_LT(f_distribution_upper_tail(F, 1, F * (1 - r2) / r2), 1e-300);
      continue;
    }
    const double nu_lo = F * (1 - r2 - 0.00005) / (r2 + 0.00005);
    const double nu_hi = F * (1 - r2 + 0.00005) / (r2 - 0.00005);
    const double p_hi  = f_distribution_upper_tail(F, 1, nu_lo);
    const double p_lo  = f_distribution_upper_tail(F, 1, nu_hi);
    EXPECT_LE(std::log10(p), std::log10(p_hi) + 0.5) << line;
    EXPECT_GE(std::log10(p), std::log10(p_lo) - 0.5) << line;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}
