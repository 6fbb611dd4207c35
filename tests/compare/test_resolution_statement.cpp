// The resolution study's answer in words (compare::dem_resolution_statement, issue 26 item 4):
// the exponent of K_IC against the particle radius over the runs, with its 95 % interval, and
// the levels the G-method fails at left out.
#include "ccnbd/compare/figures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace ccnbd;

namespace
{
std::string runs_csv(const std::string& name, double exponent)
{
  const auto path = std::filesystem::temp_directory_path() /
                    ("ccnbd-res-" + name + "-" + std::to_string(::getpid()) + ".csv");
  std::ofstream f(path);
  f << "level,radius_mean_m,seed,particles,steps,ae_events,peak_force_N,G_J_per_m2,"
       "kic_plane_strain_Pa_sqrt_m,r2_min,r2_mean,wall_s,warnings\n";
  const double r[] = {1.27e-3, 1.0e-3, 0.845e-3, 0.37e-3};
  const double e[] = {0.03, -0.02, 0.01, -0.03, 0.02}; // +-3 % seed scatter, mean 0.2 %
  for (int L = 0; L < 4; ++L)
    for (int k = 0; k < 5; ++k)
      f << "L" << L << "," << r[L] << "," << 8 + k << ",1,1,1,5400,100,"
        << 5e5 * std::pow(r[L] / 1e-3, exponent) * (1 + e[k]) << ",0.9,0.95,10,0\n";
  f << "bad," << 1.9e-3 << ",8,1,1,1,5400,100,3e6,0.2,0.4,5,0\n"; // a failed G-method level
  return path.string();
}
} // namespace

TEST(ResolutionStatement, ResolvesAKnownExponentAndLeavesOutTheFailedLevel)
{
  const auto s = compare::dem_resolution_statement(runs_csv("half", 0.5));
  std::cout << s << "\n";
  EXPECT_NE(s.find("r^0.50"), std::string::npos) << s;
  EXPECT_NE(s.find("over 20 runs"), std::string::npos) << s;
  EXPECT_NE(s.find("left out"), std::string::npos) << s;
  EXPECT_NE(s.find("bad"), std::string::npos) << s;
  EXPECT_NE(s.find("a resolved dependence"), std::string::npos) << s;
}

TEST(ResolutionStatement, SaysNoResolvedDependenceForAFlatStudy)
{
  const auto s = compare::dem_resolution_statement(runs_csv("flat", 0.0));
  EXPECT_NE(s.find("0.00 +- "), std::string::npos) << s;
  EXPECT_NE(s.find("no resolved dependence"), std::string::npos) << s;
  EXPECT_EQ(compare::dem_resolution_statement(""), "");
}
