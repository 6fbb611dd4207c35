#include "ccnbd/dem/scene.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

namespace ccnbd::dem
{
ParameterSet scene_parameters()
{
  ParameterSet p   = material_parameters();
  const Range  pos = Range::positive();
  p.declare_text("scene.shape",
                 "ccnbd",
                 {"ccnbd", "brazilian", "ucs"},
                 "specimen: ccnbd (disc with chevron notch), brazilian (plain disc) or ucs "
                 "(cylinder loaded along its axis x)");
  p.declare_text("scene.specimens",
                 "../dazhou-ccnbd.csv",
                 {},
                 "specimen file (docs/specimen-format.md), relative to the scene file's folder");
  p.declare_text("scene.specimen", "C-8", {}, "specimen name in the specimen file");
  p.declare_real("scene.radius",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "disc or cylinder radius; 0: from the specimen file");
  p.declare_real("scene.thickness",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "disc thickness B or cylinder length; 0: from the specimen file");
  p.declare_integer("scene.seed", 1, Range::closed(0, 1e15), "seed of the packing and strengths");
  p.declare_real("scene.kerf_width",
                 1.0e-3,
                 Range::closed(0.0, 0.1),
                 "m",
                 "saw kerf width of the chevron notch: particles whose centres lie in it are "
                 "removed (should exceed 2 radius_max so that the faces do not touch)");
  p.declare_real("packing.solid_fraction",
                 0.59,
                 Range::closed(0.3, 0.64),
                 "-",
                 "target solid fraction of the packing (whole shape volume)");
  p.declare_real("packing.tolerance",
                 1e-3,
                 Range{0.0, 0.1, false, true},
                 "-",
                 "relaxation stops when the largest overlap is below tolerance * radius_min");
  p.declare_integer(
      "packing.max_iterations", 20000, Range::closed(1, 1e9), "most relaxation iterations");
  p.declare_real("packing.band_half_width",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "multi-resolution packing: particle.radius_min/max only where |y| < this "
                 "half-width (the ligament band about the crack plane), packing.coarse_radius_min/"
                 "max elsewhere; 0: uniform packing (docs/dem-calibration.md)");
  p.declare_real("packing.coarse_radius_min",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "smallest radius outside the band (needed when band_half_width > 0)");
  p.declare_real("packing.coarse_radius_max",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "largest radius outside the band (>= coarse_radius_min)");
  p.declare_real("packing.transition_half_width",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "graded band: packing.transition_radius_min/max where band_half_width <= |y| < "
                 "this half-width, the coarse radii only beyond it; 0: no transition zone");
  p.declare_real("packing.transition_radius_min",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "smallest radius of the transition zone (needed when transition_half_width > 0)");
  p.declare_real("packing.transition_radius_max",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "largest radius of the transition zone (>= transition_radius_min)");
  p.declare_text("packing.band_source",
                 "own",
                 {"own", "uniform"},
                 "where the band's fine particles come from: own draws and relaxes them with the "
                 "rest; uniform carves them from the uniform packing of the same seed (the same "
                 "particles where |y| < band_half_width, frozen while the other zones are packed "
                 "around them: a band paired with the uniform packing, docs/dem-calibration.md)");
  p.declare_real("packing.bond_gap",
                 0.05,
                 Range::closed(0.0, 1.0),
                 "-",
                 "pairs closer than bond_gap * min(r_i, r_j) (surface gap) are bonded");
  p.declare_real("platen.step_displacement",
                 5e-9,
                 pos,
                 "m",
                 "travel of each platen per time step (paper: about 5e-9 m)");
  p.declare_real("platen.set_speed",
                 0.0,
                 Range::closed(0.0, 100.0),
                 "m/s",
                 "set speed of each platen; > 0: platen.step_displacement = set_speed * time "
                 "step, so the speed stays when the time step changes (time.safety_factor, "
                 "time.density_scaling_quantile); 0: platen.step_displacement sets it");
  p.declare_integer("platen.ramp_steps",
                    500,
                    Range::closed(0, 1e9),
                    "steps over which the platen speed ramps up linearly");
  p.declare_text("platen.servo",
                 "none",
                 {"none", "energy_ratio"},
                 "quasi-static control (docs/dem-model.md Eq. 18a): energy_ratio slows the "
                 "platens from the first broken bond on while the kinetic energy exceeds "
                 "platen.servo_ratio times the strain energy; none: constant speed");
  p.declare_real("platen.elastic_speed_factor",
                 1.0,
                 Range::closed(1.0, 100.0),
                 "-",
                 "the set speed times this factor until the first bond breaks (the elastic part, "
                 "which does not depend on the speed, docs/dem-model.md Eq. 18b); 1: off; > 1 "
                 "needs platen.servo = energy_ratio, which then waits out the vibrations");
  p.declare_real("platen.servo_ratio",
                 1e-3,
                 Range::open(0.0, 1.0),
                 "-",
                 "kinetic over strain energy (E_c + E_b) above which the servo slows the platens");
  p.declare_real("platen.servo_min_factor",
                 0.05,
                 Range{0.0, 1.0, false, true},
                 "-",
                 "smallest platen speed factor of the servo (> 0: the platens never stop)");
  p.declare_real("platen.stiffness_factor",
                 1.0,
                 pos,
                 "-",
                 "platen contact stiffness kn = factor * E * pi * r");
  p.declare_real("platen.friction",
                 0.5,
                 Range::closed(0.0, 10.0),
                 "-",
                 "Coulomb friction of particle-platen contacts");
  p.declare_real("platen.flat_width",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "width of the loading flats cut on the disc at x = +-R (0: none)");
  p.declare_real("platen.jaw_radius_ratio",
                 0.0,
                 Range::closed(0.0, 100.0),
                 "-",
                 "curved jaws (loading arcs) of radius jaw_radius_ratio * R about the disc's axis "
                 "instead of flat platens, spreading the load over an arc (ISRM Brazilian jaws: "
                 "1.5); 0: flat platens (paper, ISRM CCNBD); otherwise > 1, discs only, no flats");
  p.declare_real("platen.unbreakable_depth",
                 0.0,
                 Range::closed(0.0, 1.0),
                 "m",
                 "bonds whose midpoint lies within this distance of a platen's starting plane "
                 "do not break (the confined contact zone, docs/dem-model.md Sect. 6; 0: none)");
  p.declare_real("time.safety_factor",
                 0.5,
                 Range{0.0, 5.0, false, true},
                 "-",
                 "time step = safety_factor * critical time step (stable below about 1)");
  p.declare_real("time.density_scaling_quantile",
                 0.0,
                 Range{0.0, 0.5, true, true},
                 "-",
                 "local density scaling (docs/dem-model.md Eq. 21a): the inertia of every particle "
                 "whose own critical step lies below this quantile of all of them is raised to "
                 "meet it, so the time step follows the quantile; 0: off (the smallest limit)");
  p.declare_real("time.damping",
                 0.7,
                 Range{0.0, 1.0, true, false},
                 "-",
                 "local non-viscous damping coefficient alpha");
  p.declare_real("time.skin", 0.2, pos, "-", "Verlet-list skin / radius_min");
  p.declare_integer("run.max_steps", 200000, Range::closed(1, 1e12), "most time steps");
  p.declare_real("run.stop_force_fraction",
                 0.5,
                 Range::open(0.0, 1.0),
                 "-",
                 "stop when the force falls below this fraction of the peak after the peak");
  p.declare_integer("run.sample_interval",
                    20,
                    Range::closed(1, 1e9),
                    "steps between force-displacement and energy rows");
  p.declare_integer(
      "run.checkpoint_interval", 5000, Range::closed(1, 1e12), "steps between checkpoints");
  p.declare_integer("run.snapshot_checkpoint_interval",
                    2000,
                    Range::closed(1, 1e12),
                    "steps between the replay checkpoints of the snapshots (checkpoints/replay/, "
                    "pruned as the peak grows, removed after the snapshots): bounds the replay of "
                    "each snapshot");
  p.declare_text("run.snapshots",
                 "yes",
                 {"yes", "no"},
                 "write VTU snapshots at 60, 75, 90, 95, 100 % of the peak and post-peak 95 %");
  return p;
}

namespace
{
std::uint64_t spread_bits(std::uint64_t v) // 21 bits -> every third bit of 63
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

// Particles in Morton (Z-curve) order of cells of size 2 r_max, ids renumbered 0..n-1 in that
// order: neighbours are close in memory, so the bond and contact loops stay in cache
// (docs/dem-model.md Sect. 2). Ties (same cell) keep the packing order.
ParticleStore spatial_order(const ParticleStore& p, double cell)
{
  const std::size_t n = p.size();
  Vec3              lo = p.pos[0];
  for (const auto& x : p.pos)
    lo = {std::fmin(lo.x, x.x), std::fmin(lo.y, x.y), std::fmin(lo.z, x.z)};
  std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vec3 r = (1.0 / cell) * (p.pos[i] - lo);
    key[i]       = {spread_bits(static_cast<std::uint64_t>(r.x)) |
                  spread_bits(static_cast<std::uint64_t>(r.y)) << 1 |
                  spread_bits(static_cast<std::uint64_t>(r.z)) << 2,
                    i};
  }
  std::sort(key.begin(), key.end());
  ParticleStore q;
  q.resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    const std::size_t i = key[k].second;
    q.id[k]             = static_cast<std::int64_t>(k);
    q.radius[k]         = p.radius[i];
    q.mass[k]           = p.mass[i];
    q.inertia[k]        = p.inertia[i];
    q.pos[k]            = p.pos[i];
    q.pos0[k]           = p.pos0[i];
    q.vel[k]            = p.vel[i];
    q.omega[k]          = p.omega[i];
    q.force[k]          = p.force[i];
    q.torque[k]         = p.torque[i];
    q.fixed[k]          = p.fixed[i];
  }
  return q;
}
// Radius of the curved jaws [m] (0: flat platens), checked against the scene.
double jaw_radius(const ParameterSet& p, const Scene& scene)
{
  const double ratio = p.real("platen.jaw_radius_ratio");
  if (ratio == 0)
    return 0;
  const std::string key = "platen.jaw_radius_ratio";
  if (ratio <= 1)
    throw InputError(scene.path + ": key '" + key + "': value " + format_g(ratio, 6) +
                     " must exceed 1 (the jaws hold the disc: valid 0 or (1, 100])");
  if (scene.shape == SceneShape::ucs)
    throw InputError(scene.path + ": key '" + key + "': value " + format_g(ratio, 6) +
                     " needs a disc (scene.shape = ucs loads flat ends; valid 0 here)");
  if (p.real("platen.flat_width") > 0)
    throw InputError(scene.path + ": key '" + key + "': value " + format_g(ratio, 6) +
                     " with platen.flat_width = " + format_g(p.real("platen.flat_width"), 6) +
                     ": jaws load the round disc (valid 0 with flats)");
  return ratio * scene.R;
}
} // namespace

