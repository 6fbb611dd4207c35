#include "ccnbd/dem/packing.hpp"

#include "ccnbd/dem/laws.hpp"
#include "ccnbd/dem/neighbors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ccnbd::dem
{
double Shape::volume() const
{
  return M_PI * radius * radius * length;
}

Vec3 Shape::lo() const
{
  return axis == Axis::z ? Vec3{-radius, -radius, -0.5 * length}
                         : Vec3{-0.5 * length, -radius, -radius};
}

Vec3 Shape::hi() const
{
  return -lo();
}

Vec3 Shape::project(const Vec3& p, double r) const
{
  // Radial coordinates (a, b) and axial coordinate c of the cylinder.
  double       a = axis == Axis::z ? p.x : p.y, b = axis == Axis::z ? p.y : p.z;
  double       c  = axis == Axis::z ? p.z : p.x;
  const double rr = std::sqrt(a * a + b * b), rmax = radius - r, cmax = 0.5 * length - r;
  if (rr > rmax)
  {
    a *= rmax / rr;
    b *= rmax / rr;
  }
  c = std::clamp(c, -cmax, cmax);
  return axis == Axis::z ? Vec3{a, b, c} : Vec3{c, a, b};
}

std::uint64_t Random::next()
{
  std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
  z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z               = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double Random::uniform()
{
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

namespace
{
// Overlap "forces" for radii r: d_i = -sum_j (overlap_ij / 2) n_ij (Eq. 22), none on frozen
// particles (a carved band). Returns the largest overlap of a pair that can move (not both
// frozen).
double overlap_forces(const std::vector<Vec3>&         pos,
                      const std::vector<double>&       r,
                      const NeighborList&              list,
                      std::vector<Vec3>&               f,
                      int                              threads,
                      const std::vector<std::uint8_t>& frozen)
{
  const long n  = static_cast<long>(pos.size());
  double     mx = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : mx)
  for (long i = 0; i < n; ++i)
  {
    Vec3 d;
    for (std::int64_t k = list.start[i]; k < list.start[i + 1]; ++k)
    {
      const std::int32_t j    = list.j[k];
      const Vec3         dx   = pos[j] - pos[i];
      const double       dist = norm(dx), ov = r[i] + r[j] - dist;
      if (ov > 0 && dist > 0)
      {
        d -= (0.5 * ov / dist) * dx;
        if (frozen.empty() || !(frozen[i] && frozen[j]))
          mx = std::max(mx, ov);
      }
    }
    f[i] = frozen.empty() || !frozen[i] ? d : Vec3{};
  }
  return mx;
}

// FIRE minimiser (Bitzek et al. 2006) of the overlap energy sum ov^2/4 with unit masses, the
// shape enforced by projection after each move; global sums are deterministic.
struct Fire
{
  double              dt = 0.1, alpha = 0.1;
  long                positive = 0;
  std::vector<Vec3>   v, f;
  std::vector<double> a, b, c;

  double step(const Shape&                     shape,
              std::vector<Vec3>&               pos,
              const std::vector<double>&       r,
              const NeighborList&              list,
              int                              threads,
              const std::vector<std::uint8_t>& frozen)
  {
    const long n = static_cast<long>(pos.size());
    if (static_cast<long>(v.size()) != n)
    {
      v.assign(n, {});
      f.assign(n, {});
      a.assign(n, 0);
      b.assign(n, 0);
      c.assign(n, 0);
    }
    const double mx = overlap_forces(pos, r, list, f, threads, frozen);
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < n; ++i)
    {
      a[i] = dot(f[i], v[i]);
      b[i] = norm2(v[i]);
      c[i] = norm2(f[i]);
    }
    const double P  = deterministic_sum(a, threads);
    const double vn = std::sqrt(deterministic_sum(b, threads));
    const double fn = std::sqrt(deterministic_sum(c, threads));
    if (fn == 0)
    {
      std::fill(v.begin(), v.end(), Vec3{});
      return mx;
    }
    if (P >= 0)
    {
      if (++positive > 5)
      {
        dt    = std::min(1.1 * dt, 0.5);
        alpha = 0.99 * alpha;
      }
    }
    else
    {
      positive = 0;
      dt       = std::max(0.5 * dt, 1e-3);
      alpha    = 0.1;
      std::fill(v.begin(), v.end(), Vec3{});
    }
    const double mix = fn > 0 ? alpha * vn / fn : 0.0;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long i = 0; i < n; ++i)
    {
      if (!frozen.empty() && frozen[i]) // frozen particles do not move
        continue;
      Vec3       vi = (1 - alpha) * v[i] + mix * f[i] + dt * f[i];
      const Vec3 q  = shape.project(pos[i] + dt * vi, r[i]);
      v[i]          = (1.0 / dt) * (q - pos[i]);
      pos[i]        = q;
    }
    return mx;
  }
};
// Growth of the radii from s0 times their size in steps of 2 % with a few relaxation sweeps each,
// then relaxation at full size until the largest overlap is below the tolerance (Eq. 22).
// Frozen particles keep their full radius and their place. Returns the largest overlap of a pair
// that can move; adds the sweeps to it.
double grow_and_relax(const Shape&                     shape,
                      const PackingOptions&            opt,
                      const std::vector<double>&       radius,
                      const std::vector<std::uint8_t>& frozen,
                      double                           s,
                      std::vector<Vec3>&               pos,
                      long&                            it)
{
  const long          n = static_cast<long>(pos.size());
  std::vector<double> rs(n);
  const double        rmax = *std::max_element(radius.begin(), radius.end());
  NeighborList        list;
  std::vector<Vec3>   at_build;
  Fire                fire;
  double              last  = 0;
  auto                sweep = [&](double skin)
  {
    double moved = 0;
    if (!at_build.empty())
      for (long i = 0; i < n; ++i)
        moved = std::max(moved, norm2(pos[i] - at_build[i]));
    if (at_build.empty() || moved > 0.25 * skin * skin)
    {
      list     = neighbors_cell_list(pos, rs, skin, opt.threads);
      at_build = pos;
    }
    ++it;
    return fire.step(shape, pos, rs, list, opt.threads, frozen);
  };
  while (s < 1.0)
  {
    s = std::min(1.0, s * 1.02);
    for (long i = 0; i < n; ++i)
      rs[i] = !frozen.empty() && frozen[i] ? radius[i] : s * radius[i];
    at_build.clear();
    for (int k = 0; k < 20; ++k)
      if ((last = sweep(0.5 * rmax)) < 0.01 * s * opt.radius_min)
        break;
  }
  const double tol = opt.tolerance * opt.radius_min;
  while (it < opt.max_iterations && (last = sweep(0.5 * rmax)) > tol)
  {
  }
  return last;
}
} // namespace

