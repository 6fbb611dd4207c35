// The chevron geometry helper: saw radius of the Dazhou specimens, ligament width, inverse.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

using ccnbd::GeometryError;
using ccnbd::meshes::ChevronGeometry;

TEST(ChevronGeometry, DazhouSpecimensWereCutWithA60mmSaw)
{
  // Xu et al. do not state the saw; all four specimens must give Rs = 30.0 mm within 0.1 mm.
  const auto set = ccnbd::read_specimens(CCNBD_SOURCE_DIR "/data/dazhou-ccnbd.csv");
  for (const auto& s : set.specimens)
  {
    const auto g = ChevronGeometry::from_notch(s.R, s.B, s.a0(), s.a1());
    EXPECT_NEAR(g.Rs, 30.0e-3, 0.1e-3) << s.name;
    EXPECT_GE(g.zc, 0.5 * s.B) << s.name;
  }
}

TEST(ChevronGeometry, NotchLengthsAndLigamentWidthAtTheEnds)
{
  const double R = 1.0, B = 0.8;
  const auto   g = ChevronGeometry::from_notch(R, B, 0.25, 0.65);
  // Closed form: zc = (a1^2 - a0^2 + B^2/4)/B = 0.65, Rs = sqrt(a0^2 + zc^2) = 0.69642.
  EXPECT_NEAR(g.zc, 0.65, 1e-12);
  EXPECT_NEAR(g.Rs, std::sqrt(0.25 * 0.25 + 0.65 * 0.65), 1e-12);
  EXPECT_NEAR(g.notch_half_length(0.0), 0.25, 1e-12);
  EXPECT_NEAR(g.notch_half_length(0.5 * B), 0.65, 1e-12);
  EXPECT_NEAR(g.notch_half_length(-0.5 * B), 0.65, 1e-12);
  EXPECT_DOUBLE_EQ(g.ligament_width(0.25), 0.0);
  EXPECT_NEAR(g.ligament_width(0.65 - 1e-12), B, 1e-9);
  EXPECT_DOUBLE_EQ(g.ligament_width(0.9), B);
  // At a = 0.45 R the front spans z = +-0.1185 R (independent gmsh check, notes sect. 4).
  EXPECT_NEAR(g.ligament_width(0.45), 0.237, 5e-4);
}

TEST(ChevronGeometry, LigamentWidthIsMonotonicAndItsInverseIsExact)
{
  const auto g = ChevronGeometry::from_notch(36.9e-3, 30.5e-3, 0.241 * 36.9e-3, 0.727 * 36.9e-3);
  double     prev = -1;
  for (int k = 0; k <= 100; ++k)
  {
    const double a = g.a0 + (g.a1 - g.a0) * k / 100.0;
    const double b = g.ligament_width(a);
    EXPECT_GE(b, prev);
    prev = b;
    EXPECT_NEAR(g.crack_length_for_width(b), a, 1e-9);
    // The ligament edge lies on the saw circle: z = b/2 satisfies a^2 + (zc - z)^2 = Rs^2.
    if (k > 0 && k < 100)
      EXPECT_NEAR(a * a + std::pow(g.zc - 0.5 * b, 2), g.Rs * g.Rs, 1e-12);
  }
}

TEST(ChevronGeometry, LigamentAreaMatchesNumericalIntegration)
{
  const auto g = ChevronGeometry::from_notch(36.9e-3, 30.5e-3, 0.241 * 36.9e-3, 0.727 * 36.9e-3);
  const double a = 0.6 * 36.9e-3;
  const int    n = 20000;
  double       sum = 0;
  for (int k = 0; k < n; ++k)
    sum += g.ligament_width(g.a0 + (a - g.a0) * (k + 0.5) / n) * (a - g.a0) / n;
  EXPECT_NEAR(g.ligament_area(a), sum, 1e-6 * sum);
  EXPECT_DOUBLE_EQ(g.ligament_area(g.a0), 0.0);
  EXPECT_NEAR(g.ligament_area(g.a1 + 1e-3), g.ligament_area(g.a1) + g.B * 1e-3, 1e-12);
}

// The straight front of a given crack area (used by the G-method's alpha_eq and the curved-front
// straight-front check) inverts ligament_area inside the chevron and past a1; no area -> a0.
TEST(ChevronGeometry, StraightFrontForAreaInvertsTheLigamentArea)
{
  const auto g = ChevronGeometry::from_notch(36.9e-3, 30.5e-3, 0.241 * 36.9e-3, 0.727 * 36.9e-3);
  for (double a : {g.a0 + 1e-4, 0.3 * 36.9e-3, 0.53 * 36.9e-3, g.a1 - 1e-5, g.a1 + 2e-3})
    EXPECT_NEAR(g.straight_front_for_area(g.ligament_area(a)), a, 1e-9);
  EXPECT_DOUBLE_EQ(g.straight_front_for_area(0.0), g.a0);
  EXPECT_DOUBLE_EQ(g.straight_front_for_area(-1.0), g.a0);
}

TEST(ChevronGeometry, SawInverseRecoversTheNotch)
{
  const auto g = ChevronGeometry::from_notch(36.9e-3, 30.5e-3, 0.241 * 36.9e-3, 0.727 * 36.9e-3);
  const auto h = ChevronGeometry::from_saw(g.R, g.B, g.Rs, g.cut_depth());
  EXPECT_NEAR(h.a0, g.a0, 1e-12);
  EXPECT_NEAR(h.a1, g.a1, 1e-12);
  EXPECT_NEAR(h.zc, g.zc, 1e-12);
}

namespace
{
std::string error_of(double R, double B, double a0, double a1)
{
  try
  {
    ChevronGeometry::from_notch(R, B, a0, a1);
  }
  catch (const GeometryError& e)
  {
    return e.what();
  }
  return "";
}
std::string saw_error_of(double R, double B, double Rs, double h)
{
  try
  {
    ChevronGeometry::from_saw(R, B, Rs, h);
  }
  catch (const GeometryError& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(ChevronGeometry, OutOfRangeGeometryIsAClearError)
{
  EXPECT_NE(error_of(0.0369, 0.0305, 0.009, 0.0369).find("a1 = 36.9 mm must be smaller than R = "
                                                         "36.9 mm"),
            std::string::npos);
  EXPECT_NE(error_of(0.0369, 0.0305, 0.02, 0.02).find("a0 = 20 mm must be smaller than a1"),
            std::string::npos);
  EXPECT_NE(error_of(0.0369, 0.0305, -0.001, 0.02).find("a0 = -1 mm must be positive"),
            std::string::npos);
  EXPECT_NE(error_of(0.0369, 0.0, 0.009, 0.02).find("B = 0 mm must be positive"), std::string::npos);
  // a1^2 - a0^2 < B^2/4: the saw centre would lie inside the disc.
  EXPECT_NE(error_of(0.0369, 0.0305, 0.009, 0.012).find("saw centre inside the disc"),
            std::string::npos);
  EXPECT_NE(saw_error_of(0.0369, 0.0305, 0.03, 0.01).find("does not reach mid-thickness"),
            std::string::npos);
  EXPECT_NE(saw_error_of(0.0369, 0.0305, 0.03, 0.031).find("exceeds the saw radius"),
            std::string::npos);
  EXPECT_NE(saw_error_of(0.0369, 0.0305, 0.05, 0.03).find("cut through the rim"),
            std::string::npos);
}
