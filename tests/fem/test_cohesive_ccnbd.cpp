// Cohesive model of the whole CCNBD test (fem/cohesive_ccnbd.hpp) on a very coarse 1/8 model of
// C-8 (notch alone, h_front 3 mm, h_global 10 mm, P1: ~300 nodes): the first peak and its
// post-peak under opening control (snap-back traced, energy balance < 1 %), P_max the same under
// displacement control (< 1 %, the jump detected), and the inverse problem recovering a known G_c
// from a synthetic P_max. The numbers of this mesh are not converged (docs/cohesive.md Sect. 6);
// the tests check the scheme, not the specimen.
#include "ccnbd/fem/cohesive_ccnbd.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "fem_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ccnbd;
using namespace ccnbd::fem;

namespace
{
constexpr double GMETHOD_TOL = 0.25; // process-zone bias of the G-method, docs/cohesive.md
ParameterSet coarse_params(const std::string& mode)
{
  auto p = cohesive_parameters();
  p.set("fem.degree", "1");
  p.set("control.mode", mode);
  return p;
}
} // namespace

TEST(CohesiveCcnbd, OpeningControlPassesThePeakWithClosedEnergyBooks)
{
  ensure_mpi();
  const auto s  = test::dazhou_specimen("C-8");
  const auto mp = test::cohesive_tiny_mesh();
  const auto ro = run_ccnbd_cohesive(s, coarse_params("opening"), mp,
                                     test::workdir("coh", "open"));
  const auto& r = ro.run;
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_TRUE(r.peak_passed);
  ASSERT_GT(r.peak_step, 1);
  // the post-peak is traced: several steps below the peak, and (snap-back) the load-line
  // displacement falls below its value at the peak
  int  post = 0;
  bool back = false;
  for (const auto& st : r.steps)
    if (st.step > r.peak_step)
    {
      ++post;
      back = back || st.displacement < r.displacement_at_peak * (1 - 1e-3);
    }
  EXPECT_GE(post, 5);
  EXPECT_TRUE(back) << "no snap-back on the opening-controlled post-peak branch";
  double worst = 0;
  for (const auto& st : r.steps)
    worst = std::max(worst, st.balance_error);
  EXPECT_LT(worst, 1e-2);
  // fronts per step, the front at the peak on the chevron (between a0 and R)
  ASSERT_EQ(ro.fronts.size(), r.steps.size());
  for (const auto& p : ro.fronts[r.peak_step].xz)
  {
    EXPECT_GE(p[0], s.a0() - 1e-9);
    EXPECT_LE(p[0], s.R);
  }

  // the G-method on the model's own books (paper Eq. 2-3): least squares of D against the
  // cracked area over the post-peak steps (plain normal equations here, compare::linear_fit in
  // the CLI) returns G_c up to the bias of the process zone, whose size changes as the front runs
  const auto pts = gmethod_points(ro);
  ASSERT_GE(pts.size(), 5u);
  double ma = 0, md = 0;
  for (const auto& p : pts)
  {
    ma += p[0] / pts.size();
    md += p[1] / pts.size();
  }
  double sxx = 0, sxy = 0;
  for (const auto& p : pts)
  {
    sxx += (p[0] - ma) * (p[0] - ma);
    sxy += (p[0] - ma) * (p[1] - md);
  }
  // the zone shrinks as the crack runs into the compressive zone: D_zone falls while A grows,
  // so the slope lies below G_c (measured: 0.84 G_c here, 0.79 G_c with P2; docs/cohesive.md)
  EXPECT_LT(sxy / sxx, ro.law.G_c);
  EXPECT_GT(sxy / sxx, (1 - GMETHOD_TOL) * ro.law.G_c);

  // displacement control: the same first peak (within 1 %) and the jump after it detected
  const auto rd = run_ccnbd_cohesive(s, coarse_params("displacement"), mp,
                                     test::workdir("coh", "disp"));
  ASSERT_TRUE(rd.run.peak_passed) << rd.run.failure;
  EXPECT_NEAR(rd.run.P_max, r.P_max, 1e-2 * r.P_max);
  // past the peak displacement control meets the snap-back: either it jumps across (energy not
  // booked: flagged) or its step collapses at the limit point (failure); never silent
  bool seen = rd.run.failure.find("snap-back suspected") != std::string::npos;
  for (const auto& f : rd.run.flags)
    seen = seen || f.find("unstable jump") != std::string::npos;
  EXPECT_TRUE(seen) << "the snap-back under displacement control was not reported: "
                    << rd.run.failure;
}

