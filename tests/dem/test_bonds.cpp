// Two bonded particles driven kinematically (both velocities prescribed): the elastic response
// and the breakage load equal the closed-form parallel-bond answers (docs/dem-model.md Sect. 4)
// in tension, shear and bending.
#include "ccnbd/dem/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

using namespace ccnbd::dem;

namespace
{
constexpr double r = 0.37e-3, E = 2.5e9, ratio = 2.5, sigma_c = 20.5e6, tau_c = 20.5e6;

// A 64-bit linear congruential generator: uniform numbers in [-0.5, 0.5), the same everywhere.
struct Lcg
{
  std::uint64_t s;
  double        next()
  {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5;
  }
  Vec3 vec(double scale)
  {
    const double x = next(), y = next(), z = next();
    return {scale * x, scale * y, scale * z};
  }
};

struct Pair
{
  Simulation     sim;
  BondProperties q;
};

Simulation make_pair(const Vec3& v1, const Vec3& w0, const Vec3& w1, double tan_phi = 0)
{
  ParticleStore p;
  p.add(0, {0, 0, 0}, r, 3131);
  p.add(1, {2 * r, 0, 0}, r, 3131);
  p.fixed    = {1, 1};
  p.vel[1]   = v1;
  p.omega[0] = w0;
  p.omega[1] = w1;
  BondStore            b;
  const BondProperties q = ParallelBondLaw::make(r, r, 2 * r, E, ratio, 1.0, sigma_c, tau_c);
  b.resize(1);
  b.i[0]       = 0;
  b.j[0]       = 1;
  b.radius[0]  = q.radius;
  b.length0[0] = q.length0;
  b.kn[0]      = q.kn;
  b.ks[0]      = q.ks;
  b.sigma_c[0] = q.sigma_c;
  b.tau_c[0]   = q.tau_c;
  b.tan_phi[0] = tan_phi;
  SimulationOptions o;
  o.dt   = 1e-8;
  o.skin = 0.1 * r;
  return Simulation(p, b, LinearContactLaw(E, ratio, 0.5), o);
}

const BondProperties q0 = ParallelBondLaw::make(r, r, 2 * r, E, ratio, 1.0, sigma_c, tau_c);
} // namespace

TEST(DemBond, TensionElasticAndBreakAtTensileStrength)
{
  const double u_rate = 0.1; // m/s: 1e-9 m per step
  Simulation   s      = make_pair({u_rate, 0, 0}, {}, {});
  double       fmax   = 0;
  while (s.broken_bonds() == 0 && s.steps() < 20000)
  {
    s.step();
    if (s.bonds().intact[0])
    {
      fmax = std::max(fmax, s.bonds().fn[0]);
      // Elastic: F = kn_bar A (d - L0) and the force on particle 1 pulls it back.
      if (s.steps() == 1000)
      {
        // The force of a step acts at the positions before that step moved them.
        const double d = s.particles().pos[1].x - s.particles().pos[0].x - u_rate * 1e-8;
        EXPECT_NEAR(s.bonds().fn[0], q0.kn * q0.area() * (d - 2 * r), 1e-6 * s.bonds().fn[0]);
        EXPECT_NEAR(s.particles().force[1].x, -s.bonds().fn[0], 1e-9 * s.bonds().fn[0]);
      }
    }
  }
  ASSERT_EQ(s.events().size(), 1u);
  EXPECT_EQ(s.events()[0].mode, 1);
  const double F_c = sigma_c * q0.area(); // analytic breakage load
  EXPECT_NEAR(fmax, F_c, 1e-3 * F_c);
  const double step_force = q0.kn * q0.area() * u_rate * 1e-8;
  EXPECT_LE(fmax, F_c + 1e-9);
  EXPECT_GE(fmax, F_c - 1.01 * step_force);
  EXPECT_NEAR(
      s.events()[0].energy, 0.5 * F_c * F_c / (q0.kn * q0.area()), 2e-3 * s.events()[0].energy);
}

TEST(DemBond, ShearElasticAndBreakAtShearStrength)
{
  Simulation s    = make_pair({0, 0.2, 0}, {}, {});
  double     fmax = 0;
  while (s.broken_bonds() == 0 && s.steps() < 40000)
  {
    s.step();
    if (s.bonds().intact[0])
    {
      fmax = std::max(fmax, norm(s.bonds().fs[0]));
      if (s.steps() == 1000) // F_s = ks_bar A u for small u
        EXPECT_NEAR(norm(s.bonds().fs[0]),
                    q0.ks * q0.area() * 0.2 * 1e-8 * 1000,
                    1e-4 * norm(s.bonds().fs[0]));
    }
  }
  ASSERT_EQ(s.events().size(), 1u);
  EXPECT_EQ(s.events()[0].mode, 2);
  const double F_c = tau_c * q0.area();
  EXPECT_NEAR(fmax, F_c, 2e-3 * F_c);
}

