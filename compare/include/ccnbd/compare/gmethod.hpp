// The G-method (Xu et al., Sect. 3 and 4.3): fracture outline from acoustic-emission (AE) events,
// fracture area, accumulated fracture energy against area, regression groups around the peak
// force (Table 3), and K_IC from G (Eq. 3).
//
// Coordinates (docs/geometry.md): the crack plane is y = 0; events are projected onto it, x is the
// cracking direction (along the load), z runs through the thickness.
#pragma once

#include "ccnbd/compare/stats.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"

#include <array>
#include <string>
#include <vector>

namespace ccnbd::compare
{
struct AeEvent
{
  long   step = 0;
  double x = 0, y = 0, z = 0; ///< position of the broken bond's midpoint [m]
  double energy = 0;          ///< strain energy the bond held when it broke [J] (0: not given)
};

/// The outline rule (docs/gmethod.md). The thickness is cut into `slices` slices; in each slice
/// and on each side of the centre (x > 0 and x < 0) the events' distances d = |x| - n(z) beyond
/// the notch edge n(z) are sorted. The crack is the run of events that starts at the notch edge
/// and continues without a gap wider than G = gap_factor * s, where s is the median spacing of
/// consecutive events pooled over all slices (the density of the crack itself, since dense
/// cracked slices contribute most gaps); events beyond such a gap are stray microcracks ahead
/// of the front and ignored. The front is extrapolated from the top of the run: with x_a and x_b
/// the a- and b-quantiles of |x| in the run (a = quantile_lo, b = quantile), the front is
///   x_f = x_b + (1 - b)/(b - a) (x_b - x_a),
/// exact for events spread evenly up to the front, blind to the few events beyond the b-quantile.
/// The slice's cracked area integrates max(0, x_f - n(z)) over the slice, so a front that meets
/// the curved notch edge inside a slice is counted right. A run of fewer than `min_events`
/// events means no crack in that slice side (front = notch edge).
struct OutlineRule
{
  int    slices      = 12;
  double quantile    = 0.95;
  double quantile_lo = 0.75;
  int    min_events = 3;
  double gap_factor = 20.0;
  double max_gap    = 0; ///< > 0: use this G [m] instead of deriving it from the events
};

struct Outline
{
  std::vector<double> z;           ///< slice centres [m], ascending
  std::vector<double> front_pos;   ///< front on the +x side at each slice [m]
  std::vector<double> front_neg;   ///< front on the -x side (a positive distance) [m]
  std::vector<int>    events_pos, events_neg; ///< events in the crack run of each slice side
  double              max_gap = 0;                ///< G of the rule [m]
  int                 stray_events = 0;           ///< events beyond a gap, ignored
  double              cracked_area = 0; ///< newly cracked area, notch excluded [m^2]
  double              outline_area = 0; ///< area inside the closed outline, notch included [m^2]
  /// The closed polygon (x, z): +x front for ascending z, then -x front for descending z.
  std::vector<std::array<double, 2>> polygon() const;
};

/// The front of one side (+1: x > 0, -1: x < 0) as a polyline (x, z) across the cracked slices,
/// ending on the notch edge (where the front x_f meets it, at |z| = b(x_f)/2); empty if no slice
/// of that side is cracked. x keeps its sign.
std::vector<std::array<double, 2>> front_polyline(const Outline&                 o,
                                                  const meshes::ChevronGeometry& g,
                                                  int                            side);

/// The two sides folded into one symmetric outline (what a symmetric FEM model of the disc,
/// with equal cracks on both sides, can take): per slice, front_pos = front_neg = the mean of the
/// two sides' fronts (a side with no crack there counts with its notch edge), events = their sum.
/// The DEM's cracks grow unevenly on the two sides; the +x side alone can be empty at the peak
/// while the -x side is well cracked.
Outline symmetric_outline(const Outline& o);

/// The critical front of the FEM: symmetric_outline(o) reduced to its longest run of adjacent
/// cracked slices (front past the notch edge; the run with more events on a tie). A crack front
/// is one connected curve; a cracked slice cut off from it by an uncracked one is damage near a
/// face or a platen (seen at the face slice of the coarse C-12 and C-35 runs, x_f = 31 mm), and
/// is reset to the notch edge here.
Outline critical_front_outline(const Outline& o, const meshes::ChevronGeometry& g);

/// Outline of the events (all of them: filter by step before calling).
Outline detect_outline(const std::vector<AeEvent>&     events,
                       const meshes::ChevronGeometry& geometry,
                       const OutlineRule&             rule);

/// Area of a simple polygon (shoelace) and of the convex hull of points (x, z), for comparison.
double polygon_area(const std::vector<std::array<double, 2>>& p);
double convex_hull_area(std::vector<std::array<double, 2>> p);

/// One energy sample of a DEM run.
struct EnergySample
{
  long   step  = 0;
  double force = 0;    ///< platen force [N]
  double fracture_energy = 0; ///< E_s = E_w - (E_p + E_k + E_f), Eq. 8 [J]
  double area = 0;     ///< fracture area at this step [m^2] (filled by the G-method)
};

struct RegressionGroup
{
  int       index = 0;  ///< 1-based, as in Table 3
  int       first = 0, last = 0; ///< sample indices, inclusive
  LinearFit fit;
};

struct GMethodResult
{
  std::vector<RegressionGroup> groups;
  int                          peak_index = 0;
  /// G over the groups [J/m^2]: the inverse-variance (1/se^2) weighted mean of the groups'
  /// slopes (the plain mean when a group fits exactly), their plain mean, and their plain spread
  double                       G_mean = 0, G_unweighted = 0, G_sd = 0;
  /// Standard uncertainty of G_mean from the regressions. The groups' windows are nested about
  /// the same peak, so their slopes are not independent; they are taken as fully correlated,
  /// for which the weighted mean's standard error is the weighted mean of the groups' standard
  /// errors, sum w_k se_k / sum w_k (the largest value any correlation between 0 and 1 gives).
  double                       G_se = 0;
  std::vector<std::string>     warnings;             ///< where the method failed or is doubtful
};

/// Sets G_mean (inverse-variance weighted mean of the groups' slopes; the plain mean when a
/// group's slope has no standard error), G_unweighted, G_sd (plain) and G_se (fully
/// correlated groups, the same weights) from `r.groups`.
void combine_group_slopes(GMethodResult& r);

/// Table 3: `n_groups` windows symmetric about the peak force, half-widths growing linearly from
/// `min_half_width` samples to `max_fraction` of the samples on the shorter side of the peak;
/// least squares E_s = G A + c in each. Warns on windows past the data, areas that do not grow,
/// R^2 falling, too few samples.
GMethodResult regress_energy_area(const std::vector<EnergySample>& samples,
                                  int                              n_groups       = 7,
                                  int                              min_half_width = 5,
                                  double                           max_fraction   = 1.0);

/// The fracture energy of a clean planar cut through a bonded packing (docs/gmethod-study.md,
/// "Why our G is not the paper's"): a plane crosses 3 phi Z / (8 pi r^2) bonds per m^2 (number
/// density phi / (4/3 pi r^3), Z/2 bonds per particle, mean projected length r), each holding
/// pi (lambda r)^2 (2r) sigma_t^2 / (2 E_b) at its tensile strength (docs/dem-model.md Eqs. 11-13),
///   G_cut = 3 phi Z lambda^2 r sigma_t^2 / (8 E_b)   [J/m^2],  proportional to r.
/// Arguments: solid fraction phi, mean coordination number Z, bond radius multiplier lambda,
/// mean particle radius r [m], bond tensile strength sigma_t [Pa], bond modulus E_b [Pa].
double clean_cut_fracture_energy(double solid_fraction,
                                 double coordination,
                                 double radius_multiplier,
                                 double radius_mean,
                                 double tensile_strength,
                                 double bond_modulus);
} // namespace ccnbd::compare