double band_volume(const Shape& shape, double h)
{
  const double R = shape.radius, t = std::clamp(h, 0.0, R);
  // Circular strip |y| < t of a circle of radius R: 2 (t sqrt(R^2 - t^2) + R^2 asin(t/R)).
  return 2 * (t * std::sqrt(R * R - t * t) + R * R * std::asin(t / R)) * shape.length;
}

ParticleStore pack(const Shape& shape, const PackingOptions& opt, PackingStats* stats)
{
  if (!(opt.radius_min > 0) || opt.radius_max < opt.radius_min)
    throw std::invalid_argument("pack: need 0 < radius_min <= radius_max");
  const bool multi = opt.band_half_width > 0;
  if (multi && (!(opt.coarse_radius_min > 0) || opt.coarse_radius_max < opt.coarse_radius_min))
    throw std::invalid_argument("pack: need 0 < coarse_radius_min <= coarse_radius_max");
  if (multi && opt.band_half_width >= shape.radius)
    throw std::invalid_argument("pack: band_half_width must be below the shape radius");
  const bool graded = multi && opt.transition_half_width > 0;
  if (opt.transition_half_width > 0 && !multi)
    throw std::invalid_argument("pack: transition_half_width needs band_half_width > 0");
  if (graded &&
      (!(opt.transition_radius_min > 0) || opt.transition_radius_max < opt.transition_radius_min))
    throw std::invalid_argument("pack: need 0 < transition_radius_min <= transition_radius_max");
  if (graded && !(opt.transition_half_width > opt.band_half_width &&
                  opt.transition_half_width < shape.radius))
    throw std::invalid_argument(
        "pack: transition_half_width must lie between band_half_width and the shape radius");
  // A carved band (PackingOptions::band_from_uniform): the particles of the uniform packing of
  // the same seed whose centres lie in the band, frozen, and the other zones packed around them
  // from a random sequence of their own.
  const bool          carve = multi && opt.band_from_uniform;
  Random              rng(carve ? opt.seed ^ 0xc2b2ae3d27d4eb4fULL : opt.seed);
  const double        V = shape.volume();
  std::vector<double> radius;
  std::vector<Vec3>   pos;
  double              vol = 0;
  long                it       = 0;
  double              excluded = 0; // volume counted but not filled (carved band)
  if (carve)
  {
    PackingOptions uniform        = opt;
    uniform.band_half_width       = 0;
    uniform.transition_half_width = 0;
    uniform.band_from_uniform     = false;
    PackingStats        us;
    const ParticleStore full = pack(shape, uniform, &us);
    it                       = us.iterations;
    for (std::size_t i = 0; i < full.size(); ++i)
      if (std::fabs(full.pos[i].y) < opt.band_half_width)
      {
        radius.push_back(full.radius[i]);
        pos.push_back(full.pos[i]);
        vol += 4.0 / 3.0 * M_PI * full.radius[i] * full.radius[i] * full.radius[i];
      }
    // The band's particles stick out of it by up to radius_max, and the coarse ones cannot
    // fill the pores between them there: the other zones are filled as if the band were
    // radius_max wider (without this the packing jams against the frozen band).
    excluded = opt.solid_fraction * (band_volume(shape, opt.band_half_width + opt.radius_max) -
                                     band_volume(shape, opt.band_half_width));
    vol += excluded;
  }
  // Fine radii for the band (the whole shape when uniform), then the transition radii for the
  // zone up to transition_half_width (graded band), then coarse radii for the rest; each zone
  // to the target solid fraction of the volume up to its outer edge.
  const auto fill = [&](double rmin, double rmax, double volume)
  {
    while (vol < opt.solid_fraction * volume)
    {
      const double r = rmin + (rmax - rmin) * rng.uniform();
      radius.push_back(r);
      vol += 4.0 / 3.0 * M_PI * r * r * r;
    }
    return static_cast<long>(radius.size());
  };
  const long n_fine = carve ? static_cast<long>(radius.size())
                            : fill(opt.radius_min,
                                   opt.radius_max,
                                   multi ? band_volume(shape, opt.band_half_width) : V);
  const long n_mid = graded ? fill(opt.transition_radius_min,
                                   opt.transition_radius_max,
                                   band_volume(shape, opt.transition_half_width))
                            : n_fine;
  const long n     = multi ? fill(opt.coarse_radius_min, opt.coarse_radius_max, V) : n_fine;
  // Random centres inside the shape, each in its own zone (0 band, 1 transition, 2 the rest),
  // for radii scaled by s0.
  const auto zone_of_index = [&](long i) { return i < n_fine ? 0 : i < n_mid ? 1 : 2; };
  const auto zone_of_y     = [&](double y)
  {
    const double a = std::fabs(y);
    return a < opt.band_half_width ? 0 : graded && a < opt.transition_half_width ? 1 : 2;
  };
  double            s  = 0.5;
  const Vec3        lo = shape.lo(), hi = shape.hi();
  pos.resize(n);
  for (long i = carve ? n_fine : 0; i < n; ++i)
    for (;;)
    {
      const Vec3 p{lo.x + (hi.x - lo.x) * rng.uniform(),
                   lo.y + (hi.y - lo.y) * rng.uniform(),
                   lo.z + (hi.z - lo.z) * rng.uniform()};
      if (multi && zone_of_y(p.y) != zone_of_index(i))
        continue;
      const Vec3 q = shape.project(p, s * radius[i]);
      if (q.x == p.x && q.y == p.y && q.z == p.z)
      {
        pos[i] = p;
        break;
      }
    }
  // A carved band keeps its particles' sizes and places.
  std::vector<std::uint8_t> frozen;
  if (carve)
  {
    frozen.assign(n, 0);
    std::fill(frozen.begin(), frozen.begin() + n_fine, 1);
  }
  long         sweeps = 0;
  const double last   = grow_and_relax(shape, opt, radius, frozen, s, pos, sweeps);
  it += sweeps;
  ParticleStore p;
  for (long i = 0; i < n; ++i)
    p.add(i, pos[i], radius[i], opt.density);
  if (stats)
  {
    stats->solid_fraction       = (vol - excluded) / V;
    stats->max_overlap    = last / opt.radius_min;
    stats->iterations     = it;
    stats->particles      = n;
    stats->coarse_particles     = n - n_mid;
    stats->transition_particles = n_mid - n_fine;
  }
  return p;
}

