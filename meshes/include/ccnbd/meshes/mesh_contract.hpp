// The contract between meshes/ (which writes gmsh meshes) and fem/ (which reads them).
//
// Every mesh that meshes/ writes is a gmsh MSH 4.1 file of tetrahedra (linear geometry; fem/
// chooses the element order) in the coordinates of docs/geometry.md (disc axis z, crack plane
// y = 0, load along x, platens at x = +-R), SI units (m), with these physical groups:
//   3D  tag 1                      the material (deal.II material_id 1)
//   2D  tags of SurfaceTag         boundary faces (deal.II boundary_id = tag)
//   1D  tag FrontCurveTag          the crack front curve(s) (deal.II ignores 1D groups)
// and beside it a JSON sidecar `<name>.json` (MeshInfo below) with the front polyline(s).
// Read it in deal.II with GridIn<3>::read_msh(std::istream&) (the stream reader; the gmsh-API
// overload aborts on meshes with duplicated crack nodes).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace ccnbd::meshes
{
enum SurfaceTag : int
{
  outer_surface = 1,  ///< rim and faces, traction-free
  load_patch    = 2,  ///< rim strip under a platen, centred on the load line (x = +-R, y = 0)
  support_patch = 3, ///< flat face under a support roller (SCB): u_x = 0
  crack_face    = 10, ///< traction-free crack lips: notch plus cracked ligament
  ligament      = 11, ///< uncracked part of the crack plane y = 0 in reduced models: u_y = 0
  symmetry_z    = 12, ///< mid-thickness plane z = 0 in 1/8 models: u_z = 0
  symmetry_x    = 13, ///< plane x = 0 through the centre, normal to the load, in 1/8 and 1/4
                      ///< models: u_x = 0
  kerf_wall = 14,     ///< saw-cut walls of a notch of finite width, traction-free
};
constexpr int material_tag    = 1;
constexpr int front_curve_tag = 20;
/// 1D: where the cracked region meets the saw-cut edge beside the uncut ligament (the arcs from
/// the front ends to the disc faces); added by meshes/ (ignored by deal.II).
constexpr int notch_edge_curve_tag = 21;

enum class Model
{
  full,    ///< whole disc, crack as an internal surface with duplicated nodes
  half,    ///< y >= 0 (crack plane as boundary)
  quarter, ///< y >= 0, x >= 0: for fronts not symmetric about mid-thickness
  eighth   ///< y >= 0, x >= 0, z >= 0: the default for symmetric fronts
};

using Point = std::array<double, 3>;

/// Written next to every mesh as JSON; read back by fem/.
struct MeshInfo
{
  std::string msh_path;
  Model       model = Model::eighth;
  double      R = 0, B = 0, a0 = 0, a1 = 0, Rs = 0, zc = 0;
  double      load_half_width = 0;        ///< half-width of the load patch on the rim [m]
  double      crack_length    = 0;        ///< a of a straight front (0 for the notch alone) [m]
  std::vector<std::vector<Point>> fronts; ///< ordered front polylines inside the model [m]
  double                          h_front = 0, h_global = 0; ///< target element sizes [m]
  std::size_t                     n_tets = 0, n_nodes = 0;

  // Added by meshes/ (additive): what the sidecar also records.
  std::string crack_kind;             ///< "notch", "straight" or "polyline"
  double      kerf_width         = 0; ///< full width of the saw slot, 0: zero-thickness notch [m]
  double      refine_radius      = 0; ///< size h_front within this distance of the front [m]
  double      grading_distance   = 0; ///< size grows to h_global at this distance [m]
  double      crack_area         = 0; ///< area of the crack_face triangles, one lip [m^2]
  double      crack_area_exact   = 0; ///< area of the cracked region (lines and arcs) [m^2]
  double      front_length       = 0; ///< length of the front_curve_tag segments [m]
  double      front_length_exact = 0; ///< length of the front polyline(s) [m]
  std::size_t n_crack_triangles  = 0; ///< triangles of crack_face (one lip)
  std::size_t n_front_segments   = 0; ///< line elements on the front
  double      quality_min = 0, quality_max = 0; ///< tet mean-ratio quality, 1 = regular
  double      generation_time_s = 0;            ///< wall time of geometry, meshing and writing [s]
};
} // namespace ccnbd::meshes
