// Packing: dense (>= 0.58 solid fraction), no overlaps left, reproducible from the seed; bonds at
// relaxed distances (no prestress); the kerf is emptied and no bond crosses the notch.
#include "ccnbd/dem/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ccnbd::dem;

namespace
{
PackingOptions small_disc_options()
{
  PackingOptions o;
  o.radius_min     = 0.35e-3;
  o.radius_max     = 0.39e-3;
  o.density        = 3131;
  o.solid_fraction = 0.60;
  o.seed           = 7;
  o.threads        = 2;
  return o;
}
} // namespace

TEST(DemPacking, DenseWithoutOverlapAndReproducible)
{
  // R = 21 r: dense (0.59) with overlaps below 1e-3 r_min.
  const Shape disc{Shape::Axis::z, 8e-3, 6e-3};
  auto        o1    = small_disc_options();
  o1.solid_fraction = 0.59;
  o1.threads        = 1;
  PackingStats st;
  const auto   p = pack(disc, o1, &st);
  EXPECT_GE(st.solid_fraction, 0.58);
  EXPECT_LT(st.max_overlap, 1e-3 + 1e-12);
  std::cout << "particles " << st.particles << " solid fraction " << st.solid_fraction
            << " iterations " << st.iterations << " max overlap/rmin " << st.max_overlap << "\n";
  // Inside the shape.
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    EXPECT_LE(std::hypot(p.pos[i].x, p.pos[i].y) + p.radius[i], 8e-3 * (1 + 1e-12));
    EXPECT_LE(std::fabs(p.pos[i].z) + p.radius[i], 3e-3 * (1 + 1e-12));
  }
  // Reproducible from the seed, for 1 and 2 threads (a small disc, few iterations).
  const Shape small{Shape::Axis::z, 3e-3, 3e-3};
  auto        o    = small_disc_options();
  o.max_iterations = 1500;
  o.threads        = 1;
  const auto a     = pack(small, o);
  o.threads        = 2;
  const auto q     = pack(small, o);
  ASSERT_EQ(a.size(), q.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_EQ(a.pos[i].x, q.pos[i].x);
    EXPECT_EQ(a.pos[i].z, q.pos[i].z);
  }
  o.seed = 8;
  EXPECT_NE(pack(small, o).pos[0].x, a.pos[0].x);
  BondOptions bo;
  bo.modulus    = 2.5e9;
  bo.kn_over_ks = 2.5;
  bo.sigma_c = bo.tau_c = 20.5e6;
  const BondStore b     = make_bonds(p, bo);
  const double    coord = 2.0 * b.size() / p.size();
  std::cout << "bonds " << b.size() << " coordination " << coord << "\n";
  EXPECT_GT(coord, 4.0);
  for (std::size_t k = 0; k < b.size(); ++k)
    EXPECT_DOUBLE_EQ(b.length0[k], norm(p.pos[b.j[k]] - p.pos[b.i[k]]));
}

TEST(DemPacking, KerfAndNotch)
{
  const auto g = ccnbd::meshes::ChevronGeometry::from_notch(10e-3, 8e-3, 2.5e-3, 7e-3);
  // Mid-thickness: cut for |x| < a0, not beyond; at the faces: cut for |x| < a1.
  EXPECT_TRUE(in_kerf(g, 1e-3, {2.4e-3, 0.1e-3, 0}));
  EXPECT_FALSE(in_kerf(g, 1e-3, {2.6e-3, 0.1e-3, 0}));
  EXPECT_FALSE(in_kerf(g, 1e-3, {0, 0.6e-3, 0}));
  EXPECT_TRUE(in_kerf(g, 1e-3, {6.9e-3, 0, 4e-3}));
  EXPECT_FALSE(in_kerf(g, 1e-3, {7.1e-3, 0, 4e-3}));
  EXPECT_TRUE(crosses_notch(g, {1e-3, -0.4e-3, 0}, {1e-3, 0.4e-3, 0}));
  EXPECT_FALSE(crosses_notch(g, {3e-3, -0.4e-3, 0}, {3e-3, 0.4e-3, 0}));
  EXPECT_FALSE(crosses_notch(g, {1e-3, 0.1e-3, 0}, {1e-3, 0.4e-3, 0}));
}
