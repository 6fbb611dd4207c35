// Curved-front Y* (fem/curved_front.hpp), coarse meshes: a straight polyline reproduces the STCA
// (compute_ystar) on the 1/8 model, an asymmetric front goes to the 1/4 model, a symmetric one
// to the 1/8 model, and a front outside the ligament is an InputError naming the point.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"

#include "fem_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

using namespace ccnbd;

namespace
{
std::string workdir(const std::string& name)
{
  return test::workdir("curved", name);
}
Specimen c8()
{
  return test::dazhou_specimen("C-8");
}
using test::coarse_mesh;

/// Straight front x = a over the whole thickness, ends inside the notch (clipped at the edge).
std::vector<fem::Point2> straight(const meshes::ChevronGeometry& g, double a, int n = 9)
{
  const double             zb = 0.5 * g.ligament_width(a), ze = zb + 0.4 * (0.5 * g.B - zb);
  std::vector<fem::Point2> f;
  for (int i = 0; i < n; ++i)
    f.push_back({a, -ze + 2 * ze * i / (n - 1.0)});
  return f;
}
} // namespace

TEST(CurvedFront, StraightPolylineReproducesTheStcaWithinPointThreePercent)
{
  const auto s  = c8();
  auto       fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "1");
  fp.set("ystar.alpha_min", "0.55");
  const auto stca = fem::compute_ystar(s, fp, coarse_mesh(), workdir("stca"));

  const auto setup =
      fem::curved_front_setup(s, fem::curved_front_parameters(), coarse_mesh(), workdir("poly"));
  // three points over the whole thickness, ends inside the notch: clipped at both edges,
  // recognised as symmetric and halved, it is the STCA's crack and mesh exactly (a polyline with
  // intermediate vertices is another mesh of the same crack: 0.7 % on Y*_G at this coarse level)
  const auto r = fem::curved_front_ystar(
      setup, straight(setup.geometry, 0.55 * s.R, 3), "straight", "test polyline");
  EXPECT_EQ(r.model, meshes::Model::eighth); // symmetric: 1/8 model
  EXPECT_NEAR(r.alpha_equivalent, 0.55, 1e-6);
  EXPECT_NEAR(r.area_ligament, setup.geometry.ligament_area(0.55 * s.R), 1e-9);
  std::cout << "Y*_G STCA " << stca.curve[0].Y_energy << " polyline " << r.Y_energy << "; mid "
            << stca.curve[0].Y_mid << " / " << r.Y_mid << "\n";
  EXPECT_NEAR(r.Y_energy / stca.curve[0].Y_energy, 1.0, 0.003);
  EXPECT_NEAR(r.Y_mid / stca.curve[0].Y_mid, 1.0, 0.003);
  EXPECT_NEAR(r.Y_meanK / stca.curve[0].Y_meanK, 1.0, 0.003);
  EXPECT_TRUE(r.flags.empty()) << r.flags.front();
}

TEST(CurvedFront, AsymmetricFrontUsesTheQuarterModelAndSymmetricTheEighth)
{
  const auto  s     = c8();
  auto        fp    = fem::curved_front_parameters();
  const auto  setup = fem::curved_front_setup(s, fp, coarse_mesh(), workdir("asym"));
  const auto& g     = setup.geometry;
  // tilted front: x from 0.50 R (lower) to 0.58 R (upper edge side)
  std::vector<fem::Point2> tilted;
  const double             zb = 0.5 * g.ligament_width(0.5 * s.R);
  for (int i = 0; i <= 8; ++i)
  {
    const double t = i / 8.0, z = -0.9 * zb + 2 * 0.9 * zb * t;
    tilted.push_back({(0.50 + 0.08 * t) * s.R, z});
  }
  tilted.front() = fem::extend_to_notch_edge(g, tilted[1], tilted[0]);
  tilted.back()  = fem::extend_to_notch_edge(g, tilted[7], tilted[8]);
  const auto r   = fem::curved_front_ystar(setup, tilted, "tilted", "test polyline");
  EXPECT_EQ(r.model, meshes::Model::quarter);
  EXPECT_GT(r.asymmetry, 1e-3);
  // K grows where the front lags? the ends differ: the profile is not symmetric
  const auto& p = r.eval.points;
  ASSERT_GE(p.size(), 5u);
  EXPECT_LT(p.front().x[2], 0);
  EXPECT_GT(p.back().x[2], 0);
  EXPECT_GT(r.Y_energy, 0.8);
  EXPECT_LT(r.Y_energy, 1.5);
}

TEST(CurvedFront, FrontOutsideTheLigamentIsAClearError)
{
  const auto s = c8();
  const auto setup =
      fem::curved_front_setup(s, fem::curved_front_parameters(), coarse_mesh(), workdir("bad"));
  // x = 0.2 R lies inside the notch (a0 = 0.241 R) at mid-thickness
  std::vector<fem::Point2> f = {{0.30 * s.R, -0.010}, {0.20 * s.R, 0.0}, {0.30 * s.R, 0.010}};
  try
  {
    fem::curved_front_ystar(setup, f, "bad", "bad.csv");
    FAIL() << "no error";
  }
  catch (const InputError& e)
  {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.csv"), std::string::npos) << m;
    EXPECT_NE(m.find("ligament"), std::string::npos) << m;
  }
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(workdir("bad")) / "bad.msh"));
}
