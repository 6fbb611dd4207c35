// Stages of `ccnbd report` (docs/report.md), shared by report.cpp, report_stages.cpp,
// report_gmethod.cpp and report_jobs.cpp: cache keys, the method adapters of every stage with
// their report level, the DEM material, and the --jobs workers.
#pragma once

#include "ccnbd/compare/report.hpp"
#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/dem/calibrated_material.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <cstdio>
#include "ccnbd/core/format.hpp"
#include "ccnbd/core/hash.hpp"

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ccnbd::pipeline::report_stage
{
using ccnbd::fnv1a; // core/hash.hpp

inline std::string specimen_row(const Specimen& s)
{
  std::ostringstream row;
  row.precision(17);
  row << s.R << s.B << s.alpha0 << s.alpha1 << s.Pmax;
  return row.str();
}

// Existing files of a run folder, by the roles the report's figures read (report.hpp).
inline void add_artifacts(compare::MethodResult&                                  r,
                   const std::string&                                      dir,
                   const std::vector<std::pair<std::string, std::string>>& roles)
{
  for (const auto& [role, file] : roles)
    if (std::filesystem::exists(dir + "/" + file))
      r.artifacts[role] = dir + "/" + file;
}

/// The report level of the iso-K stage: `n_areas` crack areas of straight fronts at alpha
/// spaced `spacing` apart and centred on fem_stca's alpha_m (else on the middle of
/// isok.alpha_min..alpha_max), mesh and iteration parameters of `ccnbd front isok` with `sets`
/// (key=value; mesh.* to the mesh) applied.
struct IsoKLevel
{
  int                      n_areas = 3;
  double                   spacing = 0.06;
  std::vector<std::string> sets;
};
compare::Method fem_isok_stage(const IsoKLevel& level);

/// The report level of the cohesive stage: `ccnbd cohesive --target-pmax` (fem::cohesive_kic)
/// with P1 elements under opening control on the command's default mesh, the assumed tensile
/// strength `sigma_t_Pa`, E and nu of the reference file, then `sets` (key=value; mesh.* to the
/// mesh).
struct CohesiveLevel
{
  double                   sigma_t_Pa = 8e6;
  bool                     sigma_t_assumed = true; ///< false: measured (sigma_t_source says how)
  std::string              sigma_t_source;
  nlohmann::json           sigma_t_run; ///< the DEM Brazilian run behind a measured sigma_t
  double                   E = 0, nu = 0; ///< 0: the cohesive parameters' defaults
  std::string              elastic_source;
  std::vector<std::string> sets;
};
compare::Method cohesive_stage(const CohesiveLevel& level);
/// Applies the levels' key=value sets to fresh parameter sets: InputError naming the option,
/// key and value when one is wrong (before anything is written).
void check_levels(const std::vector<std::string>& curved,
                  const IsoKLevel&                isok,
                  const CohesiveLevel&            cohesive);

/// Our FEM with the DEM's critical front (g_method before it), `sets` key=value applied to
/// `ccnbd front ystar`'s parameters (mesh.* to the mesh).
compare::Method fem_curved_stage(const std::vector<std::string>& sets);

/// The DEM material of the report's G-method: the scene's own micro-parameters, or a calibrated
/// material file (checked against the scene before anything runs).
struct DemMaterial
{
  std::string                            file; ///< empty: the scene's own (uncalibrated)
  std::optional<dem::CalibratedMaterial> calibrated;
  double                                 E = 0, nu = 0; ///< elastic constants for Eq. 3
  std::string                            elastic_source;
};

/// `file` is "none" (the scene's own micro-parameters, the reference E and nu) or a calibrated
/// material, which must have been calibrated on `scene` (InputError naming both otherwise) and
/// brings its own E and nu (cmd_report_gmethod.cpp).
DemMaterial dem_material(const std::string&    file,
                         const std::string&    scene,
                         const ReferenceValue& E,
                         const ReferenceValue& nu);

/// The DEM G-method over `seeds` packing seeds of `scene_path` with the specimen and the material
/// swapped in (`given_runs`: SPECIMEN -> an existing run used alone), cmd_report_gmethod.cpp.
compare::Method dem_gmethod(const std::string&                 scene_path,
                            const std::string&                 specimens_path,
                            const DemMaterial&                 mat,
                            int                                seeds,
                            std::map<std::string, std::string> given_runs);

/// The Brazilian (splitting) tensile strength of the G-method's DEM material at the report's
/// resolution: the report's scene with scene.shape = brazilian (the same particles, packing, jaws
/// and material; the specimen's D and B), sigma_t = 2 P_max / (pi D B) (ISRM 1978), one run at
/// the scene's seed, cached in cache_dir (cmd_report_gmethod.cpp).
struct BrazilianStrength
{
  double      sigma_t = 0, peak_force = 0, D = 0, B = 0;
  long        seed    = -1;
  std::string run_dir;
};
BrazilianStrength dem_brazilian_strength(const std::string& scene_path,
                                         const DemMaterial& mat,
                                         const std::string& cache_dir,
                                         int                threads);

/// `--jobs`: runs this program's command line plus `--worker NAME` for every specimen, at most
/// `jobs` processes at a time (cmd_report_jobs.cpp); returns the specimens whose worker failed.
std::vector<std::string> run_report_workers(const std::vector<std::string>& specimens, int jobs);
} // namespace ccnbd::pipeline::report_stage
