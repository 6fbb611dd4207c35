// A calibrated DEM material as a data file (issue 26): the micro-parameters that
// `ccnbd dem calibrate` scaled, the scenes they were calibrated on (their identity: every
// parameter but the specimen, the seed, the run settings and the calibrated keys), and the
// calibration's targets, values reached, residuals and iterations. A scene takes the material
// only when its identity is the calibration scene's: the same particle sizes, packing, load
// model and time step rule (calibrated micro-parameters belong to a resolution, docs/gmethod-study.md).
#pragma once

#include "ccnbd/dem/calibrate.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ccnbd::dem
{
/// The keys the calibration scales (calibrated_scene_text): what a material file holds.
const std::vector<std::string>& calibrated_keys();

/// The identity of a scene file: "key = value" of every scene parameter except scene.specimen,
/// scene.specimens, scene.seed, run.* and calibrated_keys(), sorted by key.
std::vector<std::pair<std::string, std::string>> scene_identity(const std::string& scene_path);

struct CalibratedMaterial
{
  std::string                   path;
  std::map<std::string, double> values; ///< calibrated_keys() -> value [SI]
  std::string strength_scene, modulus_scene; ///< the files calibrated on (as given then)
  std::string specimen; ///< the strength scene's specimen (whose P_max was the target)
  std::vector<std::pair<std::string, std::string>> strength_identity, modulus_identity;
  double target_peak_force = 0, target_youngs_modulus = 0, target_poisson_ratio = 0; ///< 0: none
  double peak_force = 0, youngs_modulus = 0, poisson_ratio = -1; ///< reached
  double error_peak_force = 0, error_youngs_modulus = 0, error_poisson_ratio = 0;
  double tolerance  = 0;
  int    iterations = 0;
  long   seed_strength = -1, seed_modulus = -1; ///< packing seeds of the calibration runs
  int    seeds_strength = 1; ///< seeds (from seed_strength on) whose mean P_max was the response
  std::string command;

  /// The scene sections that give a scene this material ("[particle]", "[bond]"), appended to a
  /// scene's text (a later value of a key overrides an earlier one).
  std::string scene_overrides() const;
};

/// The material file of a converged calibration (header: the command, the targets, every
/// iteration's factors, values and residuals; then [calibration], [particle], [bond]).
std::string calibrated_material_text(const CalibrationOptions& o, const CalibrationResult& r);

/// Reads a material file written by calibrated_material_text (InputError naming the file, line,
/// key and range on bad content; a file without [calibration] is not a calibrated material).
CalibratedMaterial read_calibrated_material(const std::string& path);

/// InputError unless `scene_path` has the identity of the material's strength scene: names the
/// material file, both scenes and every key that differs, with both values.
void check_material_fits_scene(const CalibratedMaterial& m, const std::string& scene_path);
} // namespace ccnbd::dem
