// The iso-K iteration (fem/isok.hpp) on the penny crack, where the answer is known: a circle has
// uniform K = 2 sigma sqrt(a/pi) (Sneddon 1946), so the iteration must keep a circle while the
// area grows, and must pull an elliptical front towards a circle; and the CCNBD iteration must
// converge at one area. Coarse meshes (seconds each).
#include "ccnbd/core/error.hpp"
#include "ccnbd/fem/isok.hpp"
#include "ccnbd/meshes/ccnbd_mesh_penny.hpp"

#include "fem_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

using namespace ccnbd;

namespace
{
const double a0 = 0.01, sigma = 1e6;

std::string workdir()
{
  const auto d = std::filesystem::temp_directory_path() /
                 ("ccnbd-test-isok-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

fem::IsoKProblem penny_problem(int* solves)
{
  fem::IsoKProblem p;
  p.evaluate = [solves](const std::vector<fem::Point2>& nodes, const std::string& name)
  {
    meshes::PennyFrontSpec spec; // h_front = mean radius / 16 (the validation's level 0)
    const auto info = meshes::make_penny_front_mesh(spec, nodes, workdir() + "/" + name + ".msh");
    const fem::Material m{10e9, 0.25};
    fem::Load           load;
    load.pressure = -sigma;
    const auto e =
      fem::evaluate_front(info, m, load, 2, 0.08 * info.crack_length, 4, 0.02, {}, 2);
    ++*solves;
    fem::KProfile k;
    for (const auto& q : e.points)
    {
      k.x.push_back({q.x[0], q.x[2]});
      k.K.push_back(q.K_J);
      k.end.push_back(q.end_point); // both ends lie on symmetry planes: normally false
    }
    k.K_mean = std::sqrt(m.plane_strain_modulus() * e.int_J / e.length);
    return k;
  };
  p.area = [](const std::vector<fem::Point2>& f)
  {
    double s = 0; // shoelace over origin + front
    for (std::size_t i = 0; i + 1 < f.size(); ++i)
      s += f[i][0] * f[i + 1][1] - f[i + 1][0] * f[i][1];
    return 0.5 * s;
  };
  p.constrain = [](std::vector<fem::Point2>& f)
  {
    f.front()[1] = 0;
    f.back()[0]  = 0;
  };
  return p;
}

std::vector<fem::Point2> ellipse(double ax, double az, int n)
{
  std::vector<fem::Point2> f;
  for (int i = 0; i < n; ++i)
  {
    const double t = 0.5 * M_PI * i / (n - 1.0);
    f.push_back({ax * std::cos(t), az * std::sin(t)});
  }
  f.front()[1] = 0;
  f.back()[0]  = 0;
  return f;
}

double radius_spread(const std::vector<fem::Point2>& f)
{
  double lo = 1e300, hi = 0, mean = 0;
  for (const auto& p : f)
  {
    const double r = std::hypot(p[0], p[1]);
    lo = std::min(lo, r), hi = std::max(hi, r), mean += r / f.size();
  }
  return (hi - lo) / mean;
}
} // namespace

TEST(IsoK, PennyCrackStaysACircleWhileItGrows)
{
  int  solves = 0;
  auto p      = penny_problem(&solves);
  fem::IsoKOptions o;
  o.nodes          = 9;
  o.max_iterations = 2;     // two solves: one update of the shape is checked
  o.tolerance      = 1e-4; // never met at this mesh: the update always runs
  const auto   start  = ellipse(a0, a0, o.nodes);
  const double A      = p.area(start) * 1.2 * 1.2; // radius 1.2 a0
  const auto   f      = fem::relax_iso_k(p, start, A, o, "grow");
  EXPECT_EQ(solves, 2);
  EXPECT_FALSE(f.converged);
  EXPECT_NEAR(f.area / A, 1.0, 1e-6);
  std::cout << "radius spread " << radius_spread(f.nodes) << ", residual " << f.residual_fit
            << " (fit) " << f.residual_raw << " (points)\n";
  EXPECT_LT(radius_spread(f.nodes), 0.01); // still a circle within 1 %
  // the circle's K: Sneddon, within the validation's tolerance for K from J at level 0
  double r = 0;
  for (const auto& q : f.nodes)
    r += std::hypot(q[0], q[1]) / f.nodes.size();
  EXPECT_NEAR(f.profile.K_mean / (2 * sigma * std::sqrt(r / M_PI)), 1.0, 0.01);
  EXPECT_LT(f.residual_fit, 0.02);
}

TEST(IsoK, EllipticalFrontIsPulledTowardsACircle)
{
  int  solves = 0;
  auto p      = penny_problem(&solves);
  fem::IsoKOptions o;
  o.nodes          = 9;
  o.max_iterations = 3;
  o.tolerance      = 0.01;
  const auto start = ellipse(1.15 * a0, a0 / 1.15, o.nodes);
  const auto f     = fem::relax_iso_k(p, start, p.area(start), o, "ellipse");
  ASSERT_GE(f.history.size(), 2u);
  std::cout << "radius spread " << radius_spread(start) << " -> " << radius_spread(f.nodes)
            << "; residual " << f.history.front().residual_fit << " -> " << f.residual_fit << "\n";
  EXPECT_GT(f.history.front().residual_fit, 0.05); // an ellipse 1.15:1/1.15 has non-uniform K
  EXPECT_LT(f.residual_fit, 0.5 * f.history.front().residual_fit);
  EXPECT_LT(radius_spread(f.nodes), 0.5 * radius_spread(start));
}

TEST(IsoK, ShiftToAreaAndResampleKeepTheEnds)
{
  int        solves = 0;
  const auto p      = penny_problem(&solves);
  const auto c      = ellipse(a0, a0, 9);
  const auto s      = fem::shift_to_area(p, c, 2 * p.area(c), 1e-4);
  EXPECT_NEAR(p.area(s) / (2 * p.area(c)), 1.0, 1e-8);
  EXPECT_NEAR(std::hypot(s[4][0], s[4][1]) / a0, std::sqrt(2.0), 0.01);
  const auto r = fem::resample_nodes(s, 5);
  EXPECT_EQ(r.size(), 5u);
  EXPECT_DOUBLE_EQ(r.front()[0], s.front()[0]);
  EXPECT_DOUBLE_EQ(r.back()[1], s.back()[1]);
  EXPECT_EQ(solves, 0);
  EXPECT_THROW(meshes::make_penny_front_mesh({}, {{0.06, 0.0}, {0.0, 0.06}}, workdir() + "/x.msh"),
               InputError); // beyond Rc/2
}

// The CCNBD iteration (1/8 model, C-8) on the coarse mesh: from the straight front at alpha 0.5
// it must reach 1 % (max |K_fit/K_int - 1| over the interior points) within 5 solves, keeping
// the area and a front that is a graph x(z) (nodes moved along x: no folds, no waves).
// Measured 2026-12-14 at the default level: 4 solves per area (docs/fem-curved.md). The mesh is
// h_front 0.8 mm: on the 1.2 mm test mesh the model front (5.2 mm) is shorter than the outer
// ring, and since the q-domains slide along the saw-cut edge (rings.edge_slide, issue 26) its
// end-point J no longer carries the old bias that let the iteration settle there: it stalls at
// 2.2 % (measured 2026-12-22; 5 solves to 1 % at 0.8 mm, 4 at the default 0.5 mm).
TEST(IsoK, CcnbdFrontConvergesToOnePercentAtOneArea)
{
  const auto s    = test::dazhou_specimen("C-8");
  auto       mesh = test::coarse_mesh();
  mesh.set("mesh.h_front", "0.8e-3");
  const auto setup = fem::curved_front_setup(
      s, fem::isok_parameters(), mesh, test::workdir("isok", "ccnbd"));
  fem::IsoKOptions o;
  o.max_iterations = 5;
  o.tolerance      = 0.01;
  const auto fam   = fem::compute_isok_family(setup, o, {0.5}, false);
  ASSERT_EQ(fam.members.size(), 1u);
  const auto& f = fam.members[0].front;
  std::cout << "C-8 coarse, alpha 0.5: " << f.iterations << " solves, residual "
            << f.history.front().residual_fit << " -> " << f.residual_fit << " (fit), "
            << f.residual_raw << " (points)\n";
  EXPECT_TRUE(f.converged);
  EXPECT_LE(f.iterations, 5);
  EXPECT_NEAR(f.area / setup.geometry.ligament_area(0.5 * s.R), 1.0, 1e-6);
  for (std::size_t i = 0; i + 1 < f.nodes.size(); ++i)
    EXPECT_GT(f.nodes[i + 1][1], f.nodes[i][1]); // z increasing: a graph x(z)
}

// The report's budgeted call (isok_ymin_near): 3 areas around an STCA alpha_m on the coarse mesh,
// each from its neighbour's front. The fitted minimum is no higher than the smallest sampled Y*
// and lies inside the sampled range (else it is flagged); the solves are counted; a bad alpha_m
// is an InputError.
TEST(IsoK, BudgetedMinimumNearTheStcaAlphaM)
{
  const auto s     = test::dazhou_specimen("C-8");
  auto       fp    = fem::isok_parameters();
  fp.set("isok.max_iterations", "4");
  const auto setup = fem::curved_front_setup(
    s, fp, test::coarse_mesh(), test::workdir("isok", "budget"));
  const auto o = fem::isok_options(fp);
  EXPECT_THROW(fem::isok_ymin_near(setup, 0.9, o), InputError);
  fem::IsoKBudget b;
  b.max_areas = 3; // the test's budget: no extension
  const auto r = fem::isok_ymin_near(setup, 0.53, o, b);
  ASSERT_EQ(r.members.size(), 3u);
  double ysmall = 1e9;
  for (std::size_t k = 0; k < r.members.size(); ++k)
  {
    ysmall = std::min(ysmall, r.members[k].result.Y_energy);
    if (k > 0)
    {
      EXPECT_GT(r.members[k].alpha_equivalent, r.members[k - 1].alpha_equivalent);
    }
  }
  EXPECT_NEAR(r.members[1].alpha_equivalent, 0.53, 1e-12);
  EXPECT_GT(r.ymin, 0.9);
  EXPECT_LE(r.ymin, ysmall + 1e-12);
  if (r.fitted)
  {
    EXPECT_GE(r.alpha_eq, r.members.front().alpha_equivalent);
    EXPECT_LE(r.alpha_eq, r.members.back().alpha_equivalent);
  }
  else
  {
    EXPECT_FALSE(r.flags.empty());
  }
  int n = 0;
  for (const auto& m : r.members)
    n += m.front.iterations;
  EXPECT_EQ(n, r.solves);
  EXPECT_LE(r.solves, 3 * o.max_iterations);
  EXPECT_GT(r.cpu_s, 0);
  std::cout << "budget: Y*_min,iso " << r.ymin << " at " << r.alpha_eq << ", solves " << r.solves
            << " (" << r.members[0].front.iterations << ", " << r.members[1].front.iterations << ", "
            << r.members[2].front.iterations << "), " << r.cpu_s << " s CPU\n";
}

// The start of the next area of the family, geometry only (no mesh, no solve). Reproduces the
// 6-area family's stop (2026-12-14): the converged alpha 0.58 front of C-8, scaled about its node
// at z = 0 (the first scaled_front_start) onto alpha 0.62, has an end segment that passes the
// disc face before the saw-cut edge. The start re-parameterised on the new ligament (scaled
// about its end on the saw-cut edge) must reach every area of the default family and of the
// budgeted call from that front: end on the saw-cut edge (1e-9 m), area to 1e-6, a graph x(z).
TEST(IsoK, StartFrontAtTheNextAreaEndsOnTheSawCutEdge)
{
  const auto s     = test::dazhou_specimen("C-8");
  const auto setup = fem::curved_front_setup(
    s, fem::isok_parameters(), test::coarse_mesh(), test::workdir("isok", "start"));
  const auto& g    = setup.geometry;
  const auto  prob = fem::ccnbd_isok_problem(setup, std::make_shared<fem::CurvedFrontResult>());
  const auto  prev =
    meshes::read_front_csv(CCNBD_SOURCE_DIR "/tests/meshes/data/front-isok-c8-alpha0.58.csv");
  ASSERT_EQ(prev.size(), 9u);
  {
    // the old start at 0.62: x - x(0) and z scaled by zb_new/z_end, put at x(0) = a
    const double a = 0.62 * g.R, k = g.ligament_half_width(a) / prev.back()[1];
    std::vector<fem::Point2> old;
    for (const auto& q : prev)
      old.push_back({a + k * (q[0] - prev.front()[0]), k * q[1]});
    try
    {
      prob.constrain(old);
      ADD_FAILURE() << "the old start at 0.62 was expected to miss the saw-cut edge";
    }
    catch (const GeometryError& e)
    {
      EXPECT_NE(std::string(e.what()).find("does not reach the saw-cut edge"), std::string::npos);
    }
  }
  for (double alpha : {0.42, 0.46, 0.47, 0.50, 0.54, 0.59, 0.62, 0.64})
  {
    const double A     = g.ligament_area(alpha * g.R);
    auto         start = fem::resample_nodes(fem::scaled_front_start(g, prev, alpha), 9);
    prob.constrain(start);
    const double A0 = prob.area(start);
    const auto   f  = fem::shift_to_area(prob, start, A, 0.01 * g.ligament_half_width(alpha * g.R));
    SCOPED_TRACE("alpha " + std::to_string(alpha));
    EXPECT_NEAR(A0 / A, 1.0, 0.15); // the start is already close to the area
    EXPECT_NEAR(prob.area(f) / A, 1.0, 1e-6);
    EXPECT_EQ(f.front()[1], 0.0);
    EXPECT_NEAR(f.back()[0], g.notch_half_length(f.back()[1]), 1e-9); // on the saw-cut edge
    EXPECT_LT(f.back()[1], 0.5 * g.B);
    for (std::size_t i = 0; i + 1 < f.size(); ++i)
    {
      EXPECT_GT(f[i + 1][1], f[i][1]);        // a graph x(z)
      EXPECT_GE(f[i + 1][0], f[i][0] - 1e-12); // the shape kept: x rises towards the edge
    }
  }
  // an area the shifted front cannot reach before its end leaves the saw-cut edge at the disc
  // face is a clear error, not a silent wrong front
  auto far = fem::resample_nodes(fem::scaled_front_start(g, prev, 0.62), 9);
  prob.constrain(far);
  try
  {
    fem::shift_to_area(prob, far, 1.8 * g.ligament_area(0.62 * g.R), 1e-4);
    ADD_FAILURE() << "expected an InputError for an unreachable area";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("cannot reach the crack area"), std::string::npos)
      << e.what();
  }
}
