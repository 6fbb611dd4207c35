// The compliance definition of Y* on one mesh family (ystar.compliance = morph, issue 27 item 5):
// G = (P^2/2) dC/dA = -dPi/dA from the mesh of each crack length morphed by +-delta along the
// crack must agree with the energy-averaged definition G_avg = int J ds / L, since both are the
// same derivative. Measured on C-8 (docs/fem-ystar.md, "Compliance on one mesh"): the default
// sweep's Y*_min 1.10763 (compliance, forward difference) against 1.10569 (energy), +0.17 %;
// pointwise +0.04 ... +0.52 % at the unflagged crack lengths of the sweep (central difference:
// +0.14 % and +0.01 ... +0.50 %), up to +0.59 % (central) at alpha 0.525, not a sweep point; at
// h_front = 0.35 mm 0.02 % (central).
// The old definition (a polynomial of U across the meshes of the sweep) was 12 % off on C-8.
#include "ccnbd/fem/ystar.hpp"

#include "fem_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace ccnbd;

namespace
{
fem::YstarResult run(const std::string& name, int n, double lo, double hi, double h_front)
{
  auto fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", std::to_string(n));
  fp.set("ystar.alpha_min", std::to_string(lo));
  fp.set("ystar.alpha_max", std::to_string(hi));
  auto mp = fem::ystar_mesh_parameters(); // the default level (h_front 0.5 mm)
  if (h_front > 0)
    mp.set("mesh.h_front", std::to_string(h_front));
  return fem::compute_ystar(test::dazhou_specimen("C-8"), fp, mp,
                            test::workdir("ystar_compliance", name));
}
} // namespace

TEST(YstarCompliance, OneMeshFamilyAgreesWithTheEnergyDefinitionAtTheDefaultLevel)
{
  // the default level: mesh, n_alpha and alpha range of `ccnbd ystar` (about 45 s)
  const auto r = fem::compute_ystar(test::dazhou_specimen("C-8"), fem::ystar_parameters(),
                                    fem::ystar_mesh_parameters(),
                                    test::workdir("ystar_compliance", "default"));
  ASSERT_GE(r.curve.size(), 10u);
  int unflagged = 0;
  for (const auto& p : r.curve)
  {
    std::cout << "alpha " << p.alpha << ": Y*_energy " << p.Y_energy << ", Y*_compliance "
              << p.Y_compliance << " (" << 100 * (p.Y_compliance / p.Y_energy - 1) << " %)"
              << (p.flags.empty() ? "" : " flagged") << "\n";
    ASSERT_GT(p.G_compliance, 0);
    if (!p.flags.empty()) // front_too_short, near_alpha1: the rings reach past the front
      continue;
    ++unflagged;
    // 0.7 %: the largest measured pointwise difference on this mesh family (0.59 % at alpha
    // 0.525) with a margin; at the sweep's own points the largest is 0.52 %
    EXPECT_NEAR(p.Y_compliance / p.Y_energy, 1.0, 0.007) << "alpha " << p.alpha;
  }
  EXPECT_GE(unflagged, 8);
  // the quantity the table and K_IC use: Y*_min by the two definitions, within 0.5 % (0.17 %)
  std::cout << "Y*_min: energy " << r.minima[0].ymin << ", compliance " << r.minima[3].ymin << "\n";
  EXPECT_NEAR(r.minima[3].ymin / r.minima[0].ymin, 1.0, 0.005);
}

TEST(YstarCompliance, ConvergesToTheEnergyDefinitionOnAFinerMesh)
{
  const auto r = run("fine", 1, 0.525, 0.525, 0.35e-3);
  ASSERT_EQ(r.curve.size(), 1u);
  const auto& p = r.curve[0];
  std::cout << "h_front 0.35 mm: Y*_energy " << p.Y_energy << ", Y*_compliance " << p.Y_compliance
            << " (" << 100 * (p.Y_compliance / p.Y_energy - 1) << " %)\n";
  EXPECT_NEAR(p.Y_compliance / p.Y_energy, 1.0, 0.001);
}

TEST(YstarCompliance, ForwardDifferenceAgreesWithCentral)
{
  // the default forward difference (one morphed solve) against the central one (two): on the
  // C-8 sweep they differ by +0.006 ... +0.06 % (the O(delta) term), docs/fem-ystar.md
  const auto once = [](const char* difference)
  {
    auto fp = fem::ystar_parameters();
    fp.set("ystar.n_alpha", "1");
    fp.set("ystar.alpha_min", "0.525");
    fp.set("ystar.alpha_max", "0.525");
    fp.set("ystar.compliance_difference", difference);
    return fem::compute_ystar(test::dazhou_specimen("C-8"), fp, fem::ystar_mesh_parameters(),
                              test::workdir("ystar_compliance", difference))
        .curve.at(0);
  };
  const auto f = once("forward"), c = once("central");
  std::cout << "alpha 0.525: Y*_C forward " << f.Y_compliance << ", central " << c.Y_compliance
            << " (" << 100 * (f.Y_compliance / c.Y_compliance - 1) << " %)\n";
  EXPECT_EQ(f.Y_energy, c.Y_energy); // the same mesh and solve
  EXPECT_NEAR(f.Y_compliance / c.Y_compliance, 1.0, 1e-3);
  EXPECT_NE(f.Y_compliance, c.Y_compliance); // two different differences
}

TEST(YstarCompliance, OffAndPolyfitAreOptions)
{
  auto fp = fem::ystar_parameters();
  fp.set("ystar.n_alpha", "4");
  fp.set("ystar.compliance", "off");
  const auto off = fem::compute_ystar(test::dazhou_specimen("C-8"), fp, test::coarse_mesh(),
                                      test::workdir("ystar_compliance", "off"));
  for (const auto& p : off.curve)
    EXPECT_EQ(p.Y_compliance, 0.0);
  fp.set("ystar.compliance", "polyfit");
  const auto poly = fem::compute_ystar(test::dazhou_specimen("C-8"), fp, test::coarse_mesh(),
                                       test::workdir("ystar_compliance", "poly"));
  for (const auto& p : poly.curve)
  {
    EXPECT_GT(p.Y_compliance, 0.0);
    EXPECT_EQ(p.G_compliance, 0.0);
    EXPECT_DOUBLE_EQ(p.Y_energy, off.curve[&p - poly.curve.data()].Y_energy);
  }
}
