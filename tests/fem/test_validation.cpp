// The FEM against closed-form answers at the coarse level (level 0); `ccnbd validate` runs the
// same cases at finer levels. Each case carries its own tolerance (see fem/src/validation.cpp):
// penny crack 1 % along the front, edge crack (Tada) 1.5 %, cracked Brazilian disc 2 % at
// a/R = 0.1, front-integrated J vs compliance G 1 %, E- and load-scaling 1e-6.
#include "ccnbd/fem/validation.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

namespace
{
std::string workdir(const std::string& name)
{
  return (std::filesystem::temp_directory_path() /
          ("ccnbd-test-fem-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

void check(const std::vector<ccnbd::fem::ValidationCase>& cases)
{
  ASSERT_FALSE(cases.empty());
  for (const auto& c : cases)
  {
    std::cout << c.name << ": computed " << c.computed << ", reference " << c.expected << ", error "
              << 100 * c.error << " % (tolerance " << 100 * c.tolerance << " %), " << c.n_dofs
              << " DoFs, " << c.wall_s << " s; " << c.detail << "\n";
    EXPECT_LE(std::abs(c.error), c.tolerance) << c.name;
    EXPECT_EQ(c.pass, std::abs(c.error) <= c.tolerance);
  }
}
} // namespace

TEST(Validation, PennyCrackAlongTheFrontWithin1Percent)
{
  check(ccnbd::fem::validate_penny(0, workdir("penny")));
}

TEST(Validation, EdgeCrackAgainstTadaWithin1p5Percent)
{
  check(ccnbd::fem::validate_edge_crack(0, workdir("edge")));
}

TEST(Validation, CrackedBrazilianDiscSmallCrackLimit)
{
  check(ccnbd::fem::validate_brazilian(0, workdir("brazilian")));
}

TEST(Validation, IntegratedJEqualsComplianceGAndScaling)
{
  check(ccnbd::fem::validate_energy_and_scaling(0, workdir("energy")));
}
