// The contract of a DEM run folder (issue 30), as meshes/mesh_contract.hpp is for meshes: the
// files that `ccnbd dem run` (dem/src/run.cpp) writes and that the G-method, the report, the
// calibration and the studies read, their columns (SI units in the names) and the summary keys
// they rely on. The writer and every reader name them here, so a renamed column breaks the
// build, not a run. It lives in core/ because both dem/ (the writer) and compare/ (readers that
// do not link the engine) use it.
//
//   DIR/used_parameters.toml     the scene as run (every parameter, defaults included)
//   DIR/force_displacement.csv   one row per sample: step, time_s, displacement_m, force_N, ...
//   DIR/energy.csv               the energy books of Eqs. 4-8 per sample
//   DIR/ae_events.csv            one row per broken bond (acoustic-emission event)
//   DIR/summary.json             peak, energy closure, packing, platens, timings, seed
//   DIR/checkpoints/step_*.bin   restart points
//   DIR/gmethod/                 `ccnbd gmethod DIR`: gmethod.json, energy_area.csv, fronts.csv,
//                                critical_front.csv
#pragma once

#include <string>

namespace ccnbd::dem_run
{
// ---- files
inline constexpr const char* used_parameters        = "used_parameters.toml";
inline constexpr const char* force_displacement_csv = "force_displacement.csv";
inline constexpr const char* energy_csv             = "energy.csv";
inline constexpr const char* ae_events_csv          = "ae_events.csv";
inline constexpr const char* summary_json           = "summary.json";
inline constexpr const char* checkpoints_dir        = "checkpoints";
inline constexpr const char* gmethod_dir            = "gmethod";
inline constexpr const char* gmethod_json           = "gmethod.json";
inline constexpr const char* energy_area_csv        = "energy_area.csv";
inline constexpr const char* fronts_csv             = "fronts.csv";
inline constexpr const char* critical_front_csv     = "critical_front.csv";

/// DIR/FILE.
inline std::string path(const std::string& dir, const char* file)
{
  return dir + "/" + file;
}

// ---- columns (the CSV headers below are these names in order)
namespace col
{
inline constexpr const char* step         = "step";
inline constexpr const char* time         = "time_s";
inline constexpr const char* displacement = "displacement_m";
inline constexpr const char* force        = "force_N";
/// the force column of run folders written before the platen force was renamed force_N
inline constexpr const char* force_legacy = "platen_force_N";
inline constexpr const char* E_w          = "E_w_J"; ///< boundary work (Eq. 4)
inline constexpr const char* E_c          = "E_c_J"; ///< contact strain energy
inline constexpr const char* E_b          = "E_b_J"; ///< bond strain energy
inline constexpr const char* E_k          = "E_k_J"; ///< kinetic energy
inline constexpr const char* E_f          = "E_f_J"; ///< friction work
inline constexpr const char* E_d          = "E_d_J"; ///< damping work
inline constexpr const char* E_s          = "E_s_J"; ///< fracture energy, Eq. 8
/// the fracture-energy column of run folders written before E_s_J
inline constexpr const char* E_s_legacy   = "fracture_energy_J";
inline constexpr const char* x            = "x_m";
inline constexpr const char* y            = "y_m";
inline constexpr const char* z            = "z_m";
inline constexpr const char* energy       = "energy_J"; ///< an AE event's released energy
} // namespace col

/// The header lines the writer emits (each a list of the columns above and the writer's own).
inline constexpr const char* force_displacement_header =
    "step,time_s,displacement_m,force_N,force_left_N,force_right_N,lateral_strain,"
    "axial_gauge_strain\n";
inline constexpr const char* energy_header =
    "step,displacement_m,force_N,E_w_J,E_c_J,E_b_J,E_k_J,E_f_J,E_d_J,E_broken_J,E_ejected_J,E_s_J,"
    "imbalance_J,broken_bonds\n";
inline constexpr const char* ae_events_header =
    "step,time_s,displacement_m,force_N,x_m,y_m,z_m,mode,energy_J,id_i,id_j\n";

// ---- summary.json keys read by other parts
namespace key
{
inline constexpr const char* peak_force           = "peak_force_N";
inline constexpr const char* displacement_at_peak = "displacement_at_peak_m";
inline constexpr const char* time_step            = "time_step_s";
inline constexpr const char* critical_time_step   = "critical_time_step_s";
inline constexpr const char* packing              = "packing";
} // namespace key
} // namespace ccnbd::dem_run