bool in_kerf(const meshes::ChevronGeometry& g, double kerf_width, const Vec3& p)
{
  if (std::fabs(p.y) >= 0.5 * kerf_width)
    return false;
  const double a = p.z - g.zc, b = p.z + g.zc;
  return p.x * p.x + a * a < g.Rs * g.Rs || p.x * p.x + b * b < g.Rs * g.Rs;
}

bool crosses_notch(const meshes::ChevronGeometry& g, const Vec3& a, const Vec3& b)
{
  if ((a.y > 0) == (b.y > 0) && a.y != 0 && b.y != 0)
    return false;
  const double t = a.y == b.y ? 0.5 : a.y / (a.y - b.y);
  const Vec3   c = a + t * (b - a);
  return in_kerf(g, 1.0, Vec3{c.x, 0.0, c.z});
}

BondStore make_bonds(const ParticleStore& p, const BondOptions& opt)
{
  double rmin = p.radius[0];
  for (double r : p.radius)
    rmin = std::min(rmin, r);
  const NeighborList list = neighbors_cell_list(p.pos, p.radius, opt.gap * rmin, opt.threads);
  std::vector<std::int32_t> I, J;
  half_pairs(list, I, J);
  BondStore b;
  Random    rng(opt.seed ^ 0x5bd1e995ULL);
  // Normal deviates by Box-Muller, truncated at 5 % of the mean.
  auto normal = [&](double mean, double sd)
  {
    if (sd <= 0)
      return mean;
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    const double z = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
    return std::max(0.05 * mean, mean + sd * z);
  };
  for (std::size_t k = 0; k < I.size(); ++k)
  {
    const std::int32_t i = I[k], j = J[k];
    const double       d = norm(p.pos[j] - p.pos[i]);
    if (d - p.radius[i] - p.radius[j] > opt.gap * std::min(p.radius[i], p.radius[j]))
      continue;
    if (opt.notch && crosses_notch(*opt.notch, p.pos[i], p.pos[j]))
      continue;
    const double         sc = normal(opt.sigma_c, opt.sigma_sd), tc = normal(opt.tau_c, opt.tau_sd);
    const BondProperties q = ParallelBondLaw::make(
        p.radius[i], p.radius[j], d, opt.modulus, opt.kn_over_ks, opt.radius_multiplier, sc, tc);
    b.i.push_back(i);
    b.j.push_back(j);
    b.radius.push_back(q.radius);
    b.length0.push_back(q.length0);
    b.kn.push_back(q.kn);
    b.ks.push_back(q.ks);
    b.sigma_c.push_back(q.sigma_c);
    b.tau_c.push_back(q.tau_c);
  }
  const std::size_t m = b.i.size();
  b.fn.assign(m, 0);
  b.fs.assign(m, {});
  b.mt.assign(m, 0);
  b.mb.assign(m, {});
  b.intact.assign(m, 1);
  return b;
}

ParticleStore select(const ParticleStore& p, const std::vector<std::uint8_t>& keep)
{
  ParticleStore q;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (keep[i])
    {
      q.id.push_back(p.id[i]);
      q.radius.push_back(p.radius[i]);
      q.mass.push_back(p.mass[i]);
      q.inertia.push_back(p.inertia[i]);
      q.pos.push_back(p.pos[i]);
      q.pos0.push_back(p.pos0[i]);
      q.vel.push_back(p.vel[i]);
      q.omega.push_back(p.omega[i]);
      q.force.push_back(p.force[i]);
      q.torque.push_back(p.torque[i]);
      q.fixed.push_back(p.fixed[i]);
    }
  q.n_owned = q.size();
  return q;
}
} // namespace ccnbd::dem
