// `ccnbd dem run SCENE --out DIR`: builds the specimen of a scene, loads it to failure and
// writes force_displacement.csv, energy.csv, ae_events.csv, summary.json, used_parameters.toml,
// VTU/PVD snapshots and checkpoints (docs/dem-model.md Sect. 9).
#pragma once

#include "ccnbd/dem/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ccnbd::dem
{
struct RunOptions
{
  std::string out_dir;
  int         threads = 1;
  std::string resume;         ///< checkpoint to continue from (same scene)
  long        max_steps = -1; ///< overrides run.max_steps when >= 0 (stop early, e.g. tests)
  std::string command_line;
};

/// One row of force_displacement.csv and energy.csv.
struct Sample
{
  long        step = 0;
  double      time = 0, displacement = 0, force = 0, force_left = 0, force_right = 0;
  EnergyBooks books;
  long        broken         = 0;
  double      lateral_strain = 0; ///< UCS: mean radial strain of the mantle's middle half [-]
  double      gauge_strain   = 0; ///< UCS: axial shortening strain between two gauge slabs [-]
};

struct RunResult
{
  std::vector<Sample>  samples;
  std::vector<AeEvent> events;
  nlohmann::json       summary;
};

RunResult run_scene(const std::string& scene_path, const RunOptions& options);

/// Loads the state of a run checkpoint (OUT/checkpoints/step_*.bin of `ccnbd dem run`) into sim,
/// built from the same scene. Throws InputError, its message led by `option`, when the file
/// cannot be read or was written for other scene parameters.
void load_run_checkpoint(const std::string& path,
                         const Scene&       scene,
                         Simulation&        sim,
                         const std::string& option = "--resume");

/// VTU of the particles (radius, velocity, displacement, damage, id) [ParaView].
std::string particles_vtu(const Simulation& sim);
/// VTU of the broken bonds so far (points at the bond midpoints, mode, step, energy).
std::string cracks_vtu(const std::vector<AeEvent>& events);
} // namespace ccnbd::dem
