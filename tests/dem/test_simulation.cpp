// The time loop: energy conservation without damping, cell list == brute force, the same bits
// for 1 and 2 threads, fast contact paths == simple ones, the recorded bits of a plain build,
// restart == continuous, clear errors instead of NaNs, and the removal of loose fragments with
// their kinetic energy booked.
#include "ccnbd/dem/neighbors.hpp"
#include "ccnbd/dem/packing.hpp"
#include "ccnbd/dem/scene.hpp"
#include "ccnbd/dem/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

using namespace ccnbd::dem;

namespace
{
struct Assembly
{
  ParticleStore p;
  BondStore     b;
};

Assembly small_assembly(double strength)
{
  PackingOptions o;
  o.radius_min     = 0.35e-3;
  o.radius_max     = 0.39e-3;
  o.density        = 3131;
  o.solid_fraction = 0.50;
  o.max_iterations = 3000;
  o.seed           = 3;
  Assembly a;
  a.p = pack(Shape{Shape::Axis::z, 2.5e-3, 2.5e-3}, o);
  BondOptions bo;
  bo.modulus    = 2.5e9;
  bo.kn_over_ks = 2.5;
  bo.sigma_c = bo.tau_c = strength;
  a.b                   = make_bonds(a.p, bo);
  // Random velocities (seeded): a vibrating, spinning assembly.
  Random rng(5);
  for (std::size_t i = 0; i < a.p.size(); ++i)
  {
    a.p.vel[i]   = {rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
    a.p.omega[i] = (1.0 / 0.37e-3) * Vec3{rng.uniform() - 0.5, rng.uniform() - 0.5, 0};
  }
  return a;
}

Simulation make_sim(const Assembly& a, int threads, bool cell_list, double damping = 0)
{
  const LinearContactLaw law(2.5e9, 2.5, 0.5);
  SimulationOptions      o;
  o.dt        = 0.5 * Simulation::critical_time_step(a.p, a.b, law, nullptr);
  o.skin      = 0.1e-3;
  o.threads   = threads;
  o.cell_list = cell_list;
  o.damping   = damping;
  return Simulation(a.p, a.b, law, o);
}

// small_assembly with its topmost particle shot upwards at `speed`: its bonds break in tension
// and it leaves the escape box as a loose fragment.
Assembly assembly_with_projectile(double speed, std::size_t* projectile = nullptr)
{
  Assembly    a   = small_assembly(3e5);
  std::size_t top = 0;
  for (std::size_t i = 1; i < a.p.size(); ++i)
    if (a.p.pos[i].z > a.p.pos[top].z)
      top = i;
  a.p.vel[top] = {0, 0, speed};
  if (projectile)
    *projectile = top;
  return a;
}

// The tiny Brazilian test scene with platens (data/scenes/brazilian-tiny.toml), and a 2-thread
// simulation of it with the fast or the simple (reference) contact paths.
Specimen3D tiny_brazilian()
{
  return build_specimen(read_scene(CCNBD_SOURCE_DIR "/data/scenes/brazilian-tiny.toml"), 2);
}

Simulation tiny_sim(const Specimen3D& sp, bool reference_paths)
{
  SimulationOptions o       = sp.options;
  o.threads                 = 2;
  o.reference_paths         = reference_paths;
  return Simulation(sp.particles, sp.bonds, sp.contact, o, sp.platens);
}

void expect_same_bits(const Simulation& x, const Simulation& y)
{
  ASSERT_EQ(x.particles().size(), y.particles().size());
  for (std::size_t i = 0; i < x.particles().size(); ++i)
  {
    EXPECT_EQ(x.particles().pos[i].x, y.particles().pos[i].x);
    EXPECT_EQ(x.particles().pos[i].y, y.particles().pos[i].y);
    EXPECT_EQ(x.particles().pos[i].z, y.particles().pos[i].z);
    EXPECT_EQ(x.particles().omega[i].z, y.particles().omega[i].z);
  }
  EXPECT_EQ(x.books().work, y.books().work);
  EXPECT_EQ(x.books().bond, y.books().bond);
  EXPECT_EQ(x.books().damping, y.books().damping);
  EXPECT_EQ(x.books().kinetic, y.books().kinetic);
  EXPECT_EQ(x.books().ejected, y.books().ejected);
  EXPECT_EQ(x.ejected_particles(), y.ejected_particles());
  EXPECT_EQ(x.events().size(), y.events().size());
}
} // namespace

TEST(DemSimulation, UndampedElasticAssemblyConservesEnergy)
{
  const Assembly a = small_assembly(1e15); // unbreakable
  Simulation     s = make_sim(a, 1, true);
  s.step();
  const double e0 = s.books().internal();
  ASSERT_GT(e0, 0);
  double worst = 0;
  for (int k = 0; k < 4000; ++k)
  {
    s.step();
    worst = std::max(worst, std::fabs(s.books().internal() - e0) / e0);
  }
  std::cout << "particles " << a.p.size() << " bonds " << a.b.size()
            << " worst relative energy drift " << worst << "\n";
  EXPECT_LT(worst, 2e-3);
  EXPECT_GT(s.books().bond, 0.1 * e0); // energy really moves between kinetic and strain
}

TEST(DemSimulation, CellListEqualsBruteForce)
{
  Assembly a = small_assembly(1e15);
  for (int spread = 0; spread < 2; ++spread)
  {
    for (auto& r : a.p.radius)
      r *= 1.05; // denser neighbourhoods on the second pass
    const NeighborList c = neighbors_cell_list(a.p.pos, a.p.radius, 0.05e-3, 2);
    const NeighborList b = neighbors_brute_force(a.p.pos, a.p.radius, 0.05e-3);
    EXPECT_EQ(c.start, b.start);
    EXPECT_EQ(c.j, b.j);
    EXPECT_GT(c.j.size(), a.p.size());
    // Particles left out (removed fragments), on one and on three threads (the packing's order
    // is random, so the cell-ordered search writes the rows out of order).
    std::vector<std::uint8_t> skip(a.p.size(), 0);
    for (std::size_t i = 0; i < skip.size(); i += 7)
      skip[i] = 1;
    const NeighborList bs = neighbors_brute_force(a.p.pos, a.p.radius, 0.05e-3, &skip);
    EXPECT_LT(bs.j.size(), b.j.size());
    for (const int threads : {1, 3})
    {
      const NeighborList cs = neighbors_cell_list(a.p.pos, a.p.radius, 0.05e-3, threads, &skip);
      EXPECT_EQ(cs.start, bs.start);
      EXPECT_EQ(cs.j, bs.j);
    }
  }
  // And the same trajectory.
  const Assembly a2 = small_assembly(3e5);
  Simulation     x = make_sim(a2, 1, true, 0.3), y = make_sim(a2, 1, false, 0.3);
  x.run(1500);
  y.run(1500);
  EXPECT_GT(x.broken_bonds(), 0);
  expect_same_bits(x, y);
}

TEST(DemSimulation, OneAndTwoThreadsGiveTheSameBits)
{
  const Assembly a = small_assembly(3e5); // bonds break: events, contacts, friction
  Simulation     x = make_sim(a, 1, true, 0.3), y = make_sim(a, 2, true, 0.3);
  x.run(2000);
  y.run(2000);
  EXPECT_GT(x.broken_bonds(), 10);
  expect_same_bits(x, y);
  for (std::size_t k = 0; k < x.events().size(); ++k)
    EXPECT_EQ(x.events()[k].id_i, y.events()[k].id_i);
}

// The fast contact paths (a broken pair joins the contact lists in place; the gather reads only
// the touching contacts' slots) against the simple ones (lists rebuilt at every break, every
// candidate's slot read): the same bits over a Brazilian test of the tiny disc through its peak,
// where bonds break, crack faces touch and open again.
TEST(DemSimulation, FastContactPathsGiveTheSameBits)
{
  const Specimen3D sp = tiny_brazilian();
  Simulation       x = tiny_sim(sp, false), y = tiny_sim(sp, true);
  long       touching = 0, apart = 0;
  for (int k = 0; k < 24; ++k)
  {
    x.run(500);
    y.run(500);
    for (const auto t : x.contacts().touching)
      (t ? touching : apart) += 1;
  }
  std::cout << "broken " << x.broken_bonds() << " touching " << touching << " apart " << apart
            << " peak-side force " << x.platen_force() << " N\n";
  EXPECT_GT(x.broken_bonds(), 100);
  EXPECT_GT(touching, 300); // both kinds of candidate were there to gather or to skip
  EXPECT_GT(apart, 1000);
  expect_same_bits(x, y);
  EXPECT_EQ(x.platen_force(), y.platen_force());
  for (std::size_t i = 0; i < x.particles().size(); ++i)
  {
    EXPECT_EQ(x.particles().vel[i].x, y.particles().vel[i].x);
    EXPECT_EQ(x.particles().omega[i].x, y.particles().omega[i].x);
  }
}

// The engine's bits are those of the plain build of 172253f (GCC 12 -O3, no -march, before the
// fast contact paths; values recorded 2026-12-18 with that build): the tiny Brazilian disc, 2
// threads, 12 000 steps (through its peak, 263 broken bonds). The instruction set
// (CCNBD_NATIVE), the fast paths and the thread count must leave every bit as it was; a change
// of the physics, the packing or the compiler that moves one fails here and has to record new
// values, saying why in its commit.
TEST(DemSimulation, TinyBrazilianTestKeepsItsRecordedBits)
{
  Simulation x = tiny_sim(tiny_brazilian(), false);
  x.run(12000);
  EXPECT_EQ(x.broken_bonds(), 263);
  ASSERT_EQ(x.events().size(), 263u);
  EXPECT_EQ(x.platen_force(), 0x1.05bbab9b0b5b2p+3);
  EXPECT_EQ(x.books().work, 0x1.2414e40908962p-5);
  EXPECT_EQ(x.books().bond, 0x1.8c247dcb9c0ep-14);
  EXPECT_EQ(x.books().kinetic, 0x1.fe9d0e5ee28fep-13);
  EXPECT_EQ(x.books().damping, 0x1.75e826d54bf8fp-6);
  EXPECT_EQ(x.particles().pos[0].x, -0x1.1bbb8c0220b83p-9);
  EXPECT_EQ(x.particles().vel[7].y, -0x1.45ebeb7000413p-1);
  EXPECT_EQ(x.events().back().energy, 0x1.477497a51a138p-13);
}

TEST(DemSimulation, RestartEqualsContinuous)
{
  const Assembly a = small_assembly(3e5);
  Simulation     x = make_sim(a, 1, true, 0.3);
  x.run(2000);
  Simulation y = make_sim(a, 1, true, 0.3);
  y.run(1000);
  std::stringstream ck;
  y.save(ck);
  Simulation z = make_sim(a, 1, true, 0.3);
  z.load(ck);
  EXPECT_EQ(z.steps(), 1000);
  z.run(1000);
  EXPECT_GT(x.broken_bonds(), 0);
  expect_same_bits(x, z);
}

TEST(DemSimulation, UnstableTimeStepStopsWithAClearError)
{
  const Assembly         a = small_assembly(1e15);
  const LinearContactLaw law(2.5e9, 2.5, 0.5);
  SimulationOptions      o;
  o.safety_factor = 3;
  o.dt            = 3 * Simulation::critical_time_step(a.p, a.b, law, nullptr);
  o.skin          = 0.1e-3;
  Simulation s(a.p, a.b, law, o);
  try
  {
    s.run(5000);
    FAIL() << "no error";
  }
  catch (const SimulationError& e)
  {
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
}

TEST(DemSimulation, EscapingParticleStopsWithAClearError)
{
  ParticleStore p;
  p.add(42, {0, 0, 0}, 0.37e-3, 3131);
  p.add(43, {1e-3, 0, 0}, 0.37e-3, 3131);
  p.vel[1] = {0, 0, -100};
  SimulationOptions o;
  o.dt   = 1e-7;
  o.skin = 0.1e-3;
  Simulation s(p, BondStore{}, LinearContactLaw(2.5e9, 2.5, 0.5), o);
  EXPECT_THROW(
      {
        try
        {
          s.run(100000);
        }
        catch (const SimulationError& e)
        {
          EXPECT_NE(std::string(e.what()).find("particle 43 left the domain"), std::string::npos)
              << e.what();
          throw;
        }
      },
      SimulationError);
}

// A bonded particle that leaves the domain is an instability, not a fragment: the run stops.
TEST(DemSimulation, EscapingBondedParticleStopsWithAClearError)
{
  ParticleStore p;
  p.add(7, {0, 0, 0}, 0.37e-3, 3131);
  p.add(8, {0.74e-3, 0, 0}, 0.37e-3, 3131);
  p.add(9, {5e-3, 0, 0}, 0.37e-3, 3131);
  BondOptions bo;
  bo.modulus    = 2.5e9;
  bo.kn_over_ks = 2.5;
  bo.sigma_c = bo.tau_c = 1e15; // unbreakable
  const BondStore b     = make_bonds(p, bo);
  ASSERT_EQ(b.size(), 1u);
  p.vel[0] = p.vel[1] = {0, 0, 100}; // the bonded pair flies off together
  const LinearContactLaw law(2.5e9, 2.5, 0.5);
  SimulationOptions      o;
  o.dt   = 0.5 * Simulation::critical_time_step(p, b, law, nullptr);
  o.skin = 0.1e-3;
  Simulation s(p, b, law, o);
  try
  {
    s.run(200000);
    FAIL() << "no error";
  }
  catch (const SimulationError& e)
  {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle 7 left the domain"), std::string::npos) << m;
    EXPECT_NE(m.find("no bond has broken yet"), std::string::npos) << m;
    EXPECT_NE(m.find("unstable"), std::string::npos) << m;
  }
  EXPECT_EQ(s.ejected_particles(), 0);
}

// A particle whose bonds have all broken and that leaves the escape box is removed: frozen where
// it left, its kinetic energy moved from E_k to E_ejected, the books still close, and the run
// goes on. Removal keeps the same bits at 1 and 2 threads and after a restart.
TEST(DemSimulation, LooseFragmentIsRemovedWithItsKineticEnergyBooked)
{
  std::size_t    top = 0;
  const Assembly a   = assembly_with_projectile(150, &top);
  long           nb  = 0;
  for (std::size_t k = 0; k < a.b.size(); ++k)
    nb += (a.b.i[k] == static_cast<std::int32_t>(top) || a.b.j[k] == static_cast<std::int32_t>(top));
  ASSERT_GT(nb, 0) << "the projectile starts bonded";
  Simulation   x  = make_sim(a, 1, true, 0.3);
  const double e0 = x.books().initial;
  long         at = -1;
  Vec3         v, w;
  double       imb_before = 0;
  for (long k = 0; k < 4000 && at < 0; ++k)
  {
    v          = x.particles().vel[top];
    w          = x.particles().omega[top];
    imb_before = x.books().imbalance();
    x.step();
    if (x.ejected_particles() > 0)
      at = x.steps();
  }
  ASSERT_GT(at, 0) << "the projectile never left";
  EXPECT_EQ(x.ejected_particles(), 1);
  EXPECT_EQ(x.removed()[top], 1);
  // No force acts on the projectile once its bonds are gone: E_ejected is its kinetic energy
  // 1/2 (m v^2 + I w^2) in flight, and the removal leaves the books' balance as it was.
  const double ek = 0.5 * (a.p.mass[top] * norm2(v) + a.p.inertia[top] * norm2(w));
  EXPECT_NEAR(x.books().ejected, ek, 1e-12 * ek);
  EXPECT_GT(x.books().ejected, 0.3 * e0); // a real share of the books
  EXPECT_NEAR(x.books().imbalance(), imb_before, 1e-6 * ek);
  std::cout << "fragment removed at step " << at << ", E_ejected " << x.books().ejected
            << " J of E_0 " << e0 << " J, imbalance before " << imb_before << " J, after "
            << x.books().imbalance() << " J\n";
  const Vec3 left = x.particles().pos[top];
  x.run(300);
  EXPECT_EQ(x.particles().pos[top].z, left.z); // frozen
  EXPECT_EQ(x.ejected_particles(), 1);
  std::cout << "fragment removed at step " << at << ", E_ejected " << x.books().ejected
            << " J of E_0 " << e0 << " J, imbalance " << x.books().imbalance() << " J\n";
  EXPECT_LT(std::fabs(x.books().imbalance()), 0.01 * e0);
  // 1 vs 2 threads, and a restart from a checkpoint taken after the removal (and one before).
  Simulation y = make_sim(a, 2, true, 0.3);
  y.run(x.steps());
  expect_same_bits(x, y);
  for (const long cut : {at - 5, at + 5})
  {
    Simulation u = make_sim(a, 1, true, 0.3);
    u.run(cut);
    std::stringstream ck;
    u.save(ck);
    Simulation z = make_sim(a, 2, true, 0.3);
    z.load(ck);
    z.run(x.steps() - cut);
    expect_same_bits(x, z);
  }
}
