#include "ccnbd/dem/simulation.hpp"

#include "bond_lanes.hpp"
#include "ccnbd/core/format.hpp"
#include "thread_id.hpp"

#include <algorithm>
#include <cmath>

namespace ccnbd::dem
{
using detail::thread_id;

namespace
{
double sgn(double v)
{
  return (v > 0) - (v < 0);
}

// The blocks of deterministic_sum() (neighbors.cpp): terms [b * kBlock, (b + 1) * kBlock) added
// in order from 0, then the block sums added in order. partial_sums() computes the block sums
// of several arrays in one parallel pass; the totals are the same bits as deterministic_sum().
constexpr long kBlock = 2048;

long n_blocks(std::size_t n)
{
  return (static_cast<long>(n) + kBlock - 1) / kBlock;
}

double add_in_order(const double* partial, long nb, long stride)
{
  double s = 0;
  for (long b = 0; b < nb; ++b)
    s += partial[b * stride];
  return s;
}
} // namespace

Simulation::Simulation(ParticleStore     particles,
                       BondStore         bonds,
                       LinearContactLaw  contact,
                       SimulationOptions options,
                       Platens           platens)
    : p_(std::move(particles)), b_(std::move(bonds)), contact_(contact), opt_(options),
      platens_(platens)
{
  if (!(opt_.dt > 0) || !std::isfinite(opt_.dt))
    throw SimulationError("dem: the time step must be positive and finite, got " + format_g(opt_.dt, 4));
  if (p_.size() == 0)
    throw SimulationError("dem: no particles");
  // Escape box: the initial bounding box enlarged by half its largest size on every side.
  box_lo_ = box_hi_ = p_.pos[0];
  for (const auto& x : p_.pos)
  {
    box_lo_ = {std::fmin(box_lo_.x, x.x), std::fmin(box_lo_.y, x.y), std::fmin(box_lo_.z, x.z)};
    box_hi_ = {std::fmax(box_hi_.x, x.x), std::fmax(box_hi_.y, x.y), std::fmax(box_hi_.z, x.z)};
  }
  const double ext =
      std::fmax(box_hi_.x - box_lo_.x, std::fmax(box_hi_.y - box_lo_.y, box_hi_.z - box_lo_.z)) +
      4 * *std::max_element(p_.radius.begin(), p_.radius.end());
  box_lo_ -= Vec3{0.5 * ext, 0.5 * ext, 0.5 * ext};
  box_hi_ += Vec3{0.5 * ext, 0.5 * ext, 0.5 * ext};
  x_left_prev_        = platens_.x_left;
  x_right_prev_       = platens_.x_right;
  const std::size_t n = p_.size();
  pf_.assign(n, {});
  pm_.assign(n, {});
  wall_fs_left_.assign(n, {});
  wall_fs_right_.assign(n, {});
  pe_.assign(n, 0);
  pslip_.assign(n, 0);
  pfl_.assign(n, 0);
  pfr_.assign(n, 0);
  ek_.assign(n, 0);
  ed_.assign(n, 0);
  ew_.assign(n, 0);
  removed_.assign(n, 0);
  build_bond_adjacency();
  rebuild_contacts();
  // Energy present at the start (initial velocities, prestressed bonds: none after packing).
  double e0 = 0;
  for (std::size_t i = 0; i < n; ++i)
    e0 += 0.5 * (p_.mass[i] * norm2(p_.vel[i]) + p_.inertia[i] * norm2(p_.omega[i]));
  for (std::size_t k = 0; k < b_.size(); ++k)
    if (b_.intact[k])
      e0 += ParallelBondLaw::energy(
          {b_.radius[k], b_.length0[k], b_.kn[k], b_.ks[k], b_.sigma_c[k], b_.tau_c[k], b_.tan_phi[k]},
          {b_.fn[k], b_.fs[k], b_.mt[k], b_.mb[k]});
  books_.initial = e0;
  for (std::size_t k = 0; k < b_.size(); ++k)
    n_broken_ += !b_.intact[k];
}

void Simulation::rebuild_contacts()
{
  const auto*        skip = n_ejected_ > 0 ? &removed_ : nullptr;
  const NeighborList list =
      opt_.cell_list ? neighbors_cell_list(p_.pos, p_.radius, opt_.skin, opt_.threads, skip)
                     : neighbors_brute_force(p_.pos, p_.radius, opt_.skin, skip);
  ContactStore       next;
  half_pairs(list, next.i, next.j);
  const std::size_t m = next.i.size();
  next.resize(m);
  // Carry the shear history of pairs that stay in the list (both lists are sorted).
  std::size_t o = 0;
  for (std::size_t k = 0; k < m; ++k)
  {
    while (o < c_.size() && (c_.i[o] < next.i[k] || (c_.i[o] == next.i[k] && c_.j[o] < next.j[k])))
      ++o;
    if (o < c_.size() && c_.i[o] == next.i[k] && c_.j[o] == next.j[k])
    {
      next.fs[k]       = c_.fs[o];
      next.touching[k] = c_.touching[o];
    }
    next.bond[k] = -1;
    for (std::int64_t e = badj_start_[next.i[k]]; e < badj_start_[next.i[k] + 1]; ++e)
    {
      const std::int32_t b = badj_[e] >> 1;
      if (b_.i[b] == next.i[k] && b_.j[b] == next.j[k])
        next.bond[k] = static_cast<std::int32_t>(b);
    }
  }
  c_ = std::move(next);
  build_contact_adjacency();
  pos_at_build_      = p_.pos;
  moved2_            = 0;
  platen_list_stale_ = true;
}

// Only pairs without an intact bond can touch as contacts (Sect. 3): the contact loop and the
// gather see those alone (a pair whose bond breaks joins them at once, handle_breaks()). The
// order of the non-zero terms in each particle's sum is the same as over all pairs.
// Each particle's segment of cadj_ has room for all its candidate pairs; the first
// cadj_count_[i] entries are the active ones, ascending, so that a break adds its pair in place
// (activate_contact()) instead of rebuilding the lists.
void Simulation::build_contact_adjacency()
{
  const std::size_t m = c_.size();
  const std::size_t n = p_.size();
  cact_.clear();
  bond_pair_.assign(b_.size(), -1);
  cadj_start_.assign(n + 1, 0);
  for (std::size_t k = 0; k < m; ++k)
  {
    if (c_.bond[k] < 0 || !b_.intact[c_.bond[k]])
      cact_.push_back(static_cast<std::int32_t>(k));
    else
      bond_pair_[c_.bond[k]] = static_cast<std::int32_t>(k);
    ++cadj_start_[c_.i[k] + 1];
    ++cadj_start_[c_.j[k] + 1];
  }
  for (std::size_t i = 0; i < n; ++i)
    cadj_start_[i + 1] += cadj_start_[i];
  cadj_.resize(cadj_start_[n]);
  cadj_count_.assign(n, 0);
  for (const std::int32_t k : cact_)
  {
    cadj_[cadj_start_[c_.i[k]] + cadj_count_[c_.i[k]]++] = 2 * k;
    cadj_[cadj_start_[c_.j[k]] + cadj_count_[c_.j[k]]++] = 2 * k + 1;
  }
  cout_.assign(m, {});
  ce_.assign(m, 0);
  cslip_.assign(m, 0);
}

// The candidate pair k (its bond just broke) joins the contacts: into cact_ and into the active
// part of both particles' adjacency segments, each kept ascending. Its output slots hold zeros
// (a bonded pair is never computed as a contact), as after build_contact_adjacency().
void Simulation::activate_contact(std::int32_t k)
{
  cact_.insert(std::lower_bound(cact_.begin(), cact_.end(), k), k);
  for (const std::int32_t entry : {2 * k, 2 * k + 1})
  {
    const std::int32_t q   = entry & 1 ? c_.j[k] : c_.i[k];
    std::int32_t*      seg = cadj_.data() + cadj_start_[q];
    std::int32_t       e   = cadj_count_[q]++;
    for (; e > 0 && (seg[e - 1] >> 1) > k; --e)
      seg[e] = seg[e - 1];
    seg[e] = entry;
  }
}

// Bond law (Eqs. 12-17) for every intact bond; the bonds that reach their strength are listed
// per thread (static schedule: thread t holds one ascending range of bonds). The fast path
// takes lanes::W bonds at a time through the same law in SIMD lanes (bond_lanes.hpp: the same
// bits); the reference path (SimulationOptions::reference_paths) one bond at a time.
void Simulation::compute_bonds()
{
  auto& breaks = ts_[thread_id()].breaks;
  breaks.clear();
  if (opt_.reference_paths)
    compute_bonds_one_by_one(breaks);
  else
    compute_bonds_in_lanes(breaks);
}

// The kinematics of the pair (i, j) over this step (bond and contact loops alike).
[[gnu::always_inline]] inline PairKinematics Simulation::pair_kinematics(std::int32_t i,
                                                                         std::int32_t j) const
{
  return PairKinematics::of(p_.pos[i],
                            p_.pos[j],
                            p_.radius[i],
                            p_.radius[j],
                            p_.vel[i],
                            p_.vel[j],
                            p_.omega[i],
                            p_.omega[j],
                            opt_.dt);
}

// Bond k's output slot and energy, stored past the caches where the target has streaming
// stores: a tile of bonds writes whole lines of bout_ and be_ (both line-aligned), which are not
// read back before the gather, so the cache need not fetch them first (80 bytes a bond less
// from memory). The values are those of store_bond()'s plain stores.
[[gnu::always_inline]] inline void Simulation::stream_output(long k, const PairForce& f)
{
#if defined(__SSE2__) && defined(__x86_64__)
  const double v[9] = {
      f.f_j.x, f.f_j.y, f.f_j.z, f.m_i.x, f.m_i.y, f.m_i.z, f.m_j.x, f.m_j.y, f.m_j.z};
  auto* dst = reinterpret_cast<long long*>(&bout_[k]);
  for (int q = 0; q < 9; ++q)
  {
    long long w;
    std::memcpy(&w, &v[q], sizeof w);
    _mm_stream_si64(dst + q, w);
  }
  long long e;
  std::memcpy(&e, &f.energy, sizeof e);
  _mm_stream_si64(reinterpret_cast<long long*>(&be_[k]), e);
#else
  bout_[k] = {f.f_j, {f.m_i, f.m_j}};
  be_[k]   = f.energy;
#endif
}

// Bond k's results into the bond and output arrays (the output streamed past the caches, or
// plain stores); a bond that reaches its strength (a NaN index too: the energy check then stops
// the run) is listed in `breaks`.
[[gnu::always_inline]] inline void Simulation::store_bond(
    long k, const BondForces& s, const PairForce& f, std::vector<Break>& breaks, bool streamed)
{
  b_.fn[k] = s.fn;
  b_.fs[k] = s.fs;
  b_.mt[k] = s.mt;
  b_.mb[k] = s.mb;
  if (streamed)
    stream_output(k, f);
  else
  {
    bout_[k] = {f.f_j, {f.m_i, f.m_j}};
    be_[k]   = f.energy;
  }
  if (!(f.breaking < 1.0))
    breaks.push_back({static_cast<std::int32_t>(k), f.mode});
}

void Simulation::compute_bonds_one_by_one(std::vector<Break>& breaks)
{
  const long nb = static_cast<long>(b_.size());
#pragma omp for schedule(static)
  for (long k = 0; k < nb; ++k)
  {
    if (!b_.intact[k])
      continue;
    const std::int32_t i = b_.i[k], j = b_.j[k];
    const auto         kin = pair_kinematics(i, j);
    BondForces         s{b_.fn[k], b_.fs[k], b_.mt[k], b_.mb[k]};
    const PairForce    f = ParallelBondLaw::compute_fast(kin, bc_.at(k), s);
    store_bond(k, s, f, breaks, false);
  }
}

void Simulation::compute_bonds_in_lanes(std::vector<Break>& breaks)
{
  using lanes::W;
  const long   nb = static_cast<long>(b_.size());
  const long   nt = (nb + W - 1) / W;
  const double dt = opt_.dt;
#pragma omp for schedule(static) nowait
  for (long t = 0; t < nt; ++t)
  {
    // Lane l holds bond k0 + l; past the last bond the lanes repeat its particles (with unit
    // properties) and store nothing.
    const long       k0 = t * W;
    lanes::BondInput in;
    for (int l = 0; l < W; ++l)
    {
      const long         k = std::min(k0 + l, nb - 1);
      const std::int32_t i = b_.i[k], j = b_.j[k];
      lanes::put_pair(in,
                      l,
                      p_.pos[i],
                      p_.pos[j],
                      p_.radius[i],
                      p_.radius[j],
                      p_.vel[i],
                      p_.vel[j],
                      p_.omega[i],
                      p_.omega[j],
                      {b_.fn[k], b_.fs[k], b_.mt[k], b_.mb[k]});
    }
    lanes::load_constants(in, bc_, t);
    const lanes::BondOutput o = lanes::bond_law(in, dt);
    for (int l = 0; l < W && k0 + l < nb; ++l)
    {
      const long k = k0 + l;
      if (!b_.intact[k])
      {
        stream_output(k, PairForce{}); // (the zeros it holds)
        continue;
      }
      store_bond(k, lanes::state(o, l), lanes::force(o, l), breaks, true);
    }
  }
#if defined(__SSE2__) && defined(__x86_64__)
  _mm_sfence(); // the streamed lines are written before the barrier lets the gather read them
#endif
#pragma omp barrier
}

// Breaks are handled serially in bond order, so the event catalogue is the same for any
// number of threads. The released energy is the bond's strain energy minus the normal strain
// energy that the new frictional contact of the pair starts with (docs/dem-model.md Sect. 5).
void Simulation::handle_breaks()
{
  // The threads' lists hold ascending ranges; sorted once more, the order does not rest on how
  // the runtime hands out the ranges.
  std::size_t nbr = 0;
  for (const auto& t : ts_)
    nbr += t.breaks.size();
  if (nbr == 0)
    return;
  std::vector<Break> all;
  all.reserve(nbr);
  for (const auto& t : ts_)
    all.insert(all.end(), t.breaks.begin(), t.breaks.end());
  std::sort(all.begin(), all.end(), [](const Break& x, const Break& y) { return x.bond < y.bond; });
  for (const Break& br : all)
  {
    const std::int32_t k = br.bond;
    const std::int32_t i = b_.i[k], j = b_.j[k];
    const Vec3         dx = p_.pos[j] - p_.pos[i];
    const double       d  = norm(dx);
    const double       ov = p_.radius[i] + p_.radius[j] - d;
    const double created = ov > 0 ? 0.5 * contact_.kn(p_.radius[i], p_.radius[j]) * ov * ov : 0.0;
    AeEvent      ev;
    ev.step         = step_;
    ev.time         = time_;
    ev.displacement = travel_;
    ev.force        = platen_force();
    ev.position     = p_.pos[i] + ((p_.radius[i] - 0.5 * ov) / d) * dx;
    ev.mode         = br.mode;
    ev.energy       = be_[k];
    ev.id_i         = p_.id[i];
    ev.id_j         = p_.id[j];
    events_.push_back(ev);
    // The central-difference books pay each interaction's work with its force at the middle
    // of the step; the last half step of this bond's force is never applied, so its strain
    // energy is booked less that half-step work (docs/dem-model.md Eq. 26).
    const double   dt = opt_.dt;
    const PairOut& o  = bout_[k];
    const double   w  = dt * (dot(o.f, p_.vel[j] - p_.vel[i]) + dot(o.m[1], p_.omega[j]) +
                           dot(o.m[0], p_.omega[i]));
    books_.broken += be_[k] + 0.5 * w - created;
    b_.intact[k] = 0;
    b_.fn[k]     = 0;
    b_.fs[k]     = {};
    b_.mt[k]     = 0;
    b_.mb[k]     = {};
    bout_[k]     = {};
    be_[k]       = 0;
    --nbond_intact_[i];
    --nbond_intact_[j];
    ++n_broken_;
  }
  // The pairs of the broken bonds become contacts now (those in the candidate list; the others
  // join at the next rebuild).
  if (opt_.reference_paths)
    build_contact_adjacency();
  else
    for (const Break& br : all)
      if (bond_pair_[br.bond] >= 0)
        activate_contact(bond_pair_[br.bond]);
}

// Contacts of the pairs without an intact bond (Eqs. 7-10). A pair that was not touching holds
// zeros in every output slot (build_contact_adjacency() and the branch below keep that so), so
// a pair that stays apart writes nothing.
void Simulation::compute_contacts()
{
  const long m = static_cast<long>(cact_.size());
#pragma omp for schedule(static) nowait
  for (long a = 0; a < m; ++a)
  {
    const std::int32_t k = cact_[a];
    const std::int32_t i = c_.i[k], j = c_.j[k];
    const double       rr = p_.radius[i] + p_.radius[j];
    if (norm2(p_.pos[j] - p_.pos[i]) >= rr * rr)
    {
      if (c_.touching[k])
      {
        c_.fs[k]       = {};
        c_.touching[k] = 0;
        cout_[k]       = {};
        ce_[k] = cslip_[k] = 0;
      }
      continue;
    }
    const auto      kin = pair_kinematics(i, j);
    const PairForce f   = contact_.compute(kin, p_.radius[i], p_.radius[j], c_.fs[k]);
    c_.touching[k]      = 1;
    cout_[k]            = {f.f_j, {f.m_i, f.m_j}};
    ce_[k]              = f.energy;
    cslip_[k]           = f.slip;
  }
}

// The particles that can touch a platen before this list is made again: those whose gap to a
// platen is below 2 skins now. It is made again after every rebuild of the contact list and
// whenever a platen has moved more than half a skin since (step()); in between no particle moves
// more than a skin from here (half a skin from the contact list's positions, which are at most
// half a skin from these), so a particle off the list stays off both platens. The slots of the
// others hold zeros: a particle that leaves the list was computed in the step before, apart.
void Simulation::list_platen_candidates()
{
  const std::size_t         n      = p_.size();
  const double              margin = 2 * opt_.skin;
  std::vector<std::int32_t> next;
  for (std::size_t i = 0; i < n; ++i)
    if (!removed_[i] &&
        (-platen_overlap(0, i).overlap < margin || -platen_overlap(1, i).overlap < margin))
      next.push_back(static_cast<std::int32_t>(i));
  platen_list_.swap(next);
  platen_list_xl_    = platens_.x_left;
  platen_list_xr_    = platens_.x_right;
  platen_list_stale_ = false;
}

// Overlap of particle i with platen `side` (0 left, 1 right; negative: the gap) and the unit
// normal from the platen to the particle. Flat platens: the planes x = x_left (normal +x) and
// x = x_right (normal -x). Curved jaws of radius R_j: the circles about c = (x_left + R_j, 0)
// and (x_right - R_j, 0) in the x-y plane; the specimen lies inside both, and the overlap is
// |x_i - c| + r_i - R_j with the normal (c - x_i) / |c - x_i| (+-x at the jaws' apex).
Simulation::PlatenOverlap Simulation::platen_overlap(int side, std::size_t i) const
{
  const Vec3&  x  = p_.pos[i];
  const double r  = p_.radius[i];
  const double Rj = platens_.jaw_radius;
  if (Rj <= 0)
    return side == 0 ? PlatenOverlap{platens_.x_left - (x.x - r), {1.0, 0, 0}}
                     : PlatenOverlap{(x.x + r) - platens_.x_right, {-1.0, 0, 0}};
  const Vec3   c  = {side == 0 ? platens_.x_left + Rj : platens_.x_right - Rj, 0, x.z};
  const Vec3   dc = c - x;
  const double d  = norm(dc);
  return {d + r - Rj, d > 0 ? (1.0 / d) * dc : Vec3{side == 0 ? 1.0 : -1.0, 0, 0}};
}

// Platens: planes x = x_left (normal +x) and x = x_right (normal -x), or curved jaws
// (platen_overlap()); docs/dem-model.md Eq. 18.
// The fast path computes the listed candidates (list_platen_candidates()), the reference path
// every particle.
void Simulation::compute_platens()
{
  if (!platens_.enabled)
  {
#pragma omp barrier
    return; // (the barrier ends the contact loop, which has none)
  }
  const bool   all = opt_.reference_paths;
  const long   n   = all ? static_cast<long>(p_.size()) : static_cast<long>(platen_list_.size());
  const double dt  = opt_.dt;
  const double vl  = (platens_.x_left - x_left_prev_) / dt;
  const double vr  = (platens_.x_right - x_right_prev_) / dt;
#pragma omp for schedule(static)
  for (long a = 0; a < n; ++a)
  {
    const long   i = all ? a : platen_list_[a];
    Vec3         F, M;
    double       e = 0, slip = 0, fl = 0, fr = 0;
    const double r = p_.radius[i];
    for (int side = 0; side < 2; ++side)
    {
      const PlatenOverlap g    = platen_overlap(side, i);
      const double        ov   = g.overlap;
      Vec3&               hist = side == 0 ? wall_fs_left_[i] : wall_fs_right_[i];
      if (ov <= 0 || removed_[i])
      {
        hist = {};
        continue;
      }
      PairKinematics k;
      k.n               = g.normal;
      k.overlap         = ov;
      k.d               = r - ov;
      k.cj              = -(r - 0.5 * ov) * k.n;
      const Vec3 vr_    = p_.vel[i] + cross(p_.omega[i], k.cj) - Vec3{side == 0 ? vl : vr, 0, 0};
      k.du_shear        = dt * (vr_ - dot(vr_, k.n) * k.n);
      const PairForce f = platens_.law.compute(k, r, hist);
      F += f.f_j;
      M += f.m_j;
      e += f.energy;
      slip += f.slip;
      (side == 0 ? fl : fr) = side == 0 ? f.f_j.x : -f.f_j.x;
    }
    pf_[i]    = F;
    pm_[i]    = M;
    pe_[i]    = e;
    pslip_[i] = slip;
    pfl_[i]   = fl;
    pfr_[i]   = fr;
  }
}

// Each particle sums its interactions in a fixed order (platen, bonds by index, contacts by
// index; Sect. 2), then takes its central-difference step (leapfrog) with local non-viscous
// damping, docs/dem-model.md Eqs. 19-20:
//   v(n+1/2) = v(n-1/2) + dt (F + F_d)/m,  F_d,k = -alpha |F_k| sgn(v_k(n-1/2)),
//   x(n+1) = x(n) + dt v(n+1/2); the same for rotation with M, I and omega.
// One pass: the gather of particle i reads only interaction slots, never another particle's
// position or velocity, so i can move at once. Of the candidate contacts it reads only the
// touching ones (a one-byte flag each): the others' slots hold zeros, and in the paper-size
// scenes those scattered 72-byte reads were a quarter of the step (docs/dem-calibration.md
// Sect. 2). Skipping a zero changes no bit of the sum, except that a partial sum of -0 stays -0
// where adding +0 would give +0, which changes nothing downstream (tested against
// SimulationOptions::reference_paths: DemSimulation.FastContactPathsGiveTheSameBits).
void Simulation::gather_and_integrate()
{
  const long    n  = static_cast<long>(p_.size());
  const double  dt = opt_.dt, a = opt_.damping;
  const bool    pl = platens_.enabled;
  ThreadScratch& t = ts_[thread_id()];
  t.escaped.clear();
  const std::uint8_t* touching = c_.touching.data();
  double moved = 0;
#pragma omp for schedule(static)
  for (long i = 0; i < n; ++i)
  {
    Vec3 F = pl ? pf_[i] : Vec3{}, M = pl ? pm_[i] : Vec3{};
    // Adjacency entry = 2 * pair + (1 if i is the pair's second particle): bonds, then contacts.
    const auto gather = [&](std::int64_t        e0,
                            std::int64_t        e1,
                            const auto&         adj,
                            const auto&         out,
                            const std::uint8_t* live)
    {
      // Without a branch on the side (it alternates unpredictably): the force enters with the
      // sign +1 (second particle) or -1 (first), exact in IEEE arithmetic (F + (-f) = F - f), and
      // the moment is m[side].
      for (std::int64_t e = e0; e < e1; ++e)
      {
        const std::int32_t a_e  = adj[e];
        if (live && !live[a_e >> 1])
          continue;
        const int          side = a_e & 1;
        const PairOut&     o    = out[a_e >> 1];
        const double       sg   = static_cast<double>(2 * side - 1); // +-1 without a branch
        const Vec3&        mo   = o.m[side];
        F.x += sg * o.f.x;
        F.y += sg * o.f.y;
        F.z += sg * o.f.z;
        M += mo;
      }
    };
    gather(badj_start_[i], badj_start_[i + 1], badj_, bout_, nullptr);
    gather(cadj_start_[i],
           cadj_start_[i] + cadj_count_[i],
           cadj_,
           cout_,
           opt_.reference_paths ? nullptr : touching);
    p_.force[i]  = F;
    p_.torque[i] = M;
    if (removed_[i])
    {
      ek_[i] = ed_[i] = ew_[i] = 0;
      continue;
    }
    const Vec3   v = p_.vel[i], w = p_.omega[i];
    const double m = p_.mass[i], I = p_.inertia[i];
    if (p_.fixed[i])
    {
      ek_[i] = 0.5 * (m * norm2(v) + I * norm2(w));
      ed_[i] = 0;
      ew_[i] = -dt * (dot(F, v) + dot(M, w));
      p_.pos[i] += dt * v;
    }
    else
    {
      const Vec3 Fd{-a * std::fabs(F.x) * sgn(v.x),
                    -a * std::fabs(F.y) * sgn(v.y),
                    -a * std::fabs(F.z) * sgn(v.z)};
      const Vec3 Md{-a * std::fabs(M.x) * sgn(w.x),
                    -a * std::fabs(M.y) * sgn(w.y),
                    -a * std::fabs(M.z) * sgn(w.z)};
      const Vec3 vn = v + (dt / m) * (F + Fd);
      const Vec3 wn = w + (dt / I) * (M + Md);
      ek_[i]        = 0.5 * (m * dot(v, vn) + I * dot(w, wn));
      ed_[i]        = -0.5 * dt * (dot(Fd, v + vn) + dot(Md, w + wn));
      ew_[i]        = 0;
      p_.vel[i]     = vn;
      p_.omega[i]   = wn;
      p_.pos[i] += dt * vn;
    }
    const Vec3& x = p_.pos[i];
    moved         = std::max(moved, norm2(x - pos_at_build_[i]));
    if (!(x.x > box_lo_.x && x.x < box_hi_.x && x.y > box_lo_.y && x.y < box_hi_.y &&
          x.z > box_lo_.z && x.z < box_hi_.z))
      t.escaped.push_back(static_cast<std::int32_t>(i));
  }
  t.moved2 = moved;
}

// Block sums of the energy terms, one parallel pass over all blocks (bond, contact and particle
// arrays); update_books_and_check() adds them in block order.
void Simulation::partial_sums()
{
  const long nbb = nblk_b_, nbc = nblk_c_, nbp = nblk_p_;
  const long nb = static_cast<long>(be_.size()), nc = static_cast<long>(ce_.size());
  const long np = static_cast<long>(ek_.size());
  const bool pl = platens_.enabled;
#pragma omp for schedule(static)
  for (long job = 0; job < nbb + nbc + nbp; ++job)
  {
    if (job < nbb)
    {
      double s = 0;
      for (long k = job * kBlock; k < std::min(nb, (job + 1) * kBlock); ++k)
        s += be_[k];
      partial_[job] = s;
    }
    else if (job < nbb + nbc)
    {
      const long b  = job - nbb;
      double     s0 = 0, s1 = 0;
      for (long k = b * kBlock; k < std::min(nc, (b + 1) * kBlock); ++k)
      {
        s0 += ce_[k];
        s1 += cslip_[k];
      }
      partial_[nbb + 2 * b]     = s0;
      partial_[nbb + 2 * b + 1] = s1;
    }
    else
    {
      const long b  = job - nbb - nbc;
      double     s[7] = {0, 0, 0, 0, 0, 0, 0};
      const long lo = b * kBlock, hi = std::min(np, (b + 1) * kBlock);
      for (long k = lo; k < hi; ++k)
      {
        s[0] += ek_[k];
        s[1] += ed_[k];
        s[2] += ew_[k];
      }
      if (pl)
        for (long k = lo; k < hi; ++k)
        {
          s[3] += pe_[k];
          s[4] += pslip_[k];
          s[5] += pfl_[k];
          s[6] += pfr_[k];
        }
      for (int q = 0; q < 7; ++q)
        partial_[nbb + 2 * nbc + 7 * b + q] = s[q];
    }
  }
}

// docs/dem-model.md Eq. 18a: f = 1 while E_k <= rho E_p, else max(f_min, rho E_p / E_k), the
// kinetic-to-strain energy ratio used as the equilibrium measure of a servo (as PFC's servo
// practice uses the unbalanced-force ratio): the platens wait while the assembly is out of
// equilibrium, i.e. while the load of broken bonds is redistributed.
double servo_speed_factor(const Platens& platens, double e_k, double e_p)
{
  const double limit = platens.servo_ratio * e_p;
  if (!(e_k > limit))
    return 1.0;
  return std::fmax(platens.servo_min_factor, limit / e_k);
}

void Simulation::update_books_and_check()
{
  // The block sums of partial_sums(), added in block order: the bits of deterministic_sum().
  const double* pb = partial_.data();
  const double* pc = pb + nblk_b_;
  const double* pp = pc + 2 * nblk_c_;
  books_.bond      = add_in_order(pb, nblk_b_, 1);
  books_.contact   = add_in_order(pc, nblk_c_, 2);
  books_.friction += add_in_order(pc + 1, nblk_c_, 2);
  // A step that removed a fragment zeroed its term after the block sums.
  books_.kinetic = removed_this_step_ ? deterministic_sum(ek_, 1) : add_in_order(pp, nblk_p_, 7);
  books_.damping += add_in_order(pp + 1, nblk_p_, 7);
  books_.work += add_in_order(pp + 2, nblk_p_, 7);
  // Platens: next positions, then the work of this step's force over the centred displacement
  // (x(n+1) - x(n-1))/2 (Eq. 4), consistent with the central-difference scheme.
  double xl_next = platens_.x_left, xr_next = platens_.x_right;
  if (platens_.enabled)
  {
    books_.contact += add_in_order(pp + 3, nblk_p_, 7);
    books_.friction += add_in_order(pp + 4, nblk_p_, 7);
    force_left_  = add_in_order(pp + 5, nblk_p_, 7);
    force_right_ = add_in_order(pp + 6, nblk_p_, 7);
    const double ramp =
        platens_.ramp_steps > 0
            ? std::fmin(1.0,
                        static_cast<double>(step_ + 1) / static_cast<double>(platens_.ramp_steps))
            : 1.0;
    // The servo acts from the first break on (before it the response is elastic and does not
    // depend on the speed, docs/dem-model.md Sect. 10); it reads this step's books, which are
    // the same bits for any thread count and after a restart.
    const double servo =
        platens_.servo && n_broken_ > 0
            ? servo_speed_factor(platens_, books_.kinetic, books_.contact + books_.bond)
            : 1.0;
    // Eq. 18b: faster while no bond has broken (the elastic part).
    const double elastic = n_broken_ == 0 ? platens_.elastic_speed_factor : 1.0;
    const double s       = platens_.step_displacement * ramp * servo * elastic;
    xl_next        = platens_.x_left + s;
    xr_next        = platens_.x_right - s;
    books_.work += force_left_ * 0.5 * (xl_next - x_left_prev_) +
                   force_right_ * 0.5 * (x_right_prev_ - xr_next);
  }
  const double internal = books_.internal();
  if (!std::isfinite(internal) || !std::isfinite(books_.work))
    throw SimulationError("dem: the energy became non-finite at step " + std::to_string(step_) +
                          ": the time step is unstable (time.safety_factor = " +
                          format_g(opt_.safety_factor, 4) + "; keep it <= 1.3)");
  // Energy from nowhere: more than 10 % of all the energy that has passed through the books,
  // and more than the strain energy of ten bonds at their tensile strength (1e-9 J without
  // bonds). A stable run stays near 1 % (docs/dem-model.md Sect. 8).
  const double excess = internal - books_.initial - books_.work;
  const double scale  = std::fabs(books_.work) + books_.initial + books_.contact + books_.bond +
                       books_.kinetic + books_.friction + std::fabs(books_.damping) +
                       std::fabs(books_.broken) + books_.ejected;
  const double e_bond = e_bond_;
  if (excess > 0.1 * scale && excess > 10 * e_bond)
    throw SimulationError("dem: energy grows without work at step " + std::to_string(step_) +
                          " (internal energy exceeds the work done by " + format_g(excess, 4) + " J of " +
                          format_g(scale, 4) + " J): the time step is unstable (time.safety_factor = " +
                          format_g(opt_.safety_factor, 4) + "; keep it <= 1.3)");
  // The damping work cannot be negative in a stable run: a step's term, -dt Fd . (v + v')/2
  // (Eq. 19, Fd against sgn v), is negative only when a velocity component flips sign and grows
  // from one step to the next, the two-step oscillation of a local instability. The energy growth above
  // can miss that instability, because the damping then burns the energy a blown-up bond creates
  // (measured: time.safety_factor = 2 at level 1, two seeds in five, docs/dem-model.md Sect. 10).
  // (E_b and E_broken are booked incrementally and may dip below zero in a healthy run.)
  if (books_.damping < -0.01 * scale && -books_.damping > e_bond)
    throw SimulationError("dem: the damping work E_d became negative (" + format_g(books_.damping, 4) +
                          " J) at step " + std::to_string(step_) +
                          ": the time step is unstable (time.safety_factor = " +
                          format_g(opt_.safety_factor, 4) + "; keep it <= 1.3)");
  travel_ += (xl_next - platens_.x_left) + (platens_.x_right - xr_next);
  x_left_prev_     = platens_.x_left;
  x_right_prev_    = platens_.x_right;
  platens_.x_left  = xl_next;
  platens_.x_right = xr_next;
}

void Simulation::step()
{
  // Verlet list: rebuilt when a particle has moved more than skin/2 since it was built (the
  // largest move is found in gather_and_integrate()).
  if (moved2_ > 0.25 * opt_.skin * opt_.skin)
    rebuild_contacts();
  if (platen_list_stale_ || std::fabs(platens_.x_left - platen_list_xl_) > 0.5 * opt_.skin ||
      std::fabs(platens_.x_right - platen_list_xr_) > 0.5 * opt_.skin)
    list_platen_candidates();
  const int threads = std::max(1, opt_.threads);
  if (ts_.size() != static_cast<std::size_t>(threads))
    ts_.assign(threads, {});
  // One parallel region per step; the phases hold orphaned loops with their own barriers.
#pragma omp parallel num_threads(threads)
  {
    compute_bonds();
#pragma omp single
    {
      handle_breaks();
      nblk_b_ = n_blocks(be_.size());
      nblk_c_ = n_blocks(ce_.size());
      nblk_p_ = n_blocks(ek_.size());
      partial_.resize(nblk_b_ + 2 * nblk_c_ + 7 * nblk_p_);
    }
    compute_contacts();
    compute_platens();
    gather_and_integrate();
    partial_sums();
  }
  handle_escapes();
  update_books_and_check();
  ++step_;
  time_ += opt_.dt;
}

void Simulation::run(long n_steps)
{
  for (long k = 0; k < n_steps; ++k)
    step();
}

} // namespace ccnbd::dem