std::string to_string(SceneShape s)
{
  switch (s)
  {
  case SceneShape::ccnbd:
    return "ccnbd";
  case SceneShape::brazilian:
    return "brazilian";
  case SceneShape::ucs:
    break;
  }
  return "ucs";
}

Scene read_scene(const std::string& path)
{
  Scene s;
  s.path   = path;
  s.params = scene_parameters();
  s.params.parse_file(path);
  const ParameterSet& p = s.params;
  // A file that names neither a shape nor a specimen (comments only, or a typo'd section) would
  // run the default scene, C-8 at the paper's resolution, for over an hour (issue 31).
  const auto set_by_file = [&p](const std::string& key)
  {
    for (const auto& e : p.entries())
      if (e.name == key)
        return e.set_by_file;
    return false;
  };
  if (!set_by_file("scene.shape") && !set_by_file("scene.specimen"))
    throw InputError(path + ": the scene names no specimen: set scene.shape (ccnbd, brazilian, "
                            "ucs) or scene.specimen; a scene left at the defaults would run C-8 "
                            "at the paper's resolution (over an hour)");
  s.material            = material_from(p);
  if (s.material.radius_min > s.material.radius_max)
    throw InputError(path + ": key 'particle.radius_min': value " + format_g(s.material.radius_min, 6) +
                     " exceeds particle.radius_max = " + format_g(s.material.radius_max, 6) +
                     " (valid range (0, radius_max] m)");
  const std::string shape = p.text("scene.shape"); // one of the declared choices
  s.shape = shape == "ucs" ? SceneShape::ucs : shape == "brazilian" ? SceneShape::brazilian
                                                                    : SceneShape::ccnbd;
  s.R     = p.real("scene.radius");
  s.B     = p.real("scene.thickness");
  if (s.shape == SceneShape::ccnbd || s.R == 0 || s.B == 0)
  {
    namespace fs = std::filesystem;
    fs::path sp  = p.text("scene.specimens");
    if (sp.is_relative())
      sp = fs::path(path).parent_path() / sp;
    const SpecimenSet set = read_specimens(sp.string());
    const Specimen*   hit =
        &set.find(p.text("scene.specimen"), path + ": key 'scene.specimen'");
    s.specimen_name = hit->name;
    if (s.R == 0)
      s.R = hit->R;
    if (s.B == 0)
      s.B = hit->B;
    if (s.shape == SceneShape::ccnbd)
      s.chevron = meshes::ChevronGeometry::of(*hit);
  }
  if (s.shape == SceneShape::ccnbd && (s.R != s.chevron->R || s.B != s.chevron->B))
    throw InputError(path + ": keys 'scene.radius'/'scene.thickness' must be 0 for shape ccnbd "
                            "(the notch is given by the specimen file)");
  s.L = s.B;
  // The saw slot must stay thin against the disc (ISRM: about 1.5 mm for D = 75 mm); a slot of
  // D/10 or more is no chevron notch the STCA describes (issue 31).
  if (s.shape == SceneShape::ccnbd && !(p.real("scene.kerf_width") < 0.1 * 2 * s.R))
    throw InputError(path + ": key 'scene.kerf_width': value " +
                     format_g(p.real("scene.kerf_width"), 6) + " m (valid range [0, " +
                     format_g(0.1 * 2 * s.R, 6) + ") m: below a tenth of the disc diameter " +
                     format_g(2 * s.R, 6) + " m)");
  if (p.real("packing.band_half_width") > 0)
  {
    const double cmin = p.real("packing.coarse_radius_min"), cmax = p.real("packing.coarse_radius_max");
    if (!(cmin > 0) || cmax < cmin)
      throw InputError(path + ": keys 'packing.coarse_radius_min'/'packing.coarse_radius_max': values " +
                       format_g(cmin, 6) + ", " + format_g(cmax, 6) +
                       " m (valid: 0 < coarse_radius_min <= coarse_radius_max when "
                       "packing.band_half_width > 0)");
    if (p.real("packing.band_half_width") >= s.R)
      throw InputError(path + ": key 'packing.band_half_width': value " +
                       format_g(p.real("packing.band_half_width"), 6) + " m (valid range (0, " + format_g(s.R, 6) +
                       ") m: inside the specimen radius)");
    const double th = p.real("packing.transition_half_width");
    if (th > 0)
    {
      const double tmin = p.real("packing.transition_radius_min"),
                   tmax = p.real("packing.transition_radius_max");
      if (!(tmin > 0) || tmax < tmin)
        throw InputError(
            path +
            ": keys 'packing.transition_radius_min'/'packing.transition_radius_max': values " +
            format_g(tmin, 6) + ", " + format_g(tmax, 6) +
            " m (valid: 0 < transition_radius_min <= transition_radius_max when "
            "packing.transition_half_width > 0)");
      if (!(th > p.real("packing.band_half_width") && th < s.R))
        throw InputError(path + ": key 'packing.transition_half_width': value " + format_g(th, 6) +
                         " m (valid range (" + format_g(p.real("packing.band_half_width"), 6) + ", " +
                         format_g(s.R, 6) +
                         ") m: between packing.band_half_width and the specimen radius)");
      if (tmax * 6 > std::min(s.R, s.B))
        throw InputError(path + ": key 'packing.transition_radius_max': value " + format_g(tmax, 6) +
                         " m is too large for the specimen (valid range (0, " +
                         format_g(std::min(s.R, s.B) / 6, 6) + "] m)");
    }
    if (cmax * 6 > std::min(s.R, s.B))
      throw InputError(path + ": key 'packing.coarse_radius_max': value " + format_g(cmax, 6) +
                       " m is too large for the specimen (valid range (0, " +
                       format_g(std::min(s.R, s.B) / 6, 6) + "] m)");
  }
  else if (p.real("packing.transition_half_width") > 0)
    throw InputError(path + ": key 'packing.transition_half_width': value " +
                     format_g(p.real("packing.transition_half_width"), 6) +
                     " m needs a band (valid: 0 when packing.band_half_width = 0)");
  else if (p.text("packing.band_source") != "own")
    throw InputError(path + ": key 'packing.band_source': value '" + p.text("packing.band_source") +
                     "' needs a band (valid: own when packing.band_half_width = 0)");
  if (s.material.radius_max * 6 > std::min(s.R, s.B))
    throw InputError(path + ": key 'particle.radius_max': value " + format_g(s.material.radius_max, 6) +
                     " m is too large for the specimen (valid range (0, " +
                     format_g(std::min(s.R, s.B) / 6, 6) + "] m: at least 3 particles across)");
  if (s.shape == SceneShape::ccnbd && p.real("scene.kerf_width") < 2 * s.material.radius_max)
    log::warning(path + ": scene.kerf_width = " + format_g(p.real("scene.kerf_width"), 6) +
                 " m is below 2 radius_max: particles on both faces of the notch can touch");
  const auto& given = set_by_file;
  if (p.real("platen.set_speed") > 0 && given("platen.step_displacement"))
    throw InputError(path + ": key 'platen.set_speed': value " + format_g(p.real("platen.set_speed"), 6) +
                     " m/s and platen.step_displacement = " +
                     format_g(p.real("platen.step_displacement"), 6) +
                     " m both set the platen speed (valid: one of them; set_speed = 0 to use "
                     "step_displacement)");
  if (p.real("platen.elastic_speed_factor") > 1 && p.text("platen.servo") != "energy_ratio")
    throw InputError(path + ": key 'platen.elastic_speed_factor': value " +
                     format_g(p.real("platen.elastic_speed_factor"), 6) +
                     " needs platen.servo = energy_ratio (valid: 1 when platen.servo = " +
                     p.text("platen.servo") +
                     "; without the servo the fast elastic part's vibrations run into the failure)");
  jaw_radius(p, s); // its checks, before the packing
  return s;
}

