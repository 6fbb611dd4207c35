// compute_fast_in_lanes(): the lanes of bond_lanes.hpp on a list of cases, for the tests that
// hold them to the scalar law's bits. It fills the lanes as Simulation::compute_bonds_in_lanes()
// does (the last tile repeats its last case).
#include "bond_lanes.hpp"

#include <algorithm>

namespace ccnbd::dem
{
int bond_lane_width()
{
  return lanes::W;
}

std::vector<PairForce> compute_fast_in_lanes(std::vector<BondLaneCase>& cases, double dt)
{
  const long         n = static_cast<long>(cases.size());
  BondConstantArrays c;
  c.resize(cases.size(), lanes::W);
  for (long k = 0; k < n; ++k)
    c.set(k, cases[k].p);
  std::vector<PairForce> out(cases.size());
  for (long k0 = 0; k0 < n; k0 += lanes::W)
  {
    lanes::BondInput in;
    for (int l = 0; l < lanes::W; ++l)
    {
      const long          k = std::min(k0 + l, n - 1);
      const BondLaneCase& b = cases[k];
      lanes::put_pair(in, l, b.xi, b.xj, b.ri, b.rj, b.vi, b.vj, b.wi, b.wj, b.s);
    }
    lanes::load_constants(in, c, k0 / lanes::W);
    const lanes::BondOutput o = lanes::bond_law(in, dt);
    for (int l = 0; l < lanes::W && k0 + l < n; ++l)
    {
      cases[k0 + l].s = lanes::state(o, l);
      out[k0 + l]     = lanes::force(o, l);
    }
  }
  return out;
}
} // namespace ccnbd::dem
