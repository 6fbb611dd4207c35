// Private pieces of the Y* sweep (ystar.cpp): the MPI gather of an alpha-parallel curve
// (ystar_gather.cpp) and the finite virtual crack extension by mesh morphing (ystar_morph.cpp).
#pragma once

#include "ccnbd/meshes/chevron_geometry.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"

#include "ccnbd/fem/domain_integral.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"

#include <functional>
#include <vector>

namespace ccnbd::fem
{
/// Every rank's solved crack lengths on every rank, sorted by alpha (collective on
/// MPI_COMM_WORLD; doubles round-trip exactly).
std::vector<AlphaPoint> allgather_curve(const std::vector<AlphaPoint>& mine);

/// A same-topology crack extension: every vertex X of the model moves by delta q(X) d, with
/// q(X) = q_r(r) q_t(X): r = distance from the front polyline, q_r = 1 (r <= r_in), linear to 0
/// at r_out; q_t = sum_i c_i tent_i(s) where X projects inside the front polyline (the tents of
/// the domain integral on the same points, domain_integral.hpp), 0 beyond its ends and on the
/// free surfaces. dA = delta int q ds = delta sum_i c_i w_i, w_i = (L_back + L_fwd)/2; the
/// domain integral with the same q gives sum_i c_i J_i w_i (it is linear in q).
struct MorphSpec
{
  std::vector<Vec3>   front;   ///< ordered front points in the model (the domain integral's) [m]
  std::vector<double> weights; ///< c_i per front point (empty: all 1)
  Vec3              direction{1, 0, 0}; ///< crack advance direction (unit, in the crack plane)
  /// per front point: its advance per unit of q, in the crack plane: a curved front's in-plane
  /// normal, and at an end on the saw-cut edge the edge's tangent scaled to a unit normal
  /// component, so that the end slides along the edge. Between two points: their linear
  /// interpolation at the nearest point of the polyline. Empty: `direction` everywhere. With
  /// directions, dA is the area the polyline sweeps (each segment's mean advance on its normal).
  std::vector<Vec3> directions;
  Vec3              plane_normal{0, 1, 0}; ///< crack-plane normal (for the swept area)
  /// false: vertices on free surfaces keep q = 0 (the straight-front check's q); true: they move
  /// with the direction projected on the surface (a front that ends on a disc face)
  bool slide_on_free_surfaces = false;
  /// when set: the unit tangent of the saw-cut edge at a point on it; the edge's vertices off
  /// the front (where crack-face and ligament faces meet) then slide along it, so that the
  /// virtual extension changes the cracked area only behind the front
  std::function<Vec3(const Vec3&)> edge_tangent;
  Ring              ring;              ///< support of q_r
  double            delta      = 0;    ///< extension [m]
  bool              half_space = true; ///< the crack plane bounds the model (G doubled)
  /// true: central difference (U(+delta) - U(-delta)) / (2 dA), two solves; false: forward
  /// difference (U(+delta) - U(0)) / dA from the model's own solve at 0, one solve
  bool              central    = true;
  std::vector<int>  free_surface_ids{1, 2, 14};
};

struct MorphResult
{
  double      U_minus = 0, U_plus = 0; ///< strain energy of the model at -delta, +delta [J]
  double      dA      = 0;             ///< int q ds along the front times delta [m^2]
  double      G       = 0;             ///< energy release rate [J/m^2]
  std::size_t n_moved = 0;             ///< vertices with q > 0
  int         iterations = 0;          ///< CG iterations of the two solves
  bool        converged  = false;
  double      t_total    = 0; ///< wall time of the two solves [s]
};

/// The second route's virtual extension of the mesh's own front (info.fronts[0]): every node
/// along its in-plane normal, c = 1 everywhere (so that G_morph is G_avg), an end on the saw-cut
/// edge or a disc face sliding along it (end_tangent). Used by ccnbd front ystar and by the
/// compliance definition of ccnbd ystar (curved_front.cpp).
MorphSpec front_morph_spec(const meshes::MeshInfo&                 info,
                           const FrontResult&                      r,
                           const FrontOptions&                     fo,
                           double                                  delta,
                           const std::function<Vec3(const Vec3&)>& end_tangent);

/// The line a front end advances along: on a disc face z = +-B/2 the face's trace in the crack
/// plane (x), else the saw-cut edge x = notch_half_length(z) (unit tangent, central difference).
Vec3 boundary_tangent(const meshes::ChevronGeometry& g, const Vec3& p);
/// True for a point of the saw-cut edge: in the crack plane y = 0, at x = notch_half_length(z)
/// within 1e-4 R (the P2 mid-edge points of the meshed arc lie on its chords, ~1e-6 m off).
bool on_saw_cut_edge(const meshes::ChevronGeometry& g, const Vec3& X);
/// FrontOptions::edge_tangent for the saw-cut edge of g (copies g).
std::function<bool(const Vec3&, Vec3*)> saw_cut_edge_tangent(const meshes::ChevronGeometry& g);

/// Finite virtual crack extension (Parks 1974, Int. J. Fract. 10, 487: the stiffness-derivative
/// method; Hellen 1975; deLorenzi 1982, Int. J. Fract. 19, 183 shows it equals the domain
/// integral with the same q): at fixed load Pi = -U, so G = -dPi/dA = (U(+delta) -
/// U(-delta))/(2 dA) for the model, doubled for a half-space model. The model's vertices are moved,
/// solved twice and restored; its last solution is then the -delta one (solve it again for fields
/// at the unmoved geometry).
MorphResult morph_energy_release(ElasticModel&        model,
                                 const Material&      m,
                                 const Load&          load,
                                 const SolverOptions& so,
                                 const MorphSpec&     spec);
} // namespace ccnbd::fem