namespace
{
// The scene's packing keys (docs/dem-model.md Sect. 3): sizes and density from the material,
// the band of fine particles about the crack plane, the relaxation.
PackingOptions packing_options(const Scene& scene, int threads)
{
  const ParameterSet& p = scene.params;
  const Material&     m = scene.material;
  PackingOptions      po;
  po.radius_min            = m.radius_min;
  po.radius_max            = m.radius_max;
  po.density               = m.density;
  po.solid_fraction        = p.real("packing.solid_fraction");
  po.tolerance             = p.real("packing.tolerance");
  po.max_iterations        = p.integer("packing.max_iterations");
  po.seed                  = static_cast<std::uint64_t>(p.integer("scene.seed"));
  po.threads               = threads;
  po.band_half_width       = p.real("packing.band_half_width");
  po.coarse_radius_min     = p.real("packing.coarse_radius_min");
  po.coarse_radius_max     = p.real("packing.coarse_radius_max");
  po.transition_half_width = p.real("packing.transition_half_width");
  po.transition_radius_min = p.real("packing.transition_radius_min");
  po.transition_radius_max = p.real("packing.transition_radius_max");
  po.band_from_uniform     = p.text("packing.band_source") == "uniform";
  return po;
}

// The parallel bonds' keys (Sect. 4, Eqs. 11-17): the material's micro-parameters (Table 2),
// the bonding gap, the notch that no bond crosses.
BondOptions bond_options(const Scene& scene, std::uint64_t seed, int threads)
{
  const Material& m = scene.material;
  BondOptions     bo;
  bo.gap               = scene.params.real("packing.bond_gap");
  bo.modulus           = m.bond_modulus;
  bo.kn_over_ks        = m.bond_kn_ks;
  bo.radius_multiplier = m.bond_radius_multiplier;
  bo.sigma_c           = m.bond_tensile_strength;
  bo.sigma_sd          = m.bond_tensile_strength_sd;
  bo.tau_c             = m.bond_shear_strength;
  bo.tau_sd            = m.bond_shear_strength_sd;
  bo.seed              = seed;
  bo.threads           = threads;
  bo.notch             = scene.chevron ? &*scene.chevron : nullptr;
  return bo;
}

// The kerf of the notch and the loading flats cut from the packing.
ParticleStore cut_kerf_and_flats(const Scene& scene, const ParticleStore& all, Specimen3D& out)
{
  const ParameterSet&       p = scene.params;
  std::vector<std::uint8_t> keep(all.size(), 1);
  const double              kerf = p.real("scene.kerf_width");
  const double              flat = p.real("platen.flat_width");
  const double xflat = flat > 0 ? std::sqrt(scene.R * scene.R - 0.25 * flat * flat) : 1e300;
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    if (scene.chevron && in_kerf(*scene.chevron, kerf, all.pos[i]))
    {
      keep[i] = 0;
      ++out.removed_kerf;
    }
    else if (scene.shape != SceneShape::ucs && std::fabs(all.pos[i].x) + all.radius[i] > xflat)
    {
      keep[i] = 0;
      ++out.removed_flats;
    }
  }
  return select(all, keep);
}

