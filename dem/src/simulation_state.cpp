// Simulation state that is not the time loop: critical time step, bond adjacency and bond
// constants (derived state, rebuilt on load), damage per particle, checkpoint save and load.
#include "ccnbd/dem/checkpoint_io.hpp"
#include "ccnbd/dem/simulation.hpp"

#include "bond_lanes.hpp"

#include <algorithm>
#include <cmath>

namespace ccnbd::dem
{
// docs/dem-model.md Eq. 21: each particle's limit min(sqrt(m_i / K_t,i), sqrt(I_i / K_r,i)),
// with the stiffness sums of every bond of i plus contacts up to 8 neighbours and a platen.
std::vector<double> Simulation::particle_time_steps(const ParticleStore&    p,
                                                    const BondStore&        b,
                                                    const LinearContactLaw& contact,
                                                    const PlatenContactLaw* platen)
{
  const std::size_t   n = p.size();
  std::vector<double> kt(n, 0), kr(n, 0);
  std::vector<int>    nb(n, 0);
  for (std::size_t k = 0; k < b.size(); ++k)
  {
    const BondProperties q{b.radius[k], b.length0[k], b.kn[k], b.ks[k], 0, 0};
    for (int side = 0; side < 2; ++side)
    {
      const std::size_t i = side ? b.j[k] : b.i[k];
      const double      r = p.radius[i];
      kt[i] += (q.kn + q.ks) * q.area();
      kr[i] += q.ks * q.area() * r * r + q.kn * q.inertia() + q.ks * q.polar();
      ++nb[i];
    }
  }
  std::vector<double> dt(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const double r = p.radius[i], kn = contact.kn(r, r), ks = contact.ks(r, r);
    const int    extra = std::max(0, 8 - nb[i]);
    double       Kt = kt[i] + extra * (kn + ks), Kr = kr[i] + extra * ks * r * r;
    if (platen)
    {
      Kt += platen->kn(r) + platen->ks(r);
      Kr += platen->ks(r) * r * r;
    }
    dt[i] = std::sqrt(std::fmin(p.mass[i] / Kt, p.inertia[i] / Kr));
  }
  return dt;
}

double Simulation::critical_time_step(const ParticleStore&    p,
                                      const BondStore&        b,
                                      const LinearContactLaw& contact,
                                      const PlatenContactLaw* platen)
{
  double dt = 1e300;
  for (const double d : particle_time_steps(p, b, contact, platen))
    dt = std::fmin(dt, d);
  return dt;
}

// Bond adjacency (CSR, entry = 2 * bond + side), intact bonds per particle, the energy scale
// of the run-time check and the per-bond constants, all derived from the bond store.
void Simulation::build_bond_adjacency()
{
  const std::size_t n = p_.size();
  badj_start_.assign(n + 1, 0);
  for (std::size_t k = 0; k < b_.size(); ++k)
  {
    ++badj_start_[b_.i[k] + 1];
    ++badj_start_[b_.j[k] + 1];
  }
  for (std::size_t i = 0; i < n; ++i)
    badj_start_[i + 1] += badj_start_[i];
  badj_.resize(badj_start_[n]);
  std::vector<std::int64_t> fill(badj_start_.begin(), badj_start_.end() - 1);
  for (std::size_t k = 0; k < b_.size(); ++k)
  {
    badj_[fill[b_.i[k]]++] = 2 * static_cast<std::int32_t>(k);
    badj_[fill[b_.j[k]]++] = 2 * static_cast<std::int32_t>(k) + 1;
  }
  nbond_intact_.assign(n, 0);
  for (std::size_t k = 0; k < b_.size(); ++k)
    if (b_.intact[k])
    {
      ++nbond_intact_[b_.i[k]];
      ++nbond_intact_[b_.j[k]];
    }
  const std::size_t nbond = b_.size();
  b_.tan_phi.resize(nbond, 0.0); // bond stores made without a friction angle
  // Strain energy of a typical bond at its tensile strength (the first breakable bond; 1e-9 J
  // without bonds), the scale of the "energy from nowhere" check.
  e_bond_ = 1e-9;
  for (std::size_t k = 0; k < nbond; ++k)
    if (std::isfinite(b_.sigma_c[k]))
    {
      const BondProperties q{
          b_.radius[k], b_.length0[k], b_.kn[k], b_.ks[k], b_.sigma_c[k], b_.tau_c[k]};
      e_bond_ = 0.5 * q.sigma_c * q.sigma_c * q.area() / (q.kn);
      break;
    }
  bout_.assign(nbond, {});
  bc_.resize(nbond, lanes::W);
  for (std::size_t k = 0; k < nbond; ++k)
    bc_.set(k,
            {b_.radius[k],
             b_.length0[k],
             b_.kn[k],
             b_.ks[k],
             b_.sigma_c[k],
             b_.tau_c[k],
             b_.tan_phi[k]});
  be_.assign(nbond, 0);
}

std::vector<double> Simulation::damage() const
{
  std::vector<double> dmg(p_.size(), 0.0);
  for (std::size_t i = 0; i < p_.size(); ++i)
  {
    const auto nb     = badj_start_[i + 1] - badj_start_[i];
    long       broken = 0;
    for (std::int64_t e = badj_start_[i]; e < badj_start_[i + 1]; ++e)
      broken += !b_.intact[badj_[e] >> 1];
    dmg[i] = nb ? static_cast<double>(broken) / static_cast<double>(nb) : 0.0;
  }
  return dmg;
}

namespace
{
/// The checkpoint archives of Simulation::visit_state: arrays (length first) and plain values.
struct StateWriter
{
  std::ostream& os;
  template <class... V> void arrays(const V&... v) { io::put(os, v...); }
  template <class T> void value(const T& v) { io::put_pod(os, v); }
};
struct StateReader
{
  std::istream& is;
  template <class... V> void arrays(V&... v) { io::get(is, v...); }
  template <class T> void value(T& v) { io::get_pod(is, v); }
};
} // namespace

// Version 3: removed loose fragments and E_ejected (docs/dem-model.md Sect. 8). The contact
// store and the positions at the last Verlet build are saved, so that a resumed run keeps the
// exact contact list of the saved one (a rebuild could change it and with it the rounding of
// the force sums).
template <class Self, class Archive> void Simulation::visit_state(Self& s, Archive& ar)
{
  ar.arrays(s.p_.id,
            s.p_.radius,
            s.p_.mass,
            s.p_.inertia,
            s.p_.pos,
            s.p_.pos0,
            s.p_.vel,
            s.p_.omega,
            s.p_.force,
            s.p_.torque,
            s.p_.fixed);
  ar.arrays(s.b_.i,
            s.b_.j,
            s.b_.radius,
            s.b_.length0,
            s.b_.kn,
            s.b_.ks,
            s.b_.sigma_c,
            s.b_.tau_c,
            s.b_.tan_phi,
            s.b_.fn,
            s.b_.fs,
            s.b_.mt,
            s.b_.mb,
            s.b_.intact);
  ar.arrays(s.c_.i,
            s.c_.j,
            s.c_.bond,
            s.c_.fs,
            s.c_.touching,
            s.pos_at_build_,
            s.wall_fs_left_,
            s.wall_fs_right_,
            s.events_,
            s.removed_);
  ar.value(s.books_);
  ar.value(s.n_ejected_);
  ar.value(s.step_);
  ar.value(s.n_broken_);
  ar.value(s.time_);
  ar.value(s.travel_);
  ar.value(s.x_left_prev_);
  ar.value(s.x_right_prev_);
  ar.value(s.platens_.x_left);
  ar.value(s.platens_.x_right);
  ar.value(s.force_left_);
  ar.value(s.force_right_);
  ar.value(s.box_lo_);
  ar.value(s.box_hi_);
}

void Simulation::save(std::ostream& os) const
{
  io::put_header(os, "ccnbd-dem-state", 3);
  StateWriter w{os};
  visit_state(*this, w);
}

void Simulation::load(std::istream& is)
{
  io::get_header(is, "ccnbd-dem-state", 3);
  StateReader r{is};
  visit_state(*this, r);
  p_.n_owned = p_.size();
  const std::size_t n = p_.size();
  if (removed_.size() != n)
    throw std::runtime_error("checkpoint: " + std::to_string(removed_.size()) +
                             " removal flags for " + std::to_string(n) + " particles");
  pf_.assign(n, {});
  pm_.assign(n, {});
  pe_.assign(n, 0);
  pslip_.assign(n, 0);
  pfl_.assign(n, 0);
  pfr_.assign(n, 0);
  ek_.assign(n, 0);
  ed_.assign(n, 0);
  ew_.assign(n, 0);
  build_bond_adjacency();
  build_contact_adjacency(); // of the saved Verlet list

  moved2_ = 0;
  for (std::size_t i = 0; i < n; ++i) // removed particles add 0 (handle_escapes())
    moved2_ = std::max(moved2_, norm2(p_.pos[i] - pos_at_build_[i]));
  platen_list_stale_ = true;
}
} // namespace ccnbd::dem
