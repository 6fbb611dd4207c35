// Where the G-method's fracture energy and LEFM's energy release part (issue 26, item 5): for
// one DEM run, measured from its own AE events and energy samples (docs/gmethod.md "The
// consistency check and its parts"):
//   * off-plane microcracking: the share of broken bonds, and of the strain energy they held,
//     farther than `off_plane_distance` from the crack plane y = 0 (E_s counts them; LEFM's
//     crack of the outline's area does not);
//   * an R-curve: the local slope dE_s/dA in successive windows of equal fracture-area growth
//     from the first crack to the last sample (a G that grows as the crack grows is an R-curve;
//     the G-method's one slope about the peak hides it);
//   * the bond energy per fracture area: the strain energy of the bonds that broke up to a
//     sample over the outline area then, against the G of the regression (E_s also holds the
//     energy the breaks released as waves and friction, which the bonds' own energy does not).
#pragma once

#include "ccnbd/compare/gmethod.hpp"
#include "ccnbd/compare/gmethod_run.hpp"

#include <vector>

namespace ccnbd::compare
{
struct GMethodDecomposition
{
  double      off_plane_distance = 0;           ///< |y| beyond which a break is off-plane [m]
  long        up_to_step         = 0;           ///< events counted up to this step
  std::size_t events = 0, events_off_plane = 0; ///< broken bonds up to it
  double      bond_energy = 0, bond_energy_off_plane = 0; ///< their strain energy [J]
  double      off_plane_count_fraction = 0, off_plane_energy_fraction = 0;
  std::vector<double> window_area, window_G;   ///< R-curve: window centre area [m^2], slope [J/m^2]
  double              r_curve_ratio = 0;       ///< last window's G over the first's (0: < 2 windows)
  int                 peak_window   = -1;      ///< the window (index above) holding the peak's area
  double              bond_energy_per_area = 0; ///< bond_energy / fracture area at up_to_step [J/m^2]
};

/// The parts of one run's G-method (gm: run_gmethod of the run's events and samples). Events and
/// energy are counted up to the last sample of the widest regression group (the window the G
/// comes from; the whole run when there are no groups). `windows` >= 2 equal steps of area from
/// the first sample with a crack to the last sample. Throws InputError for a non-positive
/// off_plane_distance or windows < 2.
GMethodDecomposition decompose_gmethod(const std::vector<AeEvent>& events,
                                       const GMethodReport&        gm,
                                       double                      off_plane_distance,
                                       int                         windows = 4);
} // namespace ccnbd::compare
