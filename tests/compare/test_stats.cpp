// Regression statistics against hand-computed values and against Table 3 of the paper.
#include "ccnbd/compare/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

TEST(Stats, StudentTQuantilesOfTheTables)
{
  // Two-sided 95 % critical values (any t table): 12.7062 (1), 2.7764 (4), 2.2281 (10); normal
  // 1.959964. dof 7.84: 2.314222 by Simpson integration of the t density (60 bisections).
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706205, 1e-5);
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.776445, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228139, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, std::numeric_limits<double>::infinity()), 1.959964, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 7.84), 2.314222, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.025, 4), -2.776445, 1e-6);
  EXPECT_NEAR(student_t_cdf(0, 3), 0.5, 1e-15);
  EXPECT_THROW(student_t_quantile(1.0, 4), std::invalid_argument);
}

TEST(Stats, MeanIntervalMatchesHandComputation)
{
  // K_IC of five seeds [MPa m^0.5] and each run's regression uncertainty 0.02. By hand: mean
  // 0.62, squared deviations 0.004 in all, sd = sqrt(0.004/4) = 0.0316228, u_seed = sd/sqrt(5)
  // = 0.0141421, u_reg = sqrt(5 * 0.02^2)/5 = 0.00894427, u = sqrt(0.0002 + 0.00008) =
  // 0.0167332, nu_eff = 4 (u/u_seed)^4 = 4 * 1.4^2 = 7.84, half-width 2.314222 u = 0.0387243.
  const auto m = mean_interval({0.60, 0.64, 0.62, 0.58, 0.66}, {0.02, 0.02, 0.02, 0.02, 0.02});
  EXPECT_EQ(m.n, 5);
  EXPECT_NEAR(m.mean, 0.62, 1e-12);
  EXPECT_NEAR(m.sd, 0.0316227766, 1e-9);
  EXPECT_NEAR(m.u_seed, 0.0141421356, 1e-9);
  EXPECT_NEAR(m.u_reg, 0.0089442719, 1e-9);
  EXPECT_NEAR(m.u, 0.0167332005, 1e-9);
  EXPECT_NEAR(m.dof, 7.84, 1e-9);
  EXPECT_NEAR(m.half_width, 0.0387243, 1e-6);
  EXPECT_NEAR(m.lo(), 0.62 - 0.0387243, 1e-6);
  // Without regression uncertainty: the plain t interval, t_{0.975,4} sd/sqrt(n).
  const auto t = mean_interval({0.60, 0.64, 0.62, 0.58, 0.66}, {0, 0, 0, 0, 0});
  EXPECT_NEAR(t.dof, 4, 1e-12);
  EXPECT_NEAR(t.half_width, 2.776445 * 0.0141421356, 1e-6);
  // One run: the normal interval on its regression uncertainty.
  const auto one = mean_interval({0.6}, {0.03});
  EXPECT_TRUE(std::isinf(one.dof));
  EXPECT_NEAR(one.half_width, 1.959964 * 0.03, 1e-6);
  EXPECT_THROW(mean_interval({}, {}), std::invalid_argument);
  EXPECT_THROW(mean_interval({1, 2}, {0.1}), std::invalid_argument);
  EXPECT_THROW(mean_interval({1, 2}, {0.1, -0.1}), std::invalid_argument);
}
