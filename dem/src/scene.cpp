#include "ccnbd/dem/scene.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/specimen.hpp"

#include <cmath>
#include <filesystem>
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
  p.declare_integer("platen.ramp_steps",
                    500,
                    Range::closed(0, 1e9),
                    "steps over which the platen speed ramps up linearly");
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
  p.declare_real("time.safety_factor",
                 0.5,
                 Range{0.0, 5.0, false, true},
                 "-",
                 "time step = safety_factor * critical time step (stable below about 1)");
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
  p.declare_text("run.snapshots",
                 "yes",
                 {"yes", "no"},
                 "write VTU snapshots at 60, 75, 90, 95, 100 % of the peak and post-peak 95 %");
  return p;
}

namespace
{
std::string num(double v)
{
  std::ostringstream os;
  os << v;
  return os.str();
}
} // namespace

Scene read_scene(const std::string& path)
{
  Scene s;
  s.path   = path;
  s.params = scene_parameters();
  s.params.parse_file(path);
  const ParameterSet& p = s.params;
  s.material            = material_from(p);
  if (s.material.radius_min > s.material.radius_max)
    throw InputError(path + ": key 'particle.radius_min': value " + num(s.material.radius_min) +
                     " exceeds particle.radius_max = " + num(s.material.radius_max) +
                     " (valid range (0, radius_max] m)");
  s.shape = p.text("scene.shape");
  s.R     = p.real("scene.radius");
  s.B     = p.real("scene.thickness");
  if (s.shape == "ccnbd" || s.R == 0 || s.B == 0)
  {
    namespace fs = std::filesystem;
    fs::path sp  = p.text("scene.specimens");
    if (sp.is_relative())
      sp = fs::path(path).parent_path() / sp;
    const SpecimenSet set = read_specimens(sp.string());
    const Specimen*   hit = nullptr;
    for (const auto& sp_ : set.specimens)
      if (sp_.name == p.text("scene.specimen"))
        hit = &sp_;
    if (!hit)
      throw InputError(path + ": key 'scene.specimen': value '" + p.text("scene.specimen") +
                       "' is not in " + sp.string());
    s.specimen_name = hit->name;
    if (s.R == 0)
      s.R = hit->R;
    if (s.B == 0)
      s.B = hit->B;
    if (s.shape == "ccnbd")
      s.chevron = meshes::ChevronGeometry::from_notch(hit->R, hit->B, hit->a0(), hit->a1());
  }
  if (s.shape == "ccnbd" && (s.R != s.chevron->R || s.B != s.chevron->B))
    throw InputError(path + ": keys 'scene.radius'/'scene.thickness' must be 0 for shape ccnbd "
                            "(the notch is given by the specimen file)");
  s.L = s.B;
  if (s.material.radius_max * 6 > std::min(s.R, s.B))
    throw InputError(path + ": key 'particle.radius_max': value " + num(s.material.radius_max) +
                     " m is too large for the specimen (valid range (0, " +
                     num(std::min(s.R, s.B) / 6) + "] m: at least 3 particles across)");
  if (s.shape == "ccnbd" && p.real("scene.kerf_width") < 2 * s.material.radius_max)
    log::warning(path + ": scene.kerf_width = " + num(p.real("scene.kerf_width")) +
                 " m is below 2 radius_max: particles on both faces of the notch can touch");
  return s;
}

Specimen3D build_specimen(const Scene& scene, int threads)
{
  const ParameterSet& p = scene.params;
  const Material&     m = scene.material;
  Specimen3D          out;
  const Shape         shape = scene.shape == "ucs" ? Shape{Shape::Axis::x, scene.R, scene.L}
                                                   : Shape{Shape::Axis::z, scene.R, scene.B};
  PackingOptions      po;
  po.radius_min     = m.radius_min;
  po.radius_max     = m.radius_max;
  po.density        = m.density;
  po.solid_fraction = p.real("packing.solid_fraction");
  po.tolerance      = p.real("packing.tolerance");
  po.max_iterations = p.integer("packing.max_iterations");
  po.seed           = static_cast<std::uint64_t>(p.integer("scene.seed"));
  po.threads        = threads;
  ParticleStore all = pack(shape, po, &out.packing);
  if (out.packing.max_overlap > 10 * po.tolerance)
    log::warning("dem packing: relaxation left overlaps up to " + num(out.packing.max_overlap) +
                 " r_min (tolerance " + num(po.tolerance) +
                 "); lower packing.solid_fraction or raise packing.max_iterations");
  // Kerf and flats.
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
    else if (scene.shape != "ucs" && std::fabs(all.pos[i].x) + all.radius[i] > xflat)
    {
      keep[i] = 0;
      ++out.removed_flats;
    }
  }
  ParticleStore cut = select(all, keep);
  BondOptions   bo;
  bo.gap               = p.real("packing.bond_gap");
  bo.modulus           = m.bond_modulus;
  bo.kn_over_ks        = m.bond_kn_ks;
  bo.radius_multiplier = m.bond_radius_multiplier;
  bo.sigma_c           = m.bond_tensile_strength;
  bo.sigma_sd          = m.bond_tensile_strength_sd;
  bo.tau_c             = m.bond_shear_strength;
  bo.tau_sd            = m.bond_shear_strength_sd;
  bo.seed              = po.seed;
  bo.threads           = threads;
  bo.notch             = scene.chevron ? &*scene.chevron : nullptr;
  // Loose particles (no bond) are removed; then the bonds are made again on the final set.
  BondStore                 b0 = make_bonds(cut, bo);
  std::vector<std::uint8_t> bonded(cut.size(), 0);
  for (std::size_t k = 0; k < b0.size(); ++k)
    bonded[b0.i[k]] = bonded[b0.j[k]] = 1;
  for (auto v : bonded)
    out.removed_loose += !v;
  out.particles = select(cut, bonded);
  out.bonds     = make_bonds(out.particles, bo);
  double vol = 0, xl = 1e300, xr = -1e300, rmin = 1e300;
  for (std::size_t i = 0; i < out.particles.size(); ++i)
  {
    const double r = out.particles.radius[i];
    vol += 4.0 / 3.0 * M_PI * r * r * r;
    xl   = std::min(xl, out.particles.pos[i].x - r);
    xr   = std::max(xr, out.particles.pos[i].x + r);
    rmin = std::min(rmin, r);
  }
  out.solid_fraction            = vol / shape.volume();
  out.porosity                  = 1 - out.solid_fraction;
  out.coordination              = 2.0 * out.bonds.size() / out.particles.size();
  out.contact                   = LinearContactLaw(m.contact_modulus, m.contact_kn_ks, m.friction);
  out.platens.enabled           = true;
  out.platens.x_left            = xl;
  out.platens.x_right           = xr;
  out.platens.step_displacement = p.real("platen.step_displacement");
  out.platens.ramp_steps        = p.integer("platen.ramp_steps");
  out.platens.law               = PlatenContactLaw(m.contact_modulus,
                                     m.contact_kn_ks,
                                     p.real("platen.friction"),
                                     p.real("platen.stiffness_factor"));
  out.dt_critical =
      Simulation::critical_time_step(out.particles, out.bonds, out.contact, &out.platens.law);
  out.options.safety_factor = p.real("time.safety_factor");
  out.options.dt            = out.options.safety_factor * out.dt_critical;
  out.options.damping       = p.real("time.damping");
  out.options.skin          = p.real("time.skin") * rmin;
  out.options.threads       = threads;
  return out;
}
} // namespace ccnbd::dem
