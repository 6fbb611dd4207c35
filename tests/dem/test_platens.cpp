// Curved jaws (loading arcs, Platens::jaw_radius): the contact geometry against its closed form,
// and the fast platen path (candidates near a jaw) against the test of every particle.
#include "ccnbd/dem/scene.hpp"
#include "ccnbd/dem/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace ccnbd::dem;

namespace
{
// One free particle of radius r pressed by `delta` into the left jaw (radius Rj, apex at
// x_left = -4 mm) at the angle phi from the apex; the right jaw is 8 mm away.
Simulation particle_in_jaw(double phi, double delta, Vec3* normal, double* kn)
{
  const double  r = 0.4e-3, Rj = 6e-3, E = 2e9;
  ParticleStore p;
  p.resize(1);
  const Vec3 c = {-4e-3 + Rj, 0, 0}; // the left jaw's centre
  const Vec3 u = {-std::cos(phi), std::sin(phi), 0};
  p.radius[0]  = r;
  p.mass[0]    = 1e-6;
  p.inertia[0] = 1e-13;
  p.pos[0] = p.pos0[0] = c + (Rj - r + delta) * u;
  p.n_owned            = 1;
  Platens pl;
  pl.enabled    = true;
  pl.x_left     = -4e-3;
  pl.x_right    = 4e-3;
  pl.jaw_radius = Rj;
  pl.law        = PlatenContactLaw(E, 2.5, 0.5, 1.0);
  *normal       = -1.0 * u; // from the jaw towards its centre
  *kn           = pl.law.kn(r);
  SimulationOptions o;
  o.dt   = 1e-9;
  o.skin = 0.1 * r;
  return Simulation(p, BondStore{}, LinearContactLaw(E, 2.5, 0.5), o, pl);
}
} // namespace

TEST(DemPlatens, CurvedJawPushesAlongItsNormalWithTheSpringsForce)
{
  // 20 nm: its spring energy (5e-10 J) stays below the energy check's floor (no initial energy).
  const double delta = 2e-8;
  for (const double phi : {0.0, 0.3, -0.7})
  {
    Vec3       n;
    double     kn = 0;
    Simulation s  = particle_in_jaw(phi, delta, &n, &kn);
    s.step();
    const Vec3 F = s.particles().force[0];
    // Linear spring kn * overlap along the jaw's normal (no shear at rest); the overlap is a
    // difference of millimetres, so to 1e-8 of it.
    EXPECT_NEAR(F.x, kn * delta * n.x, 1e-8 * kn * delta) << phi;
    EXPECT_NEAR(F.y, kn * delta * n.y, 1e-8 * kn * delta) << phi;
    EXPECT_EQ(F.z, 0.0);
    // The left platen's load is the force's x component (its work is that times its travel).
    EXPECT_NEAR(s.platen_force_left(), F.x, 1e-12 * std::fabs(F.x)) << phi;
    EXPECT_EQ(s.platen_force_right(), 0.0);
  }
  // Apart by 20 nm: no force.
  Vec3       n;
  double     kn = 0;
  Simulation s  = particle_in_jaw(0.3, -delta, &n, &kn);
  s.step();
  EXPECT_EQ(s.particles().force[0].x, 0.0);
}

TEST(DemPlatens, JawsLoadTheTinyDiscWithTheBitsOfTestingEveryParticle)
{
  Scene scene = read_scene(CCNBD_SOURCE_DIR "/data/scenes/brazilian-tiny.toml");
  scene.params.set("platen.jaw_radius_ratio", "1.5", "test");
  const Specimen3D sp = build_specimen(scene, 2);
  ASSERT_DOUBLE_EQ(sp.platens.jaw_radius, 1.5 * 4e-3);
  Simulation x = [&]
  {
    SimulationOptions o = sp.options;
    o.threads           = 2;
    return Simulation(sp.particles, sp.bonds, sp.contact, o, sp.platens);
  }();
  Simulation y = [&]
  {
    SimulationOptions o = sp.options;
    o.threads           = 2;
    o.reference_paths   = true;
    return Simulation(sp.particles, sp.bonds, sp.contact, o, sp.platens);
  }();
  x.run(12000);
  y.run(12000);
  EXPECT_GT(x.platen_force(), 1.0); // the jaws carry load
  EXPECT_GT(x.broken_bonds(), 10);
  EXPECT_EQ(x.broken_bonds(), y.broken_bonds());
  EXPECT_EQ(x.platen_force(), y.platen_force());
  EXPECT_EQ(x.books().work, y.books().work);
  for (std::size_t i = 0; i < x.particles().size(); ++i)
  {
    EXPECT_EQ(x.particles().pos[i].x, y.particles().pos[i].x);
    EXPECT_EQ(x.particles().pos[i].y, y.particles().pos[i].y);
    EXPECT_EQ(x.particles().omega[i].z, y.particles().omega[i].z);
  }
  // The energy books close as with flat platens (docs/dem-model.md Sect. 8).
  EXPECT_LT(std::fabs(x.books().imbalance()), 0.02 * x.books().work);
}
