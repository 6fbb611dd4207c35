// The second route of `ccnbd front ystar` (issue 26): the same mesh morphed by +-delta along the
// front's own in-plane normal, G = -dPi/dA with the swept area (curved_front.cpp, morph_spec;
// ystar_morph.cpp). On the penny crack the answer is known on a curved front: G = K^2/E' with
// K = 2 sigma sqrt(a/pi) (Sneddon 1946). The domain integral's q is built around each point's
// tangent line; with rings as large as the front's radius of curvature it drifts, the morph
// (q from the distance to the polyline itself) does not. Coarse meshes, seconds each.
#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/meshes/ccnbd_mesh_penny.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <unistd.h>

using namespace ccnbd;

namespace
{
const double a = 0.01, sigma = 1e6;

std::string workdir()
{
  const auto d = std::filesystem::temp_directory_path() /
                 ("ccnbd-test-morph-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

struct PennyRoutes
{
  double G_domain = 0, G_morph = 0, G_exact = 0;
};

/// The penny crack of radius a (quarter circle, both ends on symmetry planes) at h = a/16,
/// rings of size c = ring_c_over_a * a.
PennyRoutes penny(double ring_c_over_a, double delta_over_h, const std::string& name)
{
  std::vector<fem::Point2> circle;
  for (int i = 0; i <= 24; ++i)
  {
    const double t = 0.5 * M_PI * i / 24.0;
    circle.push_back({a * std::cos(t), a * std::sin(t)});
  }
  meshes::PennyFrontSpec spec; // h_front = a/16
  const auto info = meshes::make_penny_front_mesh(spec, circle, workdir() + "/" + name + ".msh");
  const fem::Material m{10e9, 0.25};
  fem::Load           load;
  load.pressure = -sigma;
  const auto e  = fem::evaluate_front(
    info, m, load, 2, ring_c_over_a * a, 4, 0.02, {}, 2, delta_over_h * info.h_front);
  const double K = 2 * sigma * std::sqrt(a / M_PI);
  PennyRoutes  r{e.int_J / e.length, e.G_morph, K * K / m.plane_strain_modulus()};
  std::cout << name << ": rings c = " << ring_c_over_a << " a, G domain " << r.G_domain
            << ", morph " << r.G_morph << ", exact " << r.G_exact << " J/m^2 ("
            << 100 * (r.G_domain / r.G_exact - 1) << " %, " << 100 * (r.G_morph / r.G_exact - 1)
            << " %), " << e.morph_moved << " vertices moved\n";
  EXPECT_TRUE(e.morph_converged);
  EXPECT_GT(e.morph_moved, 0u);
  return r;
}
} // namespace

// Small rings (the validation's c = 0.08 a, r_out = 0.4 a): both routes give the closed form.
TEST(CurvedFrontMorph, BothRoutesGiveThePennyCrackWithSmallRings)
{
  const auto r = penny(0.08, 0.02, "small");
  EXPECT_NEAR(r.G_domain / r.G_exact, 1.0, 0.02);
  EXPECT_NEAR(r.G_morph / r.G_exact, 1.0, 0.02);
  EXPECT_NEAR(r.G_morph / r.G_domain, 1.0, 0.01);
}

// Rings as large as the front's radius (r_out = a): the morph stays on the closed form.
TEST(CurvedFrontMorph, TheMorphStaysOnThePennyCrackWhereTheRingsReachTheCurvatureRadius)
{
  const auto small = penny(0.08, 0.02, "small_ref");
  const auto large = penny(0.2, 0.02, "large");
  EXPECT_NEAR(large.G_morph / large.G_exact, 1.0, 0.02);
  EXPECT_NEAR(large.G_morph / small.G_morph, 1.0, 0.01);
}

// A central difference: the size of the virtual extension does not matter.
TEST(CurvedFrontMorph, TheDerivativeDoesNotDependOnTheExtension)
{
  const auto a1 = penny(0.08, 0.01, "d01");
  const auto a4 = penny(0.08, 0.04, "d04");
  EXPECT_NEAR(a4.G_morph / a1.G_morph, 1.0, 1e-3);
}

// ---- the CCNBD (C-8, default front mesh h 0.5 mm; 5-6 s a front)
#include "ccnbd/fem/ystar.hpp"
#include "fem_test_support.hpp"

namespace
{
fem::CurvedFrontResult c8_front(const std::vector<fem::Point2>& f, const std::string& name,
                                int edge_slide)
{
  const auto s  = test::dazhou_specimen("C-8");
  auto       fp = fem::curved_front_parameters();
  fp.set("rings.edge_slide", std::to_string(edge_slide));
  const auto setup =
    fem::curved_front_setup(s, fp, fem::ystar_mesh_parameters(), test::workdir("morph", name));
  auto r = fem::curved_front_ystar(setup, f, name, "test front");
  std::cout << name << " (edge_slide " << edge_slide << "): Y*_energy domain integral "
            << r.Y_energy << ", morph " << r.Y_morph << " (" << 100 * r.morph_difference
            << " %)\n";
  return r;
}

bool has_flag(const fem::CurvedFrontResult& r, const std::string& f)
{
  for (const auto& x : r.flags)
    if (x.rfind(f, 0) == 0)
      return true;
  return false;
}
} // namespace

// A straight front x = 21 mm: the routes agree within the 0.5 % of front.morph_tolerance
// (measured +0.18 %) once the domain integral's q-domains slide along the saw-cut edge as the
// morph does; with the edge moved by the front's normal (rings.edge_slide = 0, the rule before
// issue 26) the end-point J is biased and they differ by 0.85 %.
TEST(CurvedFrontMorph, TheRoutesAgreeOnAStraightFrontOnlyWhenBothSlideAlongTheEdge)
{
  const std::vector<fem::Point2> f{{21e-3, 0.0}, {21e-3, 20e-3}};
  const auto slide = c8_front(f, "straight_slide", 1);
  EXPECT_TRUE(slide.morph_checked);
  EXPECT_LT(std::abs(slide.morph_difference), 0.005);
  EXPECT_FALSE(has_flag(slide, "energy_routes_disagree"));
  const auto old = c8_front(f, "straight_old", 0);
  EXPECT_GT(std::abs(old.morph_difference), 0.005);
  EXPECT_TRUE(has_flag(old, "energy_routes_disagree"));
  // the morph does not depend on the domain integral's rule: the same number both times
  EXPECT_NEAR(old.Y_morph / slide.Y_morph, 1.0, 1e-9);
}

// The strongly curved front x = 23 - 0.15 z^2 mm (radius of curvature 3.3 mm at z = 0, J rising
// tenfold to the edge): at this mesh the routes differ by 1.7 % and the front is flagged; the
// mesh study (docs/fem-curved.md "Two routes") shows both reaching ~1.046 as h -> 0.
TEST(CurvedFrontMorph, AStronglyCurvedFrontIsFlaggedWhereTheRoutesDisagree)
{
  std::vector<fem::Point2> f;
  for (int i = 0; i <= 40; ++i)
  {
    const double z = 0.4e-3 * i;
    f.push_back({23e-3 - 0.15e3 * z * z, z});
  }
  const auto r = c8_front(f, "parabola", 1);
  EXPECT_TRUE(has_flag(r, "energy_routes_disagree"));
  EXPECT_GT(r.morph_difference, 0.005);
  EXPECT_LT(r.morph_difference, 0.05);
}