// Confined contact zones: bonds near the platens' starting planes keep their strength
// infinite (docs/dem-model.md Sect. 6).
void confine_platen_zones(Specimen3D& out, double depth)
{
  if (!(depth > 0))
    return;
  double xl = 1e300, xr = -1e300;
  for (std::size_t i = 0; i < out.particles.size(); ++i)
  {
    xl = std::min(xl, out.particles.pos[i].x - out.particles.radius[i]);
    xr = std::max(xr, out.particles.pos[i].x + out.particles.radius[i]);
  }
  for (std::size_t k = 0; k < out.bonds.size(); ++k)
  {
    const double xm =
        0.5 * (out.particles.pos[out.bonds.i[k]].x + out.particles.pos[out.bonds.j[k]].x);
    if (xm - xl < depth || xr - xm < depth)
    {
      out.bonds.sigma_c[k] = out.bonds.tau_c[k] = std::numeric_limits<double>::infinity();
      ++out.unbreakable_bonds;
    }
  }
}

// The platens' keys (Sect. 6, Eq. 18): they start touching the outermost particle at
// `x_left`, `x_right`; jaws of radius Rj; speed, ramp and servo.
void set_platens(Specimen3D& out, const Scene& scene, double Rj, double xl, double xr)
{
  const ParameterSet& p            = scene.params;
  const Material&     m            = scene.material;
  out.platens.enabled              = true;
  out.platens.x_left               = xl;
  out.platens.x_right              = xr;
  out.platens.jaw_radius           = Rj;
  out.platens.step_displacement    = p.real("platen.step_displacement");
  out.platens.ramp_steps           = p.integer("platen.ramp_steps");
  out.platens.servo                = p.text("platen.servo") == "energy_ratio";
  out.platens.servo_ratio          = p.real("platen.servo_ratio");
  out.platens.servo_min_factor     = p.real("platen.servo_min_factor");
  out.platens.law                  = PlatenContactLaw(m.contact_modulus,
                                     m.contact_kn_ks,
                                     p.real("platen.friction"),
                                     p.real("platen.stiffness_factor"));
  out.platens.elastic_speed_factor = p.real("platen.elastic_speed_factor");
}

