// `ccnbd gmethod DIR`: the G-method applied to a DEM run directory (docs/gmethod.md).
//   DIR/ae_events.csv  one row per broken bond: step, x_m, y_m, z_m (more columns are ignored)
//   DIR/energy.csv     step, either E_s_J or E_w_J, E_c_J, E_b_J, E_k_J, E_f_J
//                      (Eq. 8: E_s = E_w - (E_c + E_b + E_k + E_f)), and force_N; without
//                      force_N the force comes from DIR/force_displacement.csv (step, force_N)
//                      at the same or the nearest earlier step
#pragma once

#include "ccnbd/compare/gmethod.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ccnbd::compare
{
struct GMethodOptions
{
  OutlineRule rule;
  int         n_groups       = 7;
  int         min_half_width = 5;
  double      max_fraction   = 0.9;
  double      E  = 0; ///< Young's modulus of the bonded material [Pa]
  double      nu = 0; ///< Poisson's ratio
  std::string elastic_source; ///< where E and nu come from (stated in the output)
  int         min_events = 50; ///< fewer AE events in the whole run: warning
  bool        subtract_damping = true; ///< E_s without the damping work (read_energy_samples)
  /// Optional (null: not written): the DEM run's particle size and the clean-cut fracture
  /// energy at it (clean_cut_fracture_energy), written as gmethod.json "resolution".
  nlohmann::json resolution;
};

/// One of the paper's six stages (Fig. 5 and 6): 60, 75, 90, 95, 100 % of the peak force before
/// the peak, and 95 % after it.
struct Stage
{
  std::string name;
  int         sample = -1; ///< index into the energy samples, -1 if the run never got there
  Outline     outline;
};

struct GMethodReport
{
  double                    max_gap = 0;      ///< G of the outline rule, from all events [m]
  int                       area_decreases = 0; ///< samples where the raw outline area fell
  double                    max_area_drop = 0;  ///< largest fall, relative to the area then
  std::vector<EnergySample> samples; ///< with the fracture area filled in (running maximum)
  GMethodResult             regression;
  std::vector<Stage>        stages;
  double                    kic_plane_strain = 0, kic_plane_stress = 0; ///< [Pa*m^0.5]
  std::size_t               n_events = 0;
  std::size_t               events_to_peak = 0; ///< AE events up to the peak force's sample
  /// a/R of the straight front whose ligament area (one side) is half the cracked area at the
  /// peak (peak_alpha_equivalent); a0/R when nothing cracked
  double                    peak_alpha_equivalent = 0;
  std::vector<std::string>  warnings;
};

/// Equivalent straight front: the crack length a in [a0, inf) whose cracked ligament area on
/// one side of the centre, ChevronGeometry::ligament_area(a), equals `area_one_side` (bisection
/// on the monotonic ligament area; past a1 the front spans the thickness and grows by B per
/// unit a). Used to say how far the DEM's critical front is past the chevron tip.
double equivalent_straight_front(const meshes::ChevronGeometry& g, double area_one_side);

GMethodReport run_gmethod(std::vector<AeEvent>           events,
                          std::vector<EnergySample>      samples,
                          const meshes::ChevronGeometry& geometry,
                          const GMethodOptions&          options);

/// Reads DIR/ae_events.csv and DIR/energy.csv (InputError on missing files or columns).
std::vector<AeEvent>      read_ae_events(const std::string& path);
/// With `subtract_damping` and an E_d_J column (energy dissipated by numerical damping), E_s is
/// E_w - (E_c + E_b + E_k + E_f + E_d): damping work is not fracture energy. The paper's Eq. 8
/// has no damping term (its DEM reported none); without E_d_J the flag changes nothing.
std::vector<EnergySample> read_energy_samples(const std::string& path,
                                              const std::string& force_path       = "",
                                              bool               subtract_damping = false);

/// gmethod.json, energy_area.csv, fronts.csv (the six stages), critical_front.csv (the front at
/// peak as a polyline for `ccnbd mesh --front`), fronts.svg (Fig. 6), energy_area.svg (Fig. 7).
void write_gmethod_outputs(const GMethodReport&           r,
                           const GMethodOptions&          options,
                           const meshes::ChevronGeometry& geometry,
                           const std::string&             out_dir,
                           const std::string&             command_line);
nlohmann::json to_json(const GMethodReport& r, const GMethodOptions& options);
} // namespace ccnbd::compare
