// Structure-of-arrays storage of particles, bonds and contacts (docs/dem-model.md, Sect. 2).
//
// Each field is one array indexed by a local index. Particles carry a global id that never
// changes (checkpoints, AE events and VTU output use it), so that a later domain decomposition
// can hold owned particles first and ghosts after them (`n_owned`) without changing the laws.
#pragma once

#include "ccnbd/dem/vec3.hpp"

#include <cstdint>
#include <vector>

namespace ccnbd::dem
{
struct ParticleStore
{
  std::vector<std::int64_t> id;          ///< global id
  std::vector<double>       radius;      ///< [m]
  std::vector<double>       mass;        ///< [kg]
  std::vector<double>       inertia;     ///< moment of inertia 2/5 m r^2 [kg m^2]
  std::vector<Vec3>         pos;         ///< position at step n [m]
  std::vector<Vec3>         pos0;        ///< position when loading started [m]
  std::vector<Vec3>         vel;         ///< velocity at n - 1/2 [m/s]
  std::vector<Vec3>         omega;       ///< angular velocity at n - 1/2 [1/s]
  std::vector<Vec3>         force;       ///< resultant force at step n [N]
  std::vector<Vec3>         torque;      ///< resultant moment at step n [N m]
  std::vector<std::uint8_t> fixed;       ///< 1: velocity prescribed (tests, boundaries)
  std::size_t               n_owned = 0; ///< owned particles come first; ghosts after

  std::size_t size() const { return id.size(); }
  void        add(std::int64_t gid, const Vec3& x, double r, double density);
  void        resize(std::size_t n);
};

/// Parallel bonds (Potyondy & Cundall 2004). Geometry and stiffness are fixed at bonding time;
/// the force state is updated incrementally (shear force, moments) or totally (normal force).
struct BondStore
{
  std::vector<std::int32_t> i, j;           ///< local particle indices, id[i] < id[j]
  std::vector<double>       radius;         ///< bond radius R_b [m]
  std::vector<double>       length0;        ///< centre distance at bonding [m]
  std::vector<double>       kn, ks;         ///< stiffness per unit area [Pa/m]
  std::vector<double>       sigma_c, tau_c; ///< strengths [Pa]
  std::vector<double>       tan_phi;        ///< tan of the bond friction angle (0: none)
  std::vector<double>       fn;             ///< normal force, tension positive [N]
  std::vector<Vec3>         fs;             ///< shear force on j [N]
  std::vector<double>       mt;             ///< twisting moment on j (along n) [N m]
  std::vector<Vec3>         mb;             ///< bending moment on j [N m]
  std::vector<std::uint8_t> intact;

  std::size_t size() const { return i.size(); }
  void        resize(std::size_t n);
};

/// Candidate pairs of the Verlet list (sorted by i, then j) with their contact history.
struct ContactStore
{
  std::vector<std::int32_t> i, j;
  std::vector<std::int32_t> bond; ///< index of the bond of this pair, -1 if none
  std::vector<Vec3>         fs;   ///< shear force on j [N] (history)
  std::vector<std::uint8_t> touching;

  std::size_t size() const { return i.size(); }
  void        resize(std::size_t n);
};
} // namespace ccnbd::dem
