// Escape check and loose-fragment removal of the time loop (docs/dem-model.md Sect. 8, "Loose
// fragments"); split from simulation.cpp, the same code.
#include "ccnbd/core/log.hpp"
#include "ccnbd/dem/simulation.hpp"
#include "ccnbd/core/format.hpp"

#include <algorithm>

namespace ccnbd::dem
{

// Particles outside the escape box (the initial bounding box enlarged by half its size on
// every side). A loose fragment leaves after the first break: the particle and the particles
// bonded to it through intact bonds (its cluster) hold at most 1 % of all particles. The whole
// cluster is removed: frozen where it is, out of the neighbour lists, its kinetic energy moved
// from E_k to E_ejected (the strain energy of its intact bonds stays in E_b, constant). Any
// other escape (a particle bonded to the specimen, or any particle before the first break)
// means an unstable run: the run stops (docs/dem-model.md Sect. 8).
void Simulation::handle_escapes()
{
  double moved = 0;
  for (const auto& t : ts_)
    moved = std::max(moved, t.moved2);
  moved2_            = moved;
  removed_this_step_ = false;
  bool any = false;
  for (const auto& t : ts_)
    any = any || !t.escaped.empty();
  if (!any)
    return;
  std::vector<std::int32_t> esc;
  for (const auto& t : ts_)
    esc.insert(esc.end(), t.escaped.begin(), t.escaped.end());
  std::sort(esc.begin(), esc.end());
  const std::size_t n   = p_.size();
  const std::size_t cap = std::max<std::size_t>(1, n / 100);
  std::vector<std::int32_t> remove;
  std::vector<std::uint8_t> seen(n, 0);
  for (const std::int32_t i0 : esc)
  {
    if (seen[i0])
      continue;
    // The cluster of i0 through intact bonds (breadth first, stops above the cap).
    std::vector<std::int32_t> cluster{i0};
    seen[i0] = 1;
    for (std::size_t q = 0; q < cluster.size() && cluster.size() <= cap; ++q)
      for (std::int64_t e = badj_start_[cluster[q]]; e < badj_start_[cluster[q] + 1]; ++e)
      {
        const std::int32_t b = badj_[e] >> 1;
        if (!b_.intact[b])
          continue;
        const std::int32_t o = (badj_[e] & 1) ? b_.i[b] : b_.j[b];
        if (!seen[o])
        {
          seen[o] = 1;
          cluster.push_back(o);
        }
      }
    if (cluster.size() > cap || n_broken_ == 0)
    {
      const Vec3&       x   = p_.pos[i0];
      const std::string why = n_broken_ == 0
                                  ? "no bond has broken yet"
                                  : "it is bonded to more than " + std::to_string(cap) +
                                        " particles (1 %), i.e. to the specimen";
      throw SimulationError(
          "dem: particle " + std::to_string(p_.id[i0]) + " left the domain at step " +
          std::to_string(step_) + " (x = " + format_g(x.x, 4) + ", " + format_g(x.y, 4) + ", " + format_g(x.z, 4) +
          " m; " + why + ", so it is not a loose fragment): the run is unstable " +
          "(time.safety_factor = " + format_g(opt_.safety_factor, 4) + ", damping = " +
          format_g(opt_.damping, 4) + ")");
    }
    remove.insert(remove.end(), cluster.begin(), cluster.end());
  }
  std::sort(remove.begin(), remove.end());
  double e = 0;
  for (const std::int32_t i : remove)
    e += ek_[i];
  if (n_ejected_ == 0)
    log::warning("dem: a loose fragment of " + std::to_string(remove.size()) + " particle(s) (" +
                 "particle " + std::to_string(p_.id[esc.front()]) + ") left the domain at step " +
                 std::to_string(step_) + " and is removed; its kinetic energy " + format_g(e, 4) +
                 " J is booked as E_ejected (later removals are only counted)");
  for (const std::int32_t i : remove)
  {
    books_.ejected += ek_[i];
    ++n_ejected_;
    ek_[i]           = 0;
    removed_[i]      = 1;
    p_.vel[i]        = {};
    p_.omega[i]      = {};
    pos_at_build_[i] = p_.pos[i]; // a frozen particle never asks for a rebuild
  }
  removed_this_step_ = true;
  // The largest move without the removed particles, as a resumed run computes it (load()).
  moved2_ = 0;
  for (std::size_t i = 0; i < n; ++i)
    moved2_ = std::max(moved2_, norm2(p_.pos[i] - pos_at_build_[i]));
}
} // namespace ccnbd::dem
