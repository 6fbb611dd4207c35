// The 3D domain integral along a crack front: J(s) with a q-function per front point, and the
// interaction integral for K_I(s), after the MOOSE CrackFrontDefinition / JIntegral /
// InteractionIntegral algorithm (../shared/notes/fem-methods.md section 2; Shih, Moran & Nakamura,
// Int. J. Fract. 30 (1986) 79; Moran & Shih, Eng. Fract. Mech. 27 (1987) 615).
//
// For front point i with tangent t_i (normalised back + forward segment), crack-plane normal n
// and advance direction d_i = +-(t_i x n) (the sign that points away from the crack faces):
//   q(X) = q_r(r) q_t(s),  s = (X - P_i).t_i, r = distance of X from the tangent line,
//   q_r = 1 (r <= r_in), linear to 0 at r_out;  q_t = tent reaching 0 at the neighbouring front
//   points (one-sided at the ends); q = 0 on free-surface nodes unless P_i lies on that surface.
//   J_i = [ int (sigma_kj u_k,l d_l - W d_j) q,j dV ] / int q ds,  int q ds = (L_back + L_fwd)/2,
//   I_i = [ int (sigma_ij u^aux_i,1 + sigma^aux_ij u_i,1 - sigma^aux:eps delta_1j) q,j dV ] / ...
//   (local front frame; auxiliary field: plane-strain Williams mode I, unit K), K_I = E' I / 2,
//   and J, I doubled when the crack plane is a symmetry boundary of the model.
#pragma once

#include "ccnbd/fem/elasticity.hpp"

#include <array>
#include <functional>
#include <vector>

namespace ccnbd::fem
{
using Vec3 = std::array<double, 3>;

struct Ring
{
  double r_in = 0, r_out = 0; ///< [m]
};

struct FrontOptions
{
  std::vector<Vec3> points;                     ///< ordered front polyline inside the model [m]
  Vec3              normal{0, 1, 0};            ///< crack-plane normal
  bool              half_space = true;          ///< the crack plane bounds the model (results x2)
  std::vector<Ring> rings;                      ///< one J and K_I per ring; ring 1 is the innermost
  std::vector<int>  free_surface_ids{1, 2, 14}; ///< boundaries that may intersect the front
  double            ring_tolerance = 0.01;      ///< relative spread of the rings that is flagged
  /// When set: the unit tangent of the saw-cut edge (where the notch meets the uncut ligament
  /// in the crack plane) at a point on it, and false for a point off it. The virtual extension
  /// of every point then slides along the edge at the edge's support points, with a unit
  /// advance normal to the front (D = e/(e.n)), instead of moving them across it: the cracked
  /// area changes only behind the front, as in the morph (docs/fem-curved.md "Two routes").
  /// Empty: every support point advances along d_i (the STCA sweep's rule).
  std::function<bool(const Vec3&, Vec3*)> edge_tangent;
};

struct FrontPointResult
{
  Vec3                x{};
  Vec3                d{};                    ///< advance direction (unit, away from the crack)
  double              s      = 0;             ///< arc length from the first point [m]
  double              weight = 0;             ///< int q ds = (L_back + L_fwd)/2 [m]
  std::vector<double> J, K_I;                 ///< per ring [J/m^2], [Pa m^0.5]
  double              J_avg = 0, K_I_avg = 0; ///< mean over the rings used (all but ring 1 if >= 3)
  double              K_J         = 0;        ///< sqrt(E' J_avg)
  double              ring_spread = 0;        ///< (max - min)/|mean| of J over the rings used
  bool                end_point = false, on_free_surface = false;
  bool                rings_disagree = false, reaches_load_patch = false, reaches_kerf = false;
};

struct FrontResult
{
  std::vector<FrontPointResult> points;
  std::vector<double>
         integrated_J;           ///< per ring: sum_i J_i int q_i ds = int J ds [J/m] (x2 if half)
  double length             = 0; ///< front length in the model [m]
  double t_integrals        = 0; ///< wall time [s]
  bool   any_rings_disagree = false, any_reaches_load_patch = false, any_reaches_kerf = false;
};

/// Evaluates the domain integrals on a solved model. Throws InputError for < 2 front points or
/// bad rings (r_in < r_out, r_in >= 0).
FrontResult domain_integrals(const ElasticModel& model, const Material& m, const FrontOptions& o);

/// The polyline resampled at n points equally spaced in arc length (ends kept).
std::vector<Vec3> resample_polyline(const std::vector<Vec3>& points, int n);
/// The number of front points for element size h at the front: spacing >= 3 h, so that each
/// tent q_t spans several elements (a tent narrower than the elements is not represented by the
/// interpolated q and biases the point values; their sum stays exact). At least 2.
int front_point_count(double front_length, double h_front);

/// Rings r_out = (k + 1) c, r_in = r_out / 3 (k = 1..n) for a reference size c [m].
std::vector<Ring> default_rings(double c, int n = 4);

/// Plane-strain Williams mode-I field for K_I = 1 in the front frame (x1 ahead, x2 normal):
/// displacement u, gradient du[i][j] = du_i/dx_j, stress sigma (3x3). kappa = 3 - 4 nu.
struct WilliamsField
{
  double u[3]{}, du[3][3]{}, sigma[3][3]{};
};
WilliamsField williams_mode_I(double x1, double x2, double mu, double nu);
} // namespace ccnbd::fem
