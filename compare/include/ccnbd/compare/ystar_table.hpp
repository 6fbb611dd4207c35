// The open Y*_min table of the CCNBD over the validity range of the ISRM method (issue 27): the
// grid of geometries, the table file, its interpolation, and two closed forms fitted to it.
//
// Grid. The ISRM validity range (data/isrm-ccnbd-validity.csv) bounds alpha1 in [0.4, 0.8] and
// alphaB in [1.1729 alpha1^1.6666, 1.04]: for a given alphaB the valid alpha1 run from
// alpha1_min up to alpha1_hi(alphaB). The table is a tensor grid in (alpha0, alphaB, t), with
// t in [0, 1] (below): every grid point is a
// valid geometry, and the range's curved edge is a grid line. The lower end alpha1_lo is 0.4 or,
// for thick discs, the smallest alpha1 a circular saw can cut (alpha1_lower): the grid is a tensor
// grid in (alpha0, alphaB, t) with t = (alpha1 - alpha1_lo)/(alpha1_hi - alpha1_lo). Along each (alpha0, alphaB) line
// the alpha1 nodes are equally spaced at no more than alpha1_step (and at least n_alpha1_min).
//
// Interpolation (ystar_table_value): on ln Y*_min at the query's alpha1, 3-point Lagrange across
// the alpha0 and alphaB lines nearest the query, each line evaluated by 4-point Lagrange in alpha1
// (linear extrapolation of ln Y where a neighbouring line ends short of the query's alpha1).
//
// Closed forms (ystar_table_fit.cpp): the ISRM form Y*_min = u exp(v alpha1) with u, v fitted on
// each (alpha0, alphaB) line and interpolated linearly between lines, as labs use the ISRM
// table; and one smooth polynomial of ln Y*_min in (alpha0, alpha1, alphaB) over the whole range.
#pragma once

