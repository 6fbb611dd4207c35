// Calibration of the bonded-particle material to macroscopic targets (paper, Sect. 4.1; issue 5):
// the bond strengths (tensile and shear together) are scaled to reach the peak force P_max of a
// strength scene (the C-8 CCNBD test), the bond and contact moduli (together) to reach the
// Young's modulus E of a modulus scene (the UCS cylinder), and optionally the normal/shear
// stiffness ratios (bond and contact together) to reach its Poisson's ratio.
//
// Physics of the update: with moduli fixed, scaling every strength by s scales every force of a
// quasi-static elastic-brittle-frictional assembly by s, so P_max ~ s; with strengths fixed,
// scaling the moduli by m scales every stiffness by m, so E ~ m (and P_max is unchanged). The
// iteration is therefore a diagonal secant method on the logarithms: log s += (log P* - log P)/b
// with b = 1 at first and then the measured secant slope (clamped to [0.1, 10]), the same for m
// and E; each step is limited to a factor 4. Rate effects couple the two weakly; the secant
// slopes absorb them.
#pragma once

#include "ccnbd/dem/run.hpp"

#include <nlohmann/json.hpp>

#include <functional>

#include <stdexcept>
#include <string>
#include <vector>

namespace ccnbd::dem
{
/// The calibration did not reach its targets within the allowed iterations (the log files are
/// written; no calibrated material is).
class CalibrationError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// Multipliers of the scenes' own micro-parameters.
struct CalibrationFactors
{
  double strength = 1; ///< bond.tensile_strength(_sd), bond.shear_strength(_sd)
  double modulus  = 1; ///< bond.youngs_modulus, particle.youngs_modulus
  double ratio    = 1; ///< bond.stiffness_ratio, particle.stiffness_ratio (for nu)
};

struct CalibrationTargets
{
  double peak_force     = 0; ///< P_max of the strength scene [N]; 0: not a target
  double youngs_modulus = 0; ///< E of the modulus scene [Pa]; 0: not a target
  double poisson_ratio  = 0; ///< nu of the modulus scene; 0: not a target
};

/// What the scenes give for one set of factors.
struct CalibrationResponse
{
  double      peak_force     = 0;  ///< [N] (strength scene; the mean over its seeds)
  std::vector<double> peak_forces; ///< [N] each seed's, in seed order
  double      youngs_modulus = 0;  ///< [Pa] (modulus scene)
  double      poisson_ratio  = -1; ///< -1: the modulus run reports none
  std::string modulus_source;      ///< summary key or "force_displacement fit"
  double      wall_seconds = 0;
};

struct CalibrationOptions
{
  std::string        strength_scene, modulus_scene; ///< either may be empty if not needed
  std::string        out_dir;
  CalibrationTargets targets;
  CalibrationFactors start;
  double             tolerance      = 0.02; ///< |response / target - 1| for every target
  int                max_iterations = 8;    ///< runs of the scenes, the first included
  int                threads        = 1;
  double             stop_force_fraction = 0.9; ///< runs stop soon after the peak
  /// Packing seeds of the strength scene per iteration (its own seed and the next ones): the
  /// response is their mean P_max, the quantity a report over as many seeds averages.
  int                seeds = 1;
  std::string        command_line;
  std::string        material_out; ///< when converged, the material file (calibrated_material.hpp)
  /// Runs the independent runs of one iteration (the strength scene at each seed, then the
  /// modulus scene): map(n, run) returns run(0), ..., run(n - 1) in order. Empty: one after the
  /// other. `ccnbd dem calibrate` under mpirun shares them out over the ranks
  /// (pipeline::map_over_ranks); each run is the same computation either way, so the calibration
  /// is the same for any rank count.
  std::function<std::vector<nlohmann::json>(std::size_t,
                                            const std::function<nlohmann::json(std::size_t)>&)>
       map;
  bool primary = true; ///< writes the logs and files (false: the other MPI ranks)
};

struct CalibrationIteration
{
  int                 iteration = 0; ///< 1-based
  CalibrationFactors  factors;
  CalibrationResponse response;
  double              error_peak_force = 0, error_modulus = 0, error_poisson = 0; ///< relative
};

struct CalibrationResult
{
  std::vector<CalibrationIteration> iterations;
  bool                              converged = false;
  CalibrationFactors                factors; ///< of the last (converged) iteration
};

/// Young's modulus from a compression curve: least-squares slope of stress F/area against
/// strain (platen approach)/length over the pre-peak samples with lo <= F/F_max <= hi.
/// Throws std::invalid_argument with fewer than 3 such samples.
double youngs_modulus_from_curve(const std::vector<Sample>& samples,
                                 double                     area,
                                 double                     length,
                                 double                     lo = 0.2,
                                 double                     hi = 0.6);

/// The scene file text of `scene_path` with the factors applied and an absolute specimen path;
/// with stop_force_fraction > 0 also no snapshots, no checkpoints and a stop at that fraction of
/// the peak (the calibration runs), with 0 the scene's own run settings (the calibrated scene).
std::string calibrated_scene_text(const std::string&        scene_path,
                                  const CalibrationFactors& f,
                                  double                    stop_force_fraction);

/// Runs the scenes the targets need for one set of factors (in dir/strength, dir/modulus).
CalibrationResponse evaluate(const CalibrationOptions& o,
                             const CalibrationFactors& f,
                             const std::string&        dir);

/// The calibration loop. Writes out_dir/calibration.csv and calibration.json after every
/// iteration and, when converged, out_dir/calibrated_scene_strength.toml (and _modulus) and the
/// material file `material_out` (if given); throws
/// CalibrationError (after writing the logs) when it does not converge, InputError on bad
/// options (no target, a target without its scene, tolerance out of range).
CalibrationResult calibrate(const CalibrationOptions& o);
} // namespace ccnbd::dem
