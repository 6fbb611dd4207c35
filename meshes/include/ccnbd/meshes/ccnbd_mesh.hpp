// gmsh (OpenCASCADE) tetrahedral meshes of the CCNBD disc: full, half, quarter and 1/8 models;
// the notch alone, a straight-through crack (STCA) at crack length a, or a curved front given as
// a polyline; zero-thickness notch or a saw slot of finite width. Physical tags and the sidecar
// follow mesh_contract.hpp; docs/meshes.md shows the models and the size fields.
#pragma once

#include "ccnbd/core/params.hpp"
#include "ccnbd/meshes/chevron_geometry.hpp"
#include "ccnbd/meshes/crack_front.hpp"
#include "ccnbd/meshes/mesh_contract.hpp"

#include <string>
#include <vector>

namespace ccnbd::meshes
{
enum class CrackKind
{
  notch,    ///< the chevron notch alone (front = the saw-cut edge)
  straight, ///< STCA: notch plus the ligament strip up to x = crack_length
  polyline  ///< notch plus the region behind `front`
};

struct CcnbdMeshRequest
{
  ChevronGeometry     geometry;
  Model               model        = Model::eighth;
  CrackKind           crack        = CrackKind::straight;
  double              crack_length = 0;           ///< a for CrackKind::straight, a0 < a < a1 [m]
  std::vector<Point2> front;                      ///< (x, z) for CrackKind::polyline [m]
  std::string         front_source     = "front"; ///< names the polyline in messages (a file)
  double              load_half_width  = 0;       ///< load patch: rim strip |y| <= this [m]
  double              h_front          = 0;       ///< element size at the front [m]
  double              h_global         = 0;       ///< far-field element size [m]
  double              refine_radius    = 0;       ///< size h_front up to this distance [m]
  double              grading_distance = 0;       ///< size h_global from this distance on [m]
  double              kerf_width       = 0;       ///< full slot width; 0 = zero-thickness notch [m]
  /// element size at the ends of the front (where it meets a saw-cut edge or a disc face, not
  /// the symmetry plane z = 0) up to front_end_radius from them; 0 = off [m]
  double              h_front_end      = 0;
  double              front_end_radius = 1e-3;    ///< [m], used when h_front_end > 0
  std::string         algorithm_3d     = "delaunay"; ///< "delaunay" (reproducible) or "hxt"
  std::string         msh_path;                      ///< output; the sidecar goes to <stem>.json
  std::string         command_line;                  ///< recorded in the sidecar's provenance
};

/// The mesh parameters, declared once (default, range, unit, doc): section "mesh".
ParameterSet ccnbd_mesh_parameters();

/// A request from the parameters (model, sizes, kerf, load patch) for geometry `g`; the crack
/// (kind, crack length, front) and the output path are set by the caller.
CcnbdMeshRequest mesh_request(const ParameterSet& p, const ChevronGeometry& g);

/// Checks the request (GeometryError/InputError naming the field, value and valid range, before
/// anything is written), builds the geometry, meshes it and writes `msh_path` (MSH 4.1, through
/// a temporary file and a rename) and its JSON sidecar. Returns what the sidecar holds.
/// Holds the process-wide gmsh lock while it runs.
MeshInfo generate_ccnbd_mesh(const CcnbdMeshRequest& request);

/// The checks of generate_ccnbd_mesh alone: the clipped front and the cracked outline.
struct CheckedCrack
{
  ClippedFront              front; ///< empty points for the notch alone
  std::vector<OutlinePiece> outline;
};
CheckedCrack check_request(const CcnbdMeshRequest& request);
} // namespace ccnbd::meshes