// Eq. 16a: under compression the shear strength grows by tan(phi) times the normal stress. The
// pair is sheared and compressed at once; it breaks in shear when |F_s|/A reaches
// tau_c + (-F_n/A) tan(phi), well above the strength without friction angle.
TEST(DemBond, FrictionAngleRaisesTheShearStrengthUnderCompression)
{
  const double tan_phi = std::tan(30.0 * M_PI / 180.0);
  Simulation   s       = make_pair({-0.05, 0.2, 0}, {}, {}, tan_phi);
  double       fs = 0, fn = 0;
  while (s.broken_bonds() == 0 && s.steps() < 80000)
  {
    fs = norm(s.bonds().fs[0]);
    fn = s.bonds().fn[0];
    s.step();
  }
  ASSERT_EQ(s.events().size(), 1u);
  EXPECT_EQ(s.events()[0].mode, 2);
  const double A = q0.area(), strength = tau_c + (-fn / A) * tan_phi;
  EXPECT_LT(fn, 0);
  EXPECT_NEAR(fs / A, strength, 2e-3 * strength); // the last intact step is just below it
  EXPECT_GT(fs, 1.4 * tau_c * A);                 // no friction angle: tau_c A
}

TEST(DemBond, BendingElasticAndBreakAtBendingMoment)
{
  // Opposite spins about z: pure bending (no shear at the contact point).
  const double w    = 100.0; // rad/s
  Simulation   s    = make_pair({}, {0, 0, -w}, {0, 0, w});
  double       mmax = 0;
  while (s.broken_bonds() == 0 && s.steps() < 40000)
  {
    s.step();
    if (s.bonds().intact[0])
    {
      mmax = std::max(mmax, norm(s.bonds().mb[0]));
      if (s.steps() == 1000) // M = kn_bar I theta, theta = 2 w t
        EXPECT_NEAR(norm(s.bonds().mb[0]),
                    q0.kn * q0.inertia() * 2 * w * 1e-8 * 1000,
                    1e-9 * norm(s.bonds().mb[0]));
      EXPECT_LT(norm(s.bonds().fs[0]), 1e-12);
    }
  }
  ASSERT_EQ(s.events().size(), 1u);
  EXPECT_EQ(s.events()[0].mode, 1);
  const double M_c = sigma_c * q0.inertia() / q0.radius; // sigma = M R / I
  EXPECT_NEAR(mmax, M_c, 1e-3 * M_c);
}

TEST(DemBond, BrokenBondBecomesFrictionalContact)
{
  // Push the pair together after a tensile break: the contact carries compression.
  Simulation s = make_pair({0.1, 0, 0}, {}, {});
  while (s.broken_bonds() == 0)
    s.step();
  s.particles().vel[1] = {-0.1, 0, 0};
  for (int k = 0; k < 8000; ++k)
    s.step();
  EXPECT_GT(s.particles().force[1].x, 0); // pushed back: compressive contact
  EXPECT_GT(s.books().contact, 0);
}

// The time loop's fast path (precomputed constants and reciprocals) equals the reference law
// to rounding, over random kinematics and bond states, including the break index and mode.
TEST(DemBond, FastPathEqualsReferenceLaw)
{
  Lcg  g{12345};
  auto rnd  = [&] { return g.next(); };
  auto rvec = [&](double scale) { return g.vec(scale); };
  for (int t = 0; t < 1000; ++t)
  {
    const double ri = r * (1 + 0.2 * rnd()), rj = r * (1 + 0.2 * rnd());
    const Vec3   xi = rvec(r), xj = xi + Vec3{ri + rj, 0, 0} + rvec(0.1 * r);
    const auto   k  = PairKinematics::of(
        xi, xj, ri, rj, rvec(1e-2), rvec(1e-2), rvec(10.0), rvec(10.0), 1e-8);
    BondProperties q = ParallelBondLaw::make(
        ri, rj, ri + rj + 0.01 * r * rnd(), E, ratio, 1.0, sigma_c * (1 + 0.3 * rnd()), tau_c);
    q.tan_phi = t % 2 ? 0.0 : 1.0 + rnd(); // with and without friction angle (Eq. 16a)
    const BondForces s0{q.kn * q.area() * 1e-6 * rnd(), rvec(0.05), 1e-6 * rnd(), rvec(1e-5)};
    BondForces       a = s0, b = s0;
    const PairForce  fa = ParallelBondLaw::compute(k, q, a);
    const PairForce  fb = ParallelBondLaw::compute_fast(k, BondConstants::of(q), b);
    auto             near = [](double x, double y, double scale)
    { return std::fabs(x - y) <= 1e-12 * scale; };
    const double fsc = norm(fa.f_j) + 1e-30, msc = norm(fa.m_j) + norm(fa.m_i) + 1e-30;
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_TRUE(near(fa.f_j[c], fb.f_j[c], fsc));
      EXPECT_TRUE(near(fa.m_i[c], fb.m_i[c], msc));
      EXPECT_TRUE(near(fa.m_j[c], fb.m_j[c], msc));
      EXPECT_TRUE(near(a.fs[c], b.fs[c], fsc));
      EXPECT_TRUE(near(a.mb[c], b.mb[c], msc));
    }
    EXPECT_TRUE(near(a.fn, b.fn, fsc));
    EXPECT_TRUE(near(a.mt, b.mt, msc));
    EXPECT_TRUE(near(fa.energy, fb.energy, fa.energy));
    EXPECT_TRUE(near(fa.breaking, fb.breaking, fa.breaking));
    EXPECT_EQ(fa.mode, fb.mode);
  }
}