// The time step (Eq. 21a, then Eq. 21 on the scaled inertia) and the loop's keys.
void set_time_step(Specimen3D& out, const ParameterSet& p, double rmin, int threads)
{
  out.density_scaling = scale_density(
      out.particles,
      Simulation::particle_time_steps(out.particles, out.bonds, out.contact, &out.platens.law),
      p.real("time.density_scaling_quantile"));
  out.dt_critical =
      Simulation::critical_time_step(out.particles, out.bonds, out.contact, &out.platens.law);
  out.options.safety_factor = p.real("time.safety_factor");
  out.options.dt            = out.options.safety_factor * out.dt_critical;
  if (p.real("platen.set_speed") > 0)
    out.platens.step_displacement = p.real("platen.set_speed") * out.options.dt;
  out.options.damping = p.real("time.damping");
  out.options.skin    = p.real("time.skin") * rmin;
  out.options.threads = threads;
}
} // namespace

// The specimen of a scene, in the order it is made (docs/dem-model.md Sects. 3-6): pack, cut
// the kerf and flats, bond, remove loose particles and bond again, confine the platen zones,
// place the platens, choose the time step.
Specimen3D build_specimen(const Scene& scene, int threads)
{
  const ParameterSet&  p = scene.params;
  const Material&      m = scene.material;
  Specimen3D           out;
  const Shape          shape = scene.shape == SceneShape::ucs ? Shape{Shape::Axis::x, scene.R, scene.L}
                                                             : Shape{Shape::Axis::z, scene.R, scene.B};
  const PackingOptions po  = packing_options(scene, threads);
  ParticleStore        all = pack(shape, po, &out.packing);
  if (out.packing.max_overlap > 10 * po.tolerance)
    log::warning("dem packing: relaxation left overlaps up to " + format_g(out.packing.max_overlap, 6) +
                 " r_min (tolerance " + format_g(po.tolerance, 6) +
                 "); lower packing.solid_fraction or raise packing.max_iterations");
  ParticleStore     cut = cut_kerf_and_flats(scene, all, out);
  const BondOptions bo  = bond_options(scene, po.seed, threads);
  // Loose particles (no bond) are removed; then the bonds are made again on the final set.
  BondStore                 b0 = make_bonds(cut, bo);
  std::vector<std::uint8_t> bonded(cut.size(), 0);
  for (std::size_t k = 0; k < b0.size(); ++k)
    bonded[b0.i[k]] = bonded[b0.j[k]] = 1;
  for (auto v : bonded)
    out.removed_loose += !v;
  out.particles = spatial_order(select(cut, bonded), 2 * m.radius_max);
  out.bonds     = make_bonds(out.particles, bo);
  // Bond friction angle (Eq. 16a), the same for every bond.
  out.bonds.tan_phi.assign(out.bonds.size(), std::tan(m.bond_friction_angle * M_PI / 180.0));
  confine_platen_zones(out, p.real("platen.unbreakable_depth"));
  // The platens start touching the outermost particle: a plane at its extent, or a jaw of radius
  // R_j whose centre lies at (x_left + R_j, 0) with |x_i - c| + r_i = R_j for that particle.
  const double Rj  = jaw_radius(p, scene);
  double       vol = 0, xl = 1e300, xr = -1e300, rmin = 1e300;
  for (std::size_t i = 0; i < out.particles.size(); ++i)
  {
    const double r = out.particles.radius[i];
    const Vec3&  x = out.particles.pos[i];
    vol += 4.0 / 3.0 * M_PI * r * r * r;
    const double reach = Rj > 0 ? Rj - std::sqrt((Rj - r) * (Rj - r) - x.y * x.y) : r;
    xl                 = std::min(xl, x.x - reach);
    xr                 = std::max(xr, x.x + reach);
    rmin               = std::min(rmin, r);
  }
  out.solid_fraction = vol / shape.volume();
  out.porosity       = 1 - out.solid_fraction;
  out.coordination   = 2.0 * out.bonds.size() / out.particles.size();
  out.contact        = LinearContactLaw(m.contact_modulus, m.contact_kn_ks, m.friction);
  set_platens(out, scene, Rj, xl, xr);
  set_time_step(out, p, rmin, threads);
  return out;
}
} // namespace ccnbd::dem
