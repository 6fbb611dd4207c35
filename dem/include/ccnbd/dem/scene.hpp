// DEM scenes: data files (ParameterSet TOML subset, data/scenes/*.toml) that name the specimen,
// the material (Table 2 defaults), the packing, the platens, the time step and the outputs.
// Every parameter is declared once here, with default, range, unit and meaning.
#pragma once

#include "ccnbd/core/params.hpp"
#include "ccnbd/dem/density_scaling.hpp"
#include "ccnbd/dem/material.hpp"
#include "ccnbd/dem/packing.hpp"
#include "ccnbd/dem/simulation.hpp"

#include <optional>
#include <string>

namespace ccnbd::dem
{
/// Material keys (particle.*, bond.*) plus the scene keys.
ParameterSet scene_parameters();

/// The specimen of a scene (key scene.shape).
enum class SceneShape
{
  ccnbd,     ///< the chevron-notched disc of a specimen file
  brazilian, ///< the disc without its notch
  ucs        ///< a cylinder loaded on its flat ends
};
/// "ccnbd", "brazilian" or "ucs", as scene.shape spells it.
std::string to_string(SceneShape s);

struct Scene
{
  ParameterSet params{"scene"};
  std::string  path;
  SceneShape   shape = SceneShape::ccnbd;
  Material     material;
  double       R = 0, B = 0, L = 0; ///< disc radius/thickness or cylinder radius/length [m]
  std::optional<meshes::ChevronGeometry> chevron;
  std::string                            specimen_name;
};

/// Reads and checks a scene file. Relative specimen paths are relative to the scene's folder.
/// Throws InputError naming file, key, value and valid range.
Scene read_scene(const std::string& path);

/// A specimen ready to load: packed, notched, bonded, with platens and time step.
struct Specimen3D
{
  ParticleStore     particles;
  BondStore         bonds;
  LinearContactLaw  contact;
  Platens           platens;
  SimulationOptions options;
  PackingStats      packing;
  double            solid_fraction = 0; ///< after notch and flats, of the shape volume
  double            porosity       = 0;
  double            coordination   = 0; ///< 2 bonds / particles
  long              removed_kerf = 0, removed_flats = 0, removed_loose = 0;
  long              unbreakable_bonds = 0; ///< in the platen zones (platen.unbreakable_depth)
  double            dt_critical = 0; ///< Eq. 21, after the density scaling
  DensityScaling    density_scaling;
};

Specimen3D build_specimen(const Scene& scene, int threads);
} // namespace ccnbd::dem
