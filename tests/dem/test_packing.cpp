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

// The band tests' disc (R = 8 mm, B = 3 mm) and options: solid fraction 0.57, a short budget
// (test time; the C-8 band scenes relax to 1e-3), 1 thread; with bands of h = 2 mm, the given
// coarse radii.
const Shape band_disc{Shape::Axis::z, 8e-3, 3e-3};

PackingOptions band_options(double h, double coarse_min, double coarse_max)
{
  auto o              = small_disc_options();
  o.solid_fraction    = 0.57;
  o.max_iterations    = 2000;
  o.threads           = 1;
  o.band_half_width   = h;
  o.coarse_radius_min = coarse_min;
  o.coarse_radius_max = coarse_max;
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

TEST(DemPacking, BandVolumeClosedForm)
{
  const Shape disc{Shape::Axis::z, 10e-3, 4e-3};
  EXPECT_NEAR(band_volume(disc, 10e-3), disc.volume(), 1e-12 * disc.volume());
  EXPECT_NEAR(band_volume(disc, 20e-3), disc.volume(), 1e-12 * disc.volume());
  EXPECT_DOUBLE_EQ(band_volume(disc, 0), 0);
  // Thin band: a rectangle 2h x 2R (relative error h^2/(6 R^2)).
  EXPECT_NEAR(band_volume(disc, 1e-5), 2e-5 * 20e-3 * 4e-3, 1e-6 * 2e-5 * 20e-3 * 4e-3);
  // Half a disc: h = R sin(pi/6) = R/2 gives 2 (R^2 sqrt(3)/4 + R^2 pi/6) L.
  const double R = 10e-3;
  EXPECT_NEAR(band_volume(disc, 0.5 * R), 2 * (R * R * std::sqrt(3.0) / 4 + R * R * M_PI / 6) * 4e-3,
              1e-15);
}

TEST(DemPacking, MultiResolutionBand)
{
  // Fine radii only in |y| < h, coarse radii (1.5 x) outside; dense, no overlaps, reproducible
  // for 1 and 2 threads, and the uniform packing is unchanged when the band is off.
  const Shape& disc = band_disc;
  auto         o    = band_options(2e-3, 0.55e-3, 0.6e-3);
  PackingStats st;
  const auto   a = pack(disc, o, &st);
  std::cout << "multi-resolution: " << st.particles << " particles (" << st.coarse_particles
            << " coarse), solid fraction " << st.solid_fraction << ", max overlap/rmin "
            << st.max_overlap << ", " << st.iterations << " iterations\n";
  EXPECT_GE(st.solid_fraction, 0.57);
  EXPECT_LT(st.max_overlap, 0.1); // uniform packings of this size: ~0.04 (wall effect)
  ASSERT_GT(st.coarse_particles, 0);
  ASSERT_LT(st.coarse_particles, st.particles);
  // The fine particles fill the band's share of the volume: their volume / band volume equals
  // the coarse particles' volume / the rest, both the target fraction (to one particle).
  double vf = 0, vc = 0;
  long   fine_in_band = 0, fine = 0, coarse_in_band = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const double v  = 4.0 / 3.0 * M_PI * std::pow(a.radius[i], 3);
    const bool   in = std::fabs(a.pos[i].y) < o.band_half_width;
    if (a.radius[i] <= o.radius_max)
    {
      vf += v;
      ++fine;
      fine_in_band += in;
    }
    else
    {
      vc += v;
      coarse_in_band += std::fabs(a.pos[i].y) < o.band_half_width - a.radius[i];
    }
  }
  const double Vb = band_volume(disc, o.band_half_width);
  EXPECT_NEAR(vf / Vb, 0.57, 0.01);
  EXPECT_NEAR(vc / (disc.volume() - Vb), 0.57, 0.02);
  // Relaxation moves particles, but the band stays fine: most fine centres remain in it and no
  // coarse particle lies wholly inside it.
  EXPECT_GT(fine_in_band, 0.9 * fine);
  EXPECT_LT(coarse_in_band, 0.02 * st.coarse_particles + 1);
  o.threads     = 2;
  const auto b2 = pack(disc, o);
  ASSERT_EQ(a.size(), b2.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(a.pos[i].y, b2.pos[i].y) << i;
  // Band off: the coarse radii are ignored and the packing is the uniform one.
  auto u = small_disc_options();
  u.max_iterations = 200;
  u.threads        = 1;
  auto v           = u;
  v.coarse_radius_min = 0.55e-3;
  v.coarse_radius_max = 0.6e-3;
  const auto pu = pack(disc, u), pv = pack(disc, v);
  ASSERT_EQ(pu.size(), pv.size());
  for (std::size_t i = 0; i < pu.size(); ++i)
    ASSERT_EQ(pu.pos[i].x, pv.pos[i].x);
  // Bad coarse radii or a band as wide as the disc.
  auto bad              = o;
  bad.coarse_radius_min = 0;
  EXPECT_THROW(pack(disc, bad), std::invalid_argument);
  bad                 = o;
  bad.band_half_width = 8e-3;
  EXPECT_THROW(pack(disc, bad), std::invalid_argument);
}

TEST(DemPacking, GradedBandPutsEachRadiusRangeInItsZone)
{
  // Fine radii in |y| < 2 mm, transition radii (1.3 x) in 2 <= |y| < 4.5 mm, coarse radii
  // (1.7 x) beyond: each zone filled to the target fraction of its own volume, each range stays
  // in its zone after relaxation, the same for 1 and 2 threads; transition_half_width = 0 gives
  // the two-zone packing bit for bit.
  const Shape& disc       = band_disc;
  auto         o          = band_options(2e-3, 0.60e-3, 0.65e-3);
  o.transition_half_width = 4.5e-3;
  o.transition_radius_min = 0.46e-3;
  o.transition_radius_max = 0.50e-3;
  PackingStats st;
  const auto   a = pack(disc, o, &st);
  std::cout << "graded band: " << st.particles << " particles (" << st.transition_particles
            << " transition, " << st.coarse_particles << " coarse), solid fraction "
            << st.solid_fraction << ", max overlap/rmin " << st.max_overlap << "\n";
  EXPECT_GE(st.solid_fraction, 0.57);
  EXPECT_LT(st.max_overlap, 0.25); // short budget: three radius ranges relax more slowly (0.17)
  ASSERT_GT(st.transition_particles, 0);
  ASSERT_GT(st.coarse_particles, 0);
  // Relaxation moves particles across the zone edges (radii only 1.3 x apart swap places
  // easily: a zone 5 transition diameters wide loses up to a quarter of its centres to its
  // neighbours), but few particles lie wholly inside a zone of smaller radii.
  double v[3] = {0, 0, 0};
  long   n[3] = {0, 0, 0}, home[3] = {0, 0, 0}, inside[3] = {0, 0, 0};
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const double r = a.radius[i], y = std::fabs(a.pos[i].y);
    const int    k = r <= o.radius_max ? 0 : r <= o.transition_radius_max ? 1 : 2;
    const int    z = y < o.band_half_width ? 0 : y < o.transition_half_width ? 1 : 2;
    v[k] += 4.0 / 3.0 * M_PI * r * r * r;
    ++n[k];
    home[k] += z == k;
    inside[k] += k == 1 ? y < o.band_half_width - r : k == 2 ? y < o.transition_half_width - r : 0;
  }
  std::cout << "in their zone: fine " << home[0] << "/" << n[0] << ", transition " << home[1] << "/"
            << n[1] << ", coarse " << home[2] << "/" << n[2]
            << "; wholly inside a finer zone: " << inside[1] << " transition, " << inside[2]
            << " coarse\n";
  EXPECT_EQ(n[1], st.transition_particles);
  EXPECT_EQ(n[2], st.coarse_particles);
  const double V0 = band_volume(disc, o.band_half_width);
  const double V1 = band_volume(disc, o.transition_half_width) - V0;
  const double V2 = disc.volume() - V0 - V1;
  EXPECT_NEAR(v[0] / V0, 0.57, 0.01);
  EXPECT_NEAR(v[1] / V1, 0.57, 0.02);
  EXPECT_NEAR(v[2] / V2, 0.57, 0.02);
  EXPECT_GT(home[0], 0.85 * n[0]);
  EXPECT_GT(home[1], 0.7 * n[1]);
  EXPECT_GT(home[2], 0.8 * n[2]); // measured: 0.92, 0.80, 0.85 of the centres at home
  EXPECT_LT(inside[1], 0.05 * n[1] + 1);
  EXPECT_LT(inside[2], 0.05 * n[2] + 1);
  o.threads     = 2;
  const auto a2 = pack(disc, o);
  ASSERT_EQ(a.size(), a2.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(a.pos[i].y, a2.pos[i].y) << i;
  // No transition zone: the transition radii are ignored, the two-zone packing is unchanged.
  auto two = o, off = o;
  two.transition_half_width = 0;
  two.transition_radius_min = two.transition_radius_max = 0;
  off.transition_half_width                             = 0;
  two.max_iterations = off.max_iterations = 200;
  const auto p2 = pack(disc, two), p_off = pack(disc, off);
  ASSERT_EQ(p2.size(), p_off.size());
  for (std::size_t i = 0; i < p2.size(); ++i)
    ASSERT_EQ(p2.pos[i].x, p_off.pos[i].x) << i;
  // Bad zones: transition inside the band or beyond the disc, bad radii, no band at all.
  auto bad                  = o;
  bad.transition_half_width = 1.0e-3;
  EXPECT_THROW(pack(disc, bad), std::invalid_argument);
  bad.transition_half_width = 8e-3;
  EXPECT_THROW(pack(disc, bad), std::invalid_argument);
  bad                       = o;
  bad.transition_radius_max = 0.4e-3;
  EXPECT_THROW(pack(disc, bad), std::invalid_argument);
  bad                 = o;
  bad.band_half_width = 0;
  EXPECT_THROW(pack(disc, bad), std::invalid_argument);
}

TEST(DemPacking, CarvedBandKeepsTheUniformPackingsBand)
{
  // band_from_uniform: the particles of the uniform packing (same seed) whose centres lie in
  // |y| < h come back unchanged, bit for bit and in order, and the coarse radii fill the rest
  // (less a layer radius_max wide at the band's edge) to the target fraction around them,
  // relaxed to the tolerance; the same for 1 and 2 threads; without a band the flag is ignored
  // (the uniform packing).
  const Shape& disc   = band_disc;
  auto         o      = band_options(2e-3, 0.55e-3, 0.6e-3);
  o.band_from_uniform = true;
  auto u              = o;
  u.band_half_width   = 0; // the uniform packing of the same seed
  u.band_from_uniform = false;
  PackingStats su, st;
  const auto   full = pack(disc, u, &su);
  const auto   a    = pack(disc, o, &st);
  std::cout << "carved band: " << st.particles << " particles (" << st.coarse_particles
            << " coarse), solid fraction " << st.solid_fraction << ", max overlap/rmin "
            << st.max_overlap << ", " << st.iterations << " iterations (uniform " << su.iterations
            << ")\n";
  std::size_t k = 0;
  for (std::size_t i = 0; i < full.size(); ++i)
    if (std::fabs(full.pos[i].y) < o.band_half_width)
    {
      ASSERT_LT(k, a.size());
      ASSERT_EQ(a.radius[k], full.radius[i]) << i;
      ASSERT_EQ(a.pos[k].x, full.pos[i].x) << i;
      ASSERT_EQ(a.pos[k].y, full.pos[i].y) << i;
      ASSERT_EQ(a.pos[k].z, full.pos[i].z) << i;
      ++k;
    }
  ASSERT_GT(k, 100u);
  EXPECT_EQ(static_cast<long>(k), st.particles - st.coarse_particles);
  EXPECT_GT(st.iterations, su.iterations);
  // The rest: coarse radii only, to the target fraction of the volume beyond |y| = h + radius_max,
  // none wholly inside the band, the overlaps relaxed.
  double vc             = 0;
  long   coarse_in_band = 0;
  for (std::size_t i = k; i < a.size(); ++i)
  {
    ASSERT_GE(a.radius[i], o.coarse_radius_min) << i;
    vc += 4.0 / 3.0 * M_PI * std::pow(a.radius[i], 3);
    coarse_in_band += std::fabs(a.pos[i].y) < o.band_half_width - a.radius[i];
  }
  const double Vx = band_volume(disc, o.band_half_width + o.radius_max);
  EXPECT_NEAR(vc / (disc.volume() - Vx), 0.57, 0.01);
  double vf = 0;
  for (std::size_t i = 0; i < k; ++i)
    vf += 4.0 / 3.0 * M_PI * std::pow(a.radius[i], 3);
  EXPECT_NEAR(st.solid_fraction, (vf + vc) / disc.volume(), 1e-12);
  // The layer left out: 0.57 of the strip h <= |y| < h + radius_max (5 % of this small disc).
  const double Vb = band_volume(disc, o.band_half_width);
  EXPECT_NEAR(st.solid_fraction, 0.57 * (1 - (Vx - Vb) / disc.volume()), 0.01);
  EXPECT_LT(coarse_in_band, 0.02 * st.coarse_particles + 1);
  EXPECT_LT(st.max_overlap, 0.1); // short budget (the free band: 0.054; the C-8 scenes reach 1e-3)
  o.threads     = 2;
  const auto a2 = pack(disc, o);
  ASSERT_EQ(a.size(), a2.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(a.pos[i].y, a2.pos[i].y) << i;
  // No band: the flag is ignored.
  auto w               = u;
  w.max_iterations     = 200;
  auto wf              = w;
  wf.band_from_uniform = true;
  const auto pw = pack(disc, w), pf = pack(disc, wf);
  ASSERT_EQ(pw.size(), pf.size());
  for (std::size_t i = 0; i < pw.size(); ++i)
    ASSERT_EQ(pw.pos[i].x, pf.pos[i].x) << i;
}
