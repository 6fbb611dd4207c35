// The time loop: energy conservation without damping, cell list == brute force, the same bits
// for 1 and 2 threads, restart == continuous, and clear errors instead of NaNs.
#include "ccnbd/dem/neighbors.hpp"
#include "ccnbd/dem/packing.hpp"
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
