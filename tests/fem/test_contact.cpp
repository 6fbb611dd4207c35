// Hertz line contact of the platen on the disc rim (the FEM load patch).
#include "ccnbd/core/error.hpp"
#include "ccnbd/fem/contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ccnbd;

TEST(HertzContact, C8AtPeakLoad)
{
  // C-8: P = 5448.4 N, R = 36.9 mm, B = 30.5 mm; E = 3.66 GPa, nu = 0.28 (paper, Sect. 4.1).
  const auto c = fem::hertz_line_contact(5448.4, 36.9e-3, 30.5e-3, 3.66e9, 0.28);
  // b = sqrt(4 P R / (pi B E/(1 - nu^2))), evaluated independently here:
  const double b = std::sqrt(4 * 5448.4 * 36.9e-3 / (M_PI * 30.5e-3 * 3.66e9 / (1 - 0.28 * 0.28)));
  EXPECT_NEAR(c.half_width, b, 1e-12);
  EXPECT_NEAR(c.half_width, 1.45e-3, 0.01e-3); // the notes' figure, about 1.45 mm
  EXPECT_NEAR(c.half_angle_rad * 180 / M_PI, 2.26, 0.02);
  // Equilibrium: the elliptic pressure p0 sqrt(1 - x^2/b^2) integrates to P over the strip.
  EXPECT_NEAR(c.peak_pressure_Pa * M_PI / 2 * c.half_width * 30.5e-3, 5448.4, 1e-6);
}

TEST(HertzContact, ScalesWithTheSquareRootOfLoadAndSteelPlatenWidensIt)
{
  const auto c1 = fem::hertz_line_contact(1000, 0.04, 0.03, 10e9, 0.25);
  const auto c4 = fem::hertz_line_contact(4000, 0.04, 0.03, 10e9, 0.25);
  EXPECT_NEAR(c4.half_width / c1.half_width, 2.0, 1e-12);
  const auto steel = fem::hertz_line_contact(1000, 0.04, 0.03, 10e9, 0.25, 200e9, 0.3);
  EXPECT_GT(steel.half_width, c1.half_width);
  EXPECT_LT(steel.half_width, 1.05 * c1.half_width);
}

TEST(HertzContact, BadInputIsAnError)
{
  EXPECT_THROW(fem::hertz_line_contact(0, 0.04, 0.03, 10e9, 0.25), InputError);
  EXPECT_THROW(fem::hertz_line_contact(100, 0.04, 0.03, 10e9, 0.5), InputError);
  EXPECT_THROW(fem::hertz_line_contact(100, -0.04, 0.03, 10e9, 0.25), InputError);
}

TEST(FemBackend, BuiltAgainstDealII94AndPetsc)
{
  const auto v = fem::backend_versions();
  EXPECT_NE(v.find("deal.II 9.4"), std::string::npos) << v;
  EXPECT_NE(v.find("PETSc 3."), std::string::npos) << v;
}
