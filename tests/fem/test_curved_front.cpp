// Curved-front Y* (fem/curved_front.hpp), coarse meshes: a straight polyline reproduces the STCA
// (compute_ystar) on the 1/8 model, an asymmetric front goes to the 1/4 model, a symmetric one
// to the 1/8 model, and a front outside the ligament is an InputError naming the point.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ccnbd/meshes/validation_meshes.hpp"

#include "fem_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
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

// The check at the default mesh level (fem::ystar_mesh_parameters, h_front 0.5 mm): a
// straight front given as polylines of 3, 9 and 17 nodes against compute_ystar at the same
// alpha. Collinear nodes are dropped and a straight front is meshed as the STCA's crack, so the
// two paths solve one mesh: Y*_G, Y*_mid and mean K_I agree to the solver's precision whatever
// the node count. The tolerance is the 0.3 %. (Before, each node count was another mesh
// of the same crack and Y*_G scattered by -0.6..+0.12 %; the STCA's own Y*_G moves by 1.2 %
// when alpha changes by 2e-6 relative: docs/fem-curved.md.)
TEST(CurvedFront, StraightPolylinesOfThreeNodeCountsReproduceTheStcaAtTheDefaultLevel)
{
  const auto s  = c8();
  auto       fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "1");
  fp.set("ystar.alpha_min", "0.5");
  const auto mesh = fem::ystar_mesh_parameters();
  const auto stca = fem::compute_ystar(s, fp, mesh, workdir("stca9"));
  const auto setup =
      fem::curved_front_setup(s, fem::curved_front_parameters(), mesh, workdir("poly9"));
  const auto&  g = setup.geometry;
  const double a = 0.5 * s.R, zb = g.ligament_half_width(a);
  for (int n : {3, 9, 17})
  {
    std::vector<fem::Point2> f;
    for (int i = 0; i < n; ++i)
      f.push_back({a, -zb + 2 * zb * i / (n - 1.0)});
    const auto r = fem::curved_front_ystar(setup, f, "straight" + std::to_string(n), "polyline");
    std::cout << "default level, " << n << " nodes: Y*_G STCA " << stca.curve[0].Y_energy
              << " polyline " << r.Y_energy << "; mid " << stca.curve[0].Y_mid << " / " << r.Y_mid
              << "\n";
    EXPECT_EQ(r.model, meshes::Model::eighth);
    EXPECT_TRUE(r.straight_mesh) << n;
    EXPECT_NEAR(r.Y_energy / stca.curve[0].Y_energy, 1.0, 0.003) << n;
    EXPECT_NEAR(r.Y_mid / stca.curve[0].Y_mid, 1.0, 0.003) << n;
    EXPECT_NEAR(r.Y_meanK / stca.curve[0].Y_meanK, 1.0, 0.003) << n;
  }
}

// Collinear nodes are dropped within the tolerance only, and only a front x = a from z = 0 (or
// the lower edge) to the saw-cut edge counts as the STCA's straight front.
TEST(CurvedFront, CollinearNodesAndTheStraightFrontTest)
{
  const auto   g  = meshes::ChevronGeometry::from_notch(0.0369, 0.0305, 0.241 * 0.0369, 0.727 * 0.0369);
  const double a  = 0.5 * g.R, ze = g.ligament_half_width(a), tol = 1e-9 * g.R;
  std::vector<fem::Point2> f;
  for (int i = 0; i < 9; ++i)
    f.push_back({a, ze * i / 8.0});
  const auto d = fem::drop_collinear_nodes(f, tol);
  ASSERT_EQ(d.size(), 2u);
  double len = 0;
  EXPECT_TRUE(fem::straight_front_length(g, meshes::Model::eighth, d, tol, &len));
  EXPECT_EQ(len, a);
  EXPECT_FALSE(fem::straight_front_length(g, meshes::Model::quarter, d, tol, &len));
  auto kinked = f;
  kinked[4][0] += 1e-6; // 1 um: a real (if small) curvature is kept
  EXPECT_GT(fem::drop_collinear_nodes(kinked, tol).size(), 2u);
  auto tilted = d;
  tilted[1][0] += 1e-6;
  EXPECT_FALSE(fem::straight_front_length(g, meshes::Model::eighth, tilted, tol, &len));
  auto short_end = d;
  short_end[1][1] -= 1e-6; // end short of the saw-cut edge
  EXPECT_FALSE(fem::straight_front_length(g, meshes::Model::eighth, short_end, tol, &len));
}

