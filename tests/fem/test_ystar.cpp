// Y*(alpha) of the CCNBD (coarse meshes): the fitted minimum, the flags where the method fails,
// the reduced (1/8) against the quarter model, and the load-patch sensitivity being finite.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"

#include "fem_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

using namespace ccnbd;

namespace
{
std::string workdir(const std::string& name)
{
  return test::workdir("ystar", name);
}
Specimen c8()
{
  return test::dazhou_specimen("C-8");
}
using test::coarse_mesh;

bool has_flag(const fem::AlphaPoint& p, const std::string& f)
{
  return std::any_of(
      p.flags.begin(), p.flags.end(), [&](const std::string& s) { return s.rfind(f, 0) == 0; });
}
} // namespace

TEST(FitMinimum, FindsTheVertexOfAParabolaBetweenSamples)
{
  std::vector<double> x, y;
  for (int i = 0; i < 9; ++i)
  {
    x.push_back(0.3 + 0.05 * i);
    y.push_back(1.1 + 3.0 * (x.back() - 0.537) * (x.back() - 0.537));
  }
  const auto f = fem::fit_minimum(x, y, "energy");
  EXPECT_TRUE(f.interior);
  EXPECT_NEAR(f.alpha_m, 0.537, 1e-10);
  EXPECT_NEAR(f.ymin, 1.1, 1e-12);
  // a monotonic curve has no interior minimum: reported as such, not as a fitted one
  std::vector<double> yd{5, 4, 3, 2, 1, 0.5, 0.4, 0.3, 0.2};
  EXPECT_FALSE(fem::fit_minimum(x, yd, "energy").interior);
}

TEST(Ystar, FlagsFrontTooShortAndNearAlpha1AtTheEndsOfTheRange)
{
  auto fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "2");
  fp.set("ystar.alpha_min", "0.26");
  fp.set("ystar.alpha_max", "0.715");
  const auto r = fem::compute_ystar(c8(), fp, coarse_mesh(), workdir("ends"));
  ASSERT_EQ(r.curve.size(), 2u);
  EXPECT_TRUE(has_flag(r.curve[0], "front_too_short"));
  EXPECT_FALSE(has_flag(r.curve[0], "near_alpha1"));
  EXPECT_TRUE(has_flag(r.curve[1], "near_alpha1"));
  EXPECT_FALSE(has_flag(r.curve[1], "front_too_short"));
}

TEST(Ystar, FlagsRingsSolverAndLoadPatchAndIsCleanOtherwise)
{
  auto fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "1");
  fp.set("ystar.alpha_min", "0.55");
  const auto clean = fem::compute_ystar(c8(), fp, coarse_mesh(), workdir("clean"));
  EXPECT_TRUE(clean.curve[0].flags.empty()) << clean.curve[0].flags.front();
  EXPECT_TRUE(clean.curve[0].converged);
  EXPECT_GT(clean.curve[0].Y_energy, 0.9);
  EXPECT_LT(clean.curve[0].Y_energy, 1.4);

  fp.set("rings.tolerance", "1e-7"); // no real ring set agrees that well
  fp.set("fem.max_iterations", "2"); // and no AMG-CG converges in 2 steps
  fp.set("rings.size_over_h", "10"); // r_out = 5 * 12 mm reaches the platen at x = R
  const auto bad = fem::compute_ystar(c8(), fp, coarse_mesh(), workdir("bad"));
  EXPECT_TRUE(has_flag(bad.curve[0], "rings_disagree"));
  EXPECT_TRUE(has_flag(bad.curve[0], "solver_not_converged"));
  EXPECT_TRUE(has_flag(bad.curve[0], "domain_reaches_load_patch"));
}

TEST(Ystar, FlagsADomainReachingTheNotchWalls)
{
  // a 1 mm saw slot: rings of r_out up to 5 * 2.4 mm reach the slot walls beside the front
  // (b(a)/2 = 9 mm at alpha = 0.55) but not the platen 16 mm ahead
  auto fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "1");
  fp.set("ystar.alpha_min", "0.55");
  fp.set("rings.size_over_h", "2");
  auto m = coarse_mesh();
  m.set("mesh.kerf_width", "1e-3");
  const auto r = fem::compute_ystar(c8(), fp, m, workdir("kerf"));
  EXPECT_TRUE(has_flag(r.curve[0], "domain_reaches_notch_walls"));
  EXPECT_FALSE(has_flag(r.curve[0], "domain_reaches_load_patch"));
  // the time split is recorded for every solve
  EXPECT_GT(r.curve[0].t_total, 0);
  EXPECT_GE(r.curve[0].t_total,
            r.curve[0].t_mesh + r.curve[0].t_assemble + r.curve[0].t_precondition +
                r.curve[0].t_solve);
}

TEST(Ystar, MeshDefaultsAreTheChosenLevelOfTheMeshStudy)
{
  const auto m = fem::ystar_mesh_parameters();
  EXPECT_DOUBLE_EQ(m.real("mesh.h_front"), 0.5e-3);
  EXPECT_DOUBLE_EQ(m.real("mesh.h_global"), 8e-3);
  // every other mesh parameter keeps the meshes/ default
  const auto base = meshes::ccnbd_mesh_parameters();
  EXPECT_EQ(m.entries().size(), base.entries().size());
  EXPECT_DOUBLE_EQ(m.real("mesh.refine_layers"), base.real("mesh.refine_layers"));
  EXPECT_EQ(m.text("mesh.model"), base.text("mesh.model"));
}

TEST(Ystar, EighthModelAgreesWithQuarterModelWithinHalfAPercent)
{
  auto fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "1");
  fp.set("ystar.alpha_min", "0.55");
  auto m8 = coarse_mesh(), m4 = coarse_mesh();
  m4.set("mesh.model", "quarter");
  const auto r8 = fem::compute_ystar(c8(), fp, m8, workdir("m8"));
  const auto r4 = fem::compute_ystar(c8(), fp, m4, workdir("m4"));
  std::cout << "Y*_G eighth " << r8.curve[0].Y_energy << " quarter " << r4.curve[0].Y_energy
            << "; mid " << r8.curve[0].Y_mid << " / " << r4.curve[0].Y_mid << "\n";
  EXPECT_NEAR(r4.curve[0].Y_energy / r8.curve[0].Y_energy, 1.0, 0.005);
  EXPECT_NEAR(r4.curve[0].Y_mid / r8.curve[0].Y_mid, 1.0, 0.01);
}

TEST(Ystar, RejectsAnAlphaRangeOutsideTheChevron)
{
  auto fp = fem::ystar_parameters();
  fp.set("ystar.alpha_min", "0.2"); // below alpha0 = 0.241
  EXPECT_THROW(
      {
        try
        {
          fem::compute_ystar(c8(), fp, coarse_mesh(), workdir("range"));
        }
        catch (const InputError& e)
        {
          EXPECT_NE(std::string(e.what()).find("must lie inside (alpha0, alpha1)"),
                    std::string::npos);
          throw;
        }
      },
      InputError);
}