#include "ccnbd/compare/validity.hpp"
#include "ccnbd/core/params.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace ccnbd::compare
{
/// The grid's parameters (section [table] of ystar_table_parameters()).
struct TableGrid
{
  double alpha0_min = 0.05, alpha0_max = 0.30;
  int    n_alpha0   = 6;
  double alphaB_min = 0.30, alphaB_max = 1.04;
  int    n_alphaB   = 9;
  double alpha1_min = 0.40, alpha1_max = 0.80, alpha1_step = 0.035;
  int    n_alpha1_min = 3;
  double R          = 37.5e-3; ///< disc radius of every member [m]
  double line_load  = 1.8e5;   ///< P/B of every member (sets the Hertz strip width) [N/m]

  std::vector<double> alpha0_nodes() const;
  std::vector<double> alphaB_nodes() const;
};

/// [table]: the grid, declared once with ranges, units and docs.
ParameterSet ystar_table_parameters();
/// The grid from a parameter set of ystar_table_parameters(); throws InputError naming the key
/// when min >= max or alpha0_max leaves no ligament below alpha1_min.
TableGrid table_grid(const ParameterSet& p);

/// The largest valid alpha1 (<= grid.alpha1_max) for this alphaB under `range` (bisection on
/// its conditions); throws InputError when no alpha1 >= alpha1_min is valid.
double alpha1_upper(double alphaB, const TableGrid& grid, const ValidityRange& range);

struct TableMember
{
  int         index = 0;          ///< position in the table (alpha0-, then alphaB-, then t-major)
  int         i0 = 0, iB = 0, i1 = 0, n1 = 0; ///< grid indices; n1 = nodes on this line
  double      alpha0 = 0, alpha1 = 0, alphaB = 0, t = 0;
  std::string id;                 ///< "a0_0.0500_aB_0.3000_a1_0.4000": the member's file name
};

/// The smallest alpha1 of a chevron cut by a circular saw from the faces with alpha0 at the
/// mid-plane: the saw centre must lie outside the disc, a1^2 - a0^2 >= B^2/4
/// (meshes::ChevronGeometry::from_notch), so alpha1 >= sqrt(alphaB^2/4 + alpha0^2), and at least
/// grid.alpha1_min. A margin of 1e-3 (relative) keeps the saw centre off the face.
double alpha1_lower(double alpha0, double alphaB, const TableGrid& grid);

/// Every geometry of the grid, in table order.
std::vector<TableMember> table_members(const TableGrid& grid, const ValidityRange& range);

struct TableRow
{
  TableMember member;
  double      ymin_energy = 0, alpha_m_energy = 0; ///< the table's value (energy-averaged)
  double      ymin_mid = 0, alpha_m_mid = 0, ymin_meanK = 0, alpha_m_meanK = 0;
  bool        interior = true;    ///< the energy minimum lies inside the sampled alpha range
  std::vector<std::string> flags; ///< the member's own (front_too_short, unconverged, ...)
  double      cpu_s = 0, wall_s = 0; ///< from the member's cost file (not in the table CSV)
  std::size_t max_dofs = 0;
};

struct YstarTable
{
  TableGrid             grid;
  std::vector<TableRow> rows; ///< in table order
  ValidityRange         range; ///< the validity range the grid was built on (its alpha1 ceiling)
  std::vector<std::string> comments; ///< '#' lines of the file (source, command, parameters)
};

/// The table as CSV: '#' comment lines (`comments`), then one row per geometry with the columns
/// alpha0, alpha1, alphaB, Ymin_energy, alpha_m_energy, Ymin_mid, ..., max_dofs, flags (the
/// costs, which differ from run to run, are not in it: ystar_table_cost.csv).
std::string to_csv(const YstarTable& t);
/// Reads a table written by to_csv (the grid from its "# grid:" line); throws InputError naming
/// the file, line and field on any defect, and when the rows do not fill the grid.
/// `range` is the validity range the table was built on (its alpha1 ceiling per alphaB).
YstarTable read_ystar_table(const std::string& path, const ValidityRange& range);
YstarTable parse_ystar_table(const std::string& text, const std::string& path,
                             const ValidityRange& range);

/// The table's Y*_min at any geometry inside its range (interpolated on ln Y*).
struct TableLookup
{
  bool        inside = false;
  double      ymin   = 0;          ///< 0 when outside
  std::string reason;              ///< why outside, with the bound
  double      nearest_alpha0 = 0, nearest_alpha1 = 0, nearest_alphaB = 0; ///< nearest valid
  double      nearest_ymin   = 0;  ///< the table's value there
};
TableLookup ystar_table_value(const YstarTable& t, double alpha0, double alpha1, double alphaB);

/// ISRM form Y*_min = u exp(v alpha1) per (alpha0, alphaB) line.
struct UVLine
{
  double alpha0 = 0, alphaB = 0, u = 0, v = 0;
  int    n = 0;
  double max_error = 0, rms_error = 0; ///< relative, on this line's nodes
};
struct UVFit
{
  std::vector<UVLine> lines; ///< alpha0-major, like the table
  int                 n_alpha0 = 0, n_alphaB = 0;
  double              max_error = 0, rms_error = 0; ///< over every node of the table
};
UVFit  fit_uv(const YstarTable& t);
/// u, v interpolated linearly (bilinear in alpha0, alphaB) between lines, then u exp(v alpha1).
double uv_value(const UVFit& f, const YstarTable& t, double alpha0, double alpha1, double alphaB);

/// One smooth fit: ln Y*_min = sum c_k alpha0^i alpha1^j alphaB^l over i + j + l <= degree,
/// in the centred variables (alpha - centre)/half-width of the table's ranges.
struct SmoothFit
{
  int                              degree = 0;
  std::vector<std::array<int, 3>>  exponents;
  std::vector<double>              coefficients;
  double                           c0 = 0, h0 = 1, c1 = 0, h1 = 1, cB = 0, hB = 1;
  double                           max_error = 0, rms_error = 0; ///< relative, on the nodes
};
SmoothFit fit_smooth(const YstarTable& t, int degree);
double    smooth_value(const SmoothFit& f, double alpha0, double alpha1, double alphaB);

nlohmann::json to_json(const UVFit& f);
nlohmann::json to_json(const SmoothFit& f);
} // namespace ccnbd::compare

namespace ccnbd::compare
{
/// What ccnbd kic --ystar-table adds to a specimen set: for every specimen inside the table's
/// range the columns Ymin_table (interpolated) and Ymin_table_uv (the u exp(v alpha1) form);
/// for one outside, no value and a message naming the bound and the nearest valid geometry.
std::vector<std::string> add_table_ystar(SpecimenSet& set, const YstarTable& t, bool with_uv = true);
} // namespace ccnbd::compare
