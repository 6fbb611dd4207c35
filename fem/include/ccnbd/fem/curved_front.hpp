// Y* of a CCNBD specimen for a curved crack front (issue 7): the crack region is the notch plus
// the region behind a polyline in the ligament (meshes/ccnbd_mesh.hpp, CrackKind::polyline), and
// the domain integrals (domain_integral.hpp) give J(s), K_I(s) along it. Xu et al. (the paper,
// Sect. 4.3 and Fig. 9) argue that the real front is curved; with Eq. 1 of the paper
// (K_IC = P_max/(B sqrt(D)) Y*) the curved front's Y* gives K_IC directly:
//   energy  Y*_G   = (B sqrt(D)/P) sqrt(E' G_avg), G_avg = int J ds / L  (energy-averaged)
//   mid     Y*_mid = (B sqrt(D)/P) K_J at the front point nearest z = 0  (mid-thickness)
//   meanK   Y*_K   = (B sqrt(D)/P) length-weighted mean of K_I
// Fronts symmetric about z = 0 (within front.symmetry_tol) use the 1/8 model (their z >= 0 half,
// symmetrised); the others the 1/4 model. Same load model, parameters and rings as ystar.hpp.
#pragma once

#include "ccnbd/core/params.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/fem/domain_integral.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"
#include "ccnbd/meshes/crack_front.hpp"
#include "ccnbd/meshes/mesh_info.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ccnbd::fem
{
using meshes::Point2;

/// ystar_parameters() plus section "front": model choice and symmetry tolerance.
ParameterSet curved_front_parameters();

/// K along the front of one solved mesh: the points, int J ds and the solve statistics.
struct FrontEvaluation
{
  std::vector<FrontPointResult> points;
  double                        length = 0, int_J = 0; ///< model front length [m], [J/m]
  SolveStats                    stats;
  double                        U_model = 0, t_mesh = 0, t_total = 0;
  bool any_rings_disagree = false, any_reaches_load_patch = false, any_reaches_kerf = false;
  /// The second route (morph_delta > 0): the same mesh's vertices moved by +-delta q(X) d(X)
  /// along the front's own in-plane normal d, its ends sliding along the saw-cut edge (a finite
  /// virtual crack extension, Parks 1974; q = 1 along the whole front), G_morph = -dPi/dA
  /// with dA the swept area; G_morph_ref = G_avg of the domain integral (int J ds / L).
  double      G_morph = 0, G_morph_ref = 0, t_morph = 0;
  bool        morph_converged = true;
  std::size_t morph_moved     = 0;
};

/// Unit tangent, in the crack plane, of the boundary that a front end at the given point lies on
/// (the saw-cut edge, or a disc face past a1): the line along which the end advances.
using EndTangent = std::function<Vec3(const Vec3&)>;

/// Solves the mesh `info` (already written) under `load` and evaluates the domain integrals at
/// front_point_count(L, h) points of its front polyline, rings default_rings(ring_c, n_rings).
/// J averaged over the rings as in ystar.cpp (ring 1 left out when there are >= 3).
/// morph_delta > 0 [m] adds the second route (FrontEvaluation::G_morph): two more solves; the
/// front's ends slide along end_tangent (empty: they advance along the front's normal).
/// edge_tangent becomes FrontOptions::edge_tangent: given, the domain integral's extension also
/// slides along the saw-cut edge (as ccnbd ystar's with rings.edge_slide = 1).
FrontEvaluation evaluate_front(const meshes::MeshInfo& info,
                               const Material&         mat,
                               const Load&             load,
                               int                     degree,
                               double                  ring_c,
                               int                     n_rings,
                               double                  ring_tolerance,
                               const SolverOptions&    so,
                               int                     min_points  = 2,
                               double                  morph_delta = 0,
                               const EndTangent&       end_tangent = {},
                               const std::function<bool(const Vec3&, Vec3*)>& edge_tangent = {});

struct CurvedFrontResult
{
  std::string         name, source;
  meshes::Model       model = meshes::Model::eighth;
  bool                symmetrised = false; ///< the 1/8 model got the mean of the two halves
  bool                straight_mesh = false; ///< a straight front meshed as ccnbd ystar's STCA crack
  double              asymmetry   = 0;     ///< max |x(z) - x(-z)| of the given front [m]
  std::vector<Point2> front;               ///< clipped front over the full thickness (x, z) [m]
  double              area_ligament = 0;   ///< cracked ligament area, x > 0 side, |z| <= B/2 [m^2]
  double              alpha_equivalent = 0; ///< straight front with the same area: a/R
  double              P = 0, E_prime = 0, patch_half_width = 0;
  double              Y_energy = 0, Y_mid = 0, Y_meanK = 0;
  /// The two routes (front.morph_check): Y*_energy of the morph, scale sqrt(E' G_morph), and
  /// of the domain integral (Y_energy); morph_difference = G_morph/G_avg - 1.
  double              Y_morph = 0, Y_morph_ref = 0, morph_difference = 0, morph_tolerance = 0;
  bool                morph_checked = false;
  double              K_mean = 0;          ///< K from G_avg at load P [Pa m^0.5]
  double              K_nonuniformity = 0; ///< max |K_J/K_mean - 1| over non-end points [1]
  double              G_avg = 0, length = 0; ///< [J/m^2], model front length [m]
  FrontEvaluation     eval;
  std::vector<std::string> flags;
  double              wall_s = 0;
};

/// Problem set-up shared by every front of one specimen (load, material, mesh request base).
struct CurvedFrontSetup
{
  Specimen                 specimen;
  meshes::ChevronGeometry  geometry;
  Material                 mat;
  double                   P = 0, b_load = 0, scale = 0; ///< scale = B sqrt(D)/P
  ParameterSet             fem_params{"front"};
  ParameterSet             mesh_params{"mesh"};
  std::string              workdir;
};
CurvedFrontSetup curved_front_setup(const Specimen&     s,
                                    const ParameterSet& fem_params,
                                    const ParameterSet& mesh_params,
                                    const std::string&  workdir);

/// Y* of the front polyline (x, z) [m] over the thickness (lower to upper notch edge; or from
/// z = 0 up, taken as symmetric). Throws GeometryError (InputError) naming `source` and the
/// point for a front that leaves the ligament, before anything is meshed.
CurvedFrontResult curved_front_ystar(const CurvedFrontSetup&    setup,
                                     const std::vector<Point2>& front,
                                     const std::string&         name,
                                     const std::string&         source);

/// Cracked ligament area (x > 0 side, full thickness, notch excluded) behind a clipped front of
/// `model` (eighth: the z >= 0 half, doubled) [m^2].
double cracked_ligament_area(const meshes::ChevronGeometry& g,
                             meshes::Model                  model,
                             const meshes::ClippedFront&    f);
/// The point on the saw-cut edge on the ray from `from` (in the ligament) through `through`.
Point2 extend_to_notch_edge(const meshes::ChevronGeometry& g, const Point2& from, const Point2& through);
/// a with ligament_area(a) = A (bisection over (a0, a1); past a1, a1 + (A - A(a1))/B).
double straight_length_for_area(const meshes::ChevronGeometry& g, double A);

/// The polyline without the interior nodes that lie within tol [m] of the chord of their
/// neighbours (collinear nodes do not change the crack; the ends are kept).
std::vector<Point2> drop_collinear_nodes(const std::vector<Point2>& front, double tol);
/// True when `front` (clipped for `model`, collinear nodes dropped) is the straight front
/// x = a of the STCA (meshes::straight_front, a0 < a < a1) within tol [m]; *a gets a.
bool straight_front_length(const meshes::ChevronGeometry& g,
                           meshes::Model                  model,
                           const std::vector<Point2>&     front,
                           double                         tol,
                           double*                        a);

nlohmann::json to_json(const CurvedFrontResult& r);
/// front_K.csv rows of several fronts: units in the column names.
std::string front_K_csv(const std::vector<CurvedFrontResult>& r, double scale);
} // namespace ccnbd::fem