// Past a1 the whole notch lies behind a straight front x = a over the full thickness: the crack
// is that of the centrally cracked Brazilian disc of half-length a. The same load (Hertz patch),
// rings and solver on the independently built validation mesh (make_brazilian_crack_mesh, free
// faces) must give the same Y*. The two meshes differ (size fields); the tolerance is the 0.3 %
// the issue asks of a straight front against the STCA (measured +0.04 %, docs/fem-curved.md).
TEST(CurvedFront, FrontPastAlpha1MatchesTheCrackedBrazilianDisc)
{
  const auto   s     = c8();
  const auto   dir   = workdir("through");
  const auto   setup = fem::curved_front_setup(s, fem::curved_front_parameters(), coarse_mesh(), dir);
  const auto&  g     = setup.geometry;
  const double a = 0.78 * s.R, h = 0.5 * g.B; // a1 = 0.727 R
  ASSERT_GT(a, g.a1);
  const auto r =
      fem::curved_front_ystar(setup, {{a, -h}, {a, 0.0}, {a, h}}, "through", "test polyline");
  EXPECT_EQ(r.model, meshes::Model::eighth);
  EXPECT_NEAR(r.alpha_equivalent, 0.78, 1e-9);
  EXPECT_NEAR(r.area_ligament, g.ligament_area(a), 1e-12);
  ASSERT_GE(r.eval.points.size(), 3u);
  EXPECT_TRUE(r.eval.points.back().end_point); // the face end is flagged like a saw-cut end
  EXPECT_TRUE(r.eval.points.back().on_free_surface);
  EXPECT_NEAR(r.eval.points.back().x[2], h, 1e-12);

  meshes::BrazilianCrackSpec b;
  b.R                = s.R;
  b.B                = s.B;
  b.a                = a;
  b.patch_half_width = setup.b_load;
  b.plane_strain     = false;
  b.h_front          = coarse_mesh().real("mesh.h_front");
  b.h_global         = coarse_mesh().real("mesh.h_global");
  const auto     info = meshes::make_brazilian_crack_mesh(b, dir + "/brazilian.msh", 9);
  const auto&    fp   = setup.fem_params;
  fem::Load      load;
  load.profile    = fem::Load::Profile::hertz;
  load.force      = 0.25 * setup.P;
  load.half_width = setup.b_load;
  fem::SolverOptions so;
  so.rel_tol         = fp.real("fem.rel_tol");
  so.max_iterations  = int(fp.integer("fem.max_iterations"));
  const auto   e     = fem::evaluate_front(info,
                                    setup.mat,
                                    load,
                                    int(fp.integer("fem.degree")),
                                    fp.real("rings.size_over_h") * b.h_front,
                                    int(fp.integer("rings.n")),
                                    fp.real("rings.tolerance"),
                                    so);
  const double Y_bd  = setup.scale * std::sqrt(setup.mat.plane_strain_modulus() * e.int_J / e.length);
  std::cout << "alpha 0.78: Y*_G CCNBD through-front " << r.Y_energy << ", Brazilian disc " << Y_bd
            << " (" << 100 * (r.Y_energy / Y_bd - 1) << " %)\n";
  EXPECT_NEAR(r.Y_energy / Y_bd, 1.0, 0.003); // measured +0.04 %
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


// The C-35 DEM front of the clean report (tests/meshes/data/front-dem-c35-peak.csv; quarter
// model, lower end on a face 1.5 mm from the loaded rim) made CG run 500/1500 iterations without
// converging at the default level, with J < 0 at 9 of 22 points: the 1/4 model had no support
// along z (a rigid z translation). With the u_z pin of evaluate_front the solve must converge in
// well-posed numbers of iterations (the 1/8 models take 29-47) on the coarse mesh, and a negative J, were
// there one, is flagged.
TEST(CurvedFront, QuarterModelPinRemovesTheZTranslation)
{
  const auto s     = test::dazhou_specimen("C-35");
  const auto setup = fem::curved_front_setup(
    s, fem::curved_front_parameters(), coarse_mesh(), workdir("c35"));
  const auto front =
    meshes::read_front_csv(CCNBD_SOURCE_DIR "/tests/meshes/data/front-dem-c35-peak.csv");
  const auto r = fem::curved_front_ystar(setup, front, "c35", "front-dem-c35-peak.csv");
  std::cout << "C-35 DEM front, coarse: " << r.eval.stats.n_dofs << " DoFs, "
            << r.eval.stats.iterations << " CG iterations, Y*_G " << r.Y_energy << ", flags:";
  for (const auto& f : r.flags)
    std::cout << " " << f;
  std::cout << "\n";
  EXPECT_EQ(r.model, meshes::Model::quarter);
  EXPECT_TRUE(r.eval.stats.converged);
  EXPECT_LT(r.eval.stats.iterations, 200);
  for (const auto& f : r.flags)
    EXPECT_NE(f, "solver_not_converged");
  int n_negative = 0;
  for (const auto& q : r.eval.points)
    n_negative += q.J_avg < 0;
  bool flagged = false;
  for (const auto& f : r.flags)
    flagged = flagged || f.rfind("negative_J", 0) == 0;
  EXPECT_EQ(flagged, n_negative > 0);
}