// The time loop's bond law on SIMD lanes gives the scalar fast path's bits, case by case: random
// kinematics and states, and the lanes' selects (no shear history, history along the normal,
// compression with a friction angle, tensile and shear breaks), over a count that leaves a
// partial last tile.
TEST(DemBond, LanesGiveTheScalarLawsBits)
{
  Lcg                       g{987654321};
  auto                      rnd  = [&] { return g.next(); };
  auto                      rvec = [&](double scale) { return g.vec(scale); };
  std::vector<BondLaneCase> cases;
  const long                n = bond_lane_width() * 125 + 3; // a partial last tile
  for (long t = 0; t < n; ++t)
  {
    BondLaneCase b;
    b.ri             = r * (1 + 0.2 * rnd());
    b.rj             = r * (1 + 0.2 * rnd());
    b.xi             = rvec(r);
    b.xj             = b.xi + Vec3{b.ri + b.rj, 0, 0} + rvec(0.1 * r);
    b.vi             = rvec(1e-2);
    b.vj             = rvec(1e-2);
    b.wi             = rvec(10.0);
    b.wj             = rvec(10.0);
    BondProperties q = ParallelBondLaw::make(b.ri,
                                             b.rj,
                                             b.ri + b.rj + 0.01 * r * rnd(),
                                             E,
                                             ratio,
                                             1.0,
                                             sigma_c * (1 + 0.3 * rnd()),
                                             tau_c);
    q.tan_phi        = t % 2 ? 0.0 : 1.0 + rnd();
    b.p              = q;
    b.s              = {q.kn * q.area() * 1e-6 * rnd(), rvec(0.05), 1e-6 * rnd(), rvec(1e-5)};
    switch (t % 7)
    {
    case 1:
      b.s.fs = {};
      break; // no shear history (rotate_into_plane returns it)
    case 2:
      b.s.mb = {};
      break;
    case 3: // history along the normal: its in-plane part is zero, so it is dropped
      b.xi   = {0, 0, 0};
      b.xj   = {0.5, 0, 0};
      b.s.fs = {0.01, 0, 0};
      b.s.mb = {-1e-6, 0, 0};
      break;
    case 4:
      b.xj = b.xi + Vec3{0.9 * (b.ri + b.rj), 0, 0};
      break; // compression (Eq. 16a)
    case 5:
      b.xj = b.xi + Vec3{1.2 * (b.ri + b.rj), 0, 0};
      break; // tensile break
    case 6:
      b.s.fs = rvec(50.0);
      break; // shear break
    default:
      break;
    }
    cases.push_back(b);
  }
  std::vector<BondLaneCase>    lanes = cases;
  const double                 dt    = 1e-8;
  const std::vector<PairForce> got   = compute_fast_in_lanes(lanes, dt);
  ASSERT_EQ(got.size(), cases.size());
  const auto bits = [](double x)
  {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
  };
  int modes[3] = {0, 0, 0}, breaks = 0;
  for (long t = 0; t < n; ++t)
  {
    const BondLaneCase& b = cases[t];
    const auto      kin   = PairKinematics::of(b.xi, b.xj, b.ri, b.rj, b.vi, b.vj, b.wi, b.wj, dt);
    BondForces      st    = b.s;
    const PairForce     f     = ParallelBondLaw::compute_fast(kin, BondConstants::of(b.p), st);
    const auto&     g     = got[t];
    const auto&     gs    = lanes[t].s;
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_EQ(bits(f.f_j[c]), bits(g.f_j[c])) << "case " << t;
      EXPECT_EQ(bits(f.m_i[c]), bits(g.m_i[c])) << "case " << t;
      EXPECT_EQ(bits(f.m_j[c]), bits(g.m_j[c])) << "case " << t;
      EXPECT_EQ(bits(st.fs[c]), bits(gs.fs[c])) << "case " << t;
      EXPECT_EQ(bits(st.mb[c]), bits(gs.mb[c])) << "case " << t;
    }
    EXPECT_EQ(bits(st.fn), bits(gs.fn)) << "case " << t;
    EXPECT_EQ(bits(st.mt), bits(gs.mt)) << "case " << t;
    EXPECT_EQ(bits(f.energy), bits(g.energy)) << "case " << t;
    EXPECT_EQ(bits(f.breaking), bits(g.breaking)) << "case " << t;
    EXPECT_EQ(f.mode, g.mode) << "case " << t;
    ++modes[f.mode];
    breaks += !(f.breaking < 1.0);
  }
  // The cases reach both modes and both sides of the strength.
  EXPECT_GT(modes[1], 50);
  EXPECT_GT(modes[2], 50);
  EXPECT_GT(breaks, 50);
  EXPECT_LT(breaks, n - 50);
}
