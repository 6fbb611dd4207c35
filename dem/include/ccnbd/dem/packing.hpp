// Dense, reproducible packings inside specimen shapes by radius growth with relaxation, and the
// bonds made at the relaxed distances (docs/dem-model.md Sect. 7).
#pragma once

#include "ccnbd/dem/state.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace ccnbd::dem
{
/// A cylinder: radius R about the z axis with |z| <= L/2 (discs), or about the x axis with
/// |x| <= L/2 (UCS cylinders loaded along x).
struct Shape
{
  enum class Axis
  {
    z,
    x
  };
  Axis   axis   = Axis::z;
  double radius = 0, length = 0;

  double volume() const;
  Vec3   lo() const;
  Vec3   hi() const;
  /// The nearest position at which a sphere of radius r centred there lies inside.
  Vec3 project(const Vec3& p, double r) const;
};

/// Deterministic random numbers (splitmix64): the same sequence on every platform.
class Random
{
public:
  explicit Random(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next();
  double        uniform(); ///< [0, 1)

private:
  std::uint64_t s_;
};

struct PackingOptions
{
  double        radius_min = 0, radius_max = 0, density = 0;
  double        solid_fraction = 0.6;  ///< target, whole shape volume
  double        tolerance      = 1e-3; ///< accepted max overlap / r_min
  long          max_iterations = 20000;
  std::uint64_t seed           = 1;
  int           threads        = 1;
  /// Multi-resolution packing (issue 5): > 0 puts the radii [radius_min, radius_max] only in the
  /// band |y| < band_half_width about the crack plane y = 0 (the ligament band where the
  /// fracture runs) and radii [coarse_radius_min, coarse_radius_max] elsewhere. 0: uniform.
  double band_half_width   = 0;
  double coarse_radius_min = 0, coarse_radius_max = 0; ///< [m], used when band_half_width > 0
  /// Graded band: > band_half_width puts radii [transition_radius_min, transition_radius_max]
  /// in the zone band_half_width <= |y| < transition_half_width between the band and the coarse
  /// rest, so that the coarsest particles lie only far from the crack plane. 0: no such zone.
  double transition_half_width = 0;
  double transition_radius_min = 0, transition_radius_max = 0; ///< [m]
  /// Carved band (a paired design): true takes the band's particles from the uniform packing of
  /// the same seed (those whose centres lie in |y| < band_half_width, bit for bit the same
  /// particles and places) and packs the transition and coarse zones around them with the band
  /// frozen, so that the band and the uniform packing share the microstructure where the crack
  /// runs. The other zones are filled as if the band were radius_max wider (the band's particles
  /// stick out of it by up to radius_max; the coarse ones jam against them otherwise). false:
  /// the band's radii are drawn and relaxed with the rest. Used when band_half_width > 0; each
  /// relaxation has max_iterations of its own.
  bool band_from_uniform = false;
};

/// Volume of the shape within |y| < h (y is a radial coordinate for both axes): a circular
/// strip of half-width h times the length.
double band_volume(const Shape& shape, double h);

struct PackingStats
{
  double solid_fraction = 0; ///< particle volume / shape volume
  double max_overlap    = 0; ///< largest overlap / r_min after relaxation
  long   iterations     = 0;
  long   particles      = 0;
  long   coarse_particles = 0; ///< drawn from the coarse radii (multi-resolution packing)
  long   transition_particles = 0; ///< drawn from the transition radii (graded band)
};

/// Places radii uniform in [r_min, r_max] at random and grows them to the target solid fraction,
/// removing overlaps after each growth step (FIRE relaxation, docs/dem-model.md Eq. 22). With a
/// band (multi-resolution), the fine radii fill the band and the coarse radii the rest to the
/// same solid fraction (with a transition zone: fine, transition and coarse radii, each zone to
/// the solid fraction of its own volume); each particle starts at a random centre in its own
/// zone and moves freely during relaxation (a carved band: see band_from_uniform). Throws
/// std::invalid_argument on radii that are not 0 < min <= max and on zones that do not nest inside
/// the shape.
ParticleStore pack(const Shape& shape, const PackingOptions& opt, PackingStats* stats = nullptr);

/// True when the point lies in the saw kerf of the chevron notch: |y| < w/2 and inside a saw
/// circle x^2 + (z -+ zc)^2 < Rs^2 (docs/geometry.md).
bool in_kerf(const meshes::ChevronGeometry& g, double kerf_width, const Vec3& p);

/// True when the segment a-b crosses the plane y = 0 inside the sawn notch.
bool crosses_notch(const meshes::ChevronGeometry& g, const Vec3& a, const Vec3& b);

struct BondOptions
{
  double                         gap = 0.05; ///< bond pairs with surface gap <= gap * min(r_i, r_j)
  double                         modulus = 0, kn_over_ks = 1, radius_multiplier = 1;
  double                         sigma_c = 0, sigma_sd = 0, tau_c = 0, tau_sd = 0;
  std::uint64_t                  seed    = 1;
  int                            threads = 1;
  const meshes::ChevronGeometry* notch   = nullptr; ///< no bond crosses this notch
};

/// Bonds between neighbours at their current (relaxed) distance: no bond starts prestressed.
/// Strengths are normal with the given standard deviation, truncated at 5 % of the mean.
BondStore make_bonds(const ParticleStore& p, const BondOptions& opt);

/// Keeps the particles with keep[i] != 0 (global ids are kept, local indices renumbered).
ParticleStore select(const ParticleStore& p, const std::vector<std::uint8_t>& keep);
} // namespace ccnbd::dem
