#include "ccnbd/dem/state.hpp"

#include <cmath>

namespace ccnbd::dem
{
void ParticleStore::add(std::int64_t gid, const Vec3& x, double r, double density)
{
  const double m = density * 4.0 / 3.0 * M_PI * r * r * r;
  id.push_back(gid);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  pos.push_back(x);
  pos0.push_back(x);
  vel.push_back({});
  omega.push_back({});
  force.push_back({});
  torque.push_back({});
  fixed.push_back(0);
  n_owned = id.size();
}

void ParticleStore::resize(std::size_t n)
{
  id.resize(n);
  radius.resize(n);
  mass.resize(n);
  inertia.resize(n);
  pos.resize(n);
  pos0.resize(n);
  vel.resize(n);
  omega.resize(n);
  force.resize(n);
  torque.resize(n);
  fixed.resize(n);
  n_owned = n;
}

void BondStore::resize(std::size_t n)
{
  i.resize(n);
  j.resize(n);
  radius.resize(n);
  length0.resize(n);
  kn.resize(n);
  ks.resize(n);
  sigma_c.resize(n);
  tau_c.resize(n);
  tan_phi.resize(n, 0.0);
  fn.resize(n);
  fs.resize(n);
  mt.resize(n);
  mb.resize(n);
  intact.resize(n, 1);
}

void ContactStore::resize(std::size_t n)
{
  i.resize(n);
  j.resize(n);
  bond.resize(n, -1);
  fs.resize(n);
  touching.resize(n, 0);
}
} // namespace ccnbd::dem