TEST(CohesiveCcnbd, InverseProblemRecoversAKnownFractureEnergy)
{
  ensure_mpi();
  const auto s    = test::dazhou_specimen("C-8");
  const auto mp   = test::cohesive_tiny_mesh();
  auto       cp   = coarse_params("opening");
  const double G_true = 60.0;
  // synthetic P_max: the forward run at G_true (stopping 3 % after the peak, as the inverse does)
  const auto fwd = run_ccnbd_cohesive(s, cp, mp, test::workdir("coh", "inv-fwd"), "", G_true,
                                      cp.real("inverse.stop_after_peak"));
  ASSERT_TRUE(fwd.run.peak_passed);
  cp.set("cohesive.G_c", "110"); // start far from the answer
  const auto inv = find_gc_for_pmax(s, fwd.run.P_max, cp, mp, test::workdir("coh", "inv"));
  ASSERT_TRUE(inv.converged);
  EXPECT_LE(inv.evaluations, 8);
  EXPECT_NEAR(inv.P_achieved, fwd.run.P_max, cp.real("inverse.rel_tol") * fwd.run.P_max);
  // P_max(G_c) is smooth and increasing: a 0.2 % match in P pins G_c to ~1 %
  EXPECT_NEAR(inv.G_c, G_true, 0.02 * G_true);
  const double Ep = cp.real("material.E") / (1 - std::pow(cp.real("material.nu"), 2));
  EXPECT_NEAR(inv.K_IC, std::sqrt(inv.G_c * Ep), 1e-9 * inv.K_IC);
}

// The zone-resolution flag (docs/cohesive.md Sect. 1, 8): l_cz/h is the smallest ratio over the
// run of Hillerborg's l_cz = E' G_c/sigma_t^2 to the node spacing h (the largest ligament face in
// the process zone over the element degree), and the run is flagged below control.min_elements_per_zone (4). On the tiny mesh (h_front 3 mm)
// at the report's sigma_t = 8 MPa the zone (l_cz 8.7 mm) is under-resolved (measured 2.28); at
// sigma_t = 4 MPa (l_cz 22 mm, 4x longer) it is resolved (5.7); runs stop 3 % after the peak as
// the inverse problem's forward runs do.
TEST(CohesiveCcnbd, ZoneResolutionFlagFollowsLczOverFaceSize)
{
  ensure_mpi();
  const auto s  = test::dazhou_specimen("C-8");
  const auto mp = test::cohesive_tiny_mesh();
  const auto run = [&](const std::string& sigma_t, double G_c, const std::string& min_el)
  {
    auto cp = coarse_params("opening");
    cp.set("cohesive.sigma_t", sigma_t);
    cp.set("control.min_elements_per_zone", min_el);
    return run_ccnbd_cohesive(s, cp, mp, test::workdir("coh", "res-" + sigma_t + "-" + min_el),
                              "", G_c, cp.real("inverse.stop_after_peak"))
        .run;
  };
  const auto flagged = [](const CohesiveResult& r)
  {
    for (const auto& f : r.flags)
      if (f.find("cohesive zone under-resolved") != std::string::npos)
        return true;
    return false;
  };
  const auto coarse = run("8e6", 140, "4");
  ASSERT_TRUE(coarse.peak_passed) << coarse.failure;
  const auto   cp0 = coarse_params("opening");
  const double Ep  = cp0.real("material.E") / (1 - std::pow(cp0.real("material.nu"), 2));
  EXPECT_NEAR(coarse.l_cz, Ep * 140 / (8e6 * 8e6), 1e-9 * coarse.l_cz);
  // the recorded ratio is the minimum over the steps of l_cz / h, h the node spacing: the
  // largest face in the zone over the element degree (P1 here)
  const double p     = double(cp0.integer("fem.degree"));
  double       ratio = 1e300;
  for (const auto& st : coarse.steps)
    if (st.h_zone_max > 0)
      ratio = std::min(ratio, coarse.l_cz * p / st.h_zone_max);
  EXPECT_NEAR(coarse.min_elements_per_zone, ratio, 1e-12 * ratio);
  EXPECT_LT(coarse.min_elements_per_zone, 4);
  EXPECT_TRUE(flagged(coarse));
  // the threshold is the parameter's: the same run at min_elements_per_zone = 2 is not flagged
  const auto lax = run("8e6", 140, "2");
  EXPECT_DOUBLE_EQ(lax.min_elements_per_zone, coarse.min_elements_per_zone);
  EXPECT_FALSE(flagged(lax));
  // a 4x longer zone on the same mesh (sigma_t 4 MPa, G_c 90 J/m^2): resolved, not flagged
  const auto fine = run("4e6", 90, "4");
  ASSERT_TRUE(fine.peak_passed) << fine.failure;
  EXPECT_GE(fine.min_elements_per_zone, 4);
  EXPECT_FALSE(flagged(fine));
}
