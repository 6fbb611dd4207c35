// The CCNBD meshes with gmsh (OpenCASCADE kernel). The construction, in the coordinates of
// docs/geometry.md:
//  1. the model volume: a cylinder sector (1/8: x, y, z >= 0; 1/4: x, y >= 0; half: y >= 0;
//     full: the disc), minus the saw slots when the kerf has a width;
//  2. the cracked region of the crack plane y = 0 (crack_front.hpp: notch plus the region behind
//     the front) as one plane surface bounded by lines and saw arcs, and the load patches as
//     cylindrical rim strips |y| <= w at x = +-R (an arc of the rim extruded along z);
//  3. one OCC fragment of the volume with these surfaces: in reduced models they split the
//     boundary faces (crack face / ligament, load patch / rim), in the full model the crack
//     becomes an internal surface; pieces outside the material (inside a slot) are removed;
//  4. every boundary surface is tagged by what it came from (fragment map) or by the plane or
//     cylinder it lies on; the front curves by the outline piece they lie on;
//  5. Distance + Threshold size field from the front (gmsh 4.8 option names), 3D Delaunay;
//  6. full model: Plugin(Crack) duplicates the crack nodes (open where the crack meets the
//     outer surface, sealed along the front);
//  7. MSH 4.1 through a temporary file and a rename, and the JSON sidecar.
// Recipe verified in /work/shared/notes/fem-methods.md section 4.
// std::array<double, 2> points are written {x, z} (brace elision): intended.
#pragma GCC diagnostic ignored "-Wmissing-braces"
#include "ccnbd/meshes/ccnbd_mesh.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/meshes/gmsh_session.hpp"
#include "ccnbd/meshes/mesh_info.hpp"
#include "mesh_statistics.hpp"

#include <gmsh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

namespace ccnbd::meshes
{
namespace occ = gmsh::model::occ;
using gmsh::vectorpair;

namespace
{
std::string mm(double v)
{
  std::ostringstream os;
  os.precision(6);
  os << v * 1e3 << " mm";
  return os.str();
}

void require(bool ok, const std::string& field, double v, const std::string& range)
{
  if (!ok)
    throw InputError("mesh: " + field + " = " + mm(v) + " is out of range (valid range " + range +
                     ")");
}

struct Box
{
  double x0, y0, z0, x1, y1, z1;
};
Box bbox(int dim, int tag)
{
  Box b{};
  gmsh::model::getBoundingBox(dim, tag, b.x0, b.y0, b.z0, b.x1, b.y1, b.z1);
  return b;
}

/// A point on entity (dim, tag): the image of the centre of its parameter range (for a trimmed
/// surface it may lie outside the trimmed face, but always on the underlying plane/cylinder).
std::array<double, 3> sample(int dim, int tag)
{
  std::vector<double> lo, hi, xyz;
  gmsh::model::getParametrizationBounds(dim, tag, lo, hi);
  std::vector<double> uv(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i)
    uv[i] = 0.5 * (lo[i] + hi[i]);
  gmsh::model::getValue(dim, tag, uv, xyz);
  return {xyz[0], xyz[1], xyz[2]};
}

/// Distance from (x, z) to an outline piece.
double distance_to(const OutlinePiece& p, const Point2& q, double Rs)
{
  if (p.kind == OutlinePiece::Kind::line)
  {
    const double dx = p.to[0] - p.from[0], dz = p.to[1] - p.from[1];
    const double L2 = dx * dx + dz * dz;
    double       t  = L2 > 0 ? ((q[0] - p.from[0]) * dx + (q[1] - p.from[1]) * dz) / L2 : 0;
    t               = std::clamp(t, 0.0, 1.0);
    return std::hypot(q[0] - p.from[0] - t * dx, q[1] - p.from[1] - t * dz);
  }
  const auto   ang = [&](const Point2& r) { return std::atan2(r[1] - p.arc_centre_z, r[0]); };
  const double a = ang(p.from), b = ang(p.to), t = ang(q);
  const double radial = std::abs(std::hypot(q[0], q[1] - p.arc_centre_z) - Rs);
  if (t >= std::min(a, b) - 1e-9 && t <= std::max(a, b) + 1e-9)
    return radial;
  return std::min(std::hypot(q[0] - p.from[0], q[1] - p.from[1]),
                  std::hypot(q[0] - p.to[0], q[1] - p.to[1]));
}

/// The front polylines (x, 0, z) of the outline: runs of consecutive front pieces, arcs sampled.
std::vector<std::vector<Point>> front_polylines(const std::vector<OutlinePiece>& outline, double Rs)
{
  std::vector<std::vector<Point>> runs;
  bool                            in_run = false;
  for (const auto& p : outline)
  {
    if (p.role != OutlinePiece::Role::front)
    {
      in_run = false;
      continue;
    }
    if (!in_run)
      runs.push_back({{p.from[0], 0.0, p.from[1]}});
    in_run = true;
    if (p.kind == OutlinePiece::Kind::arc)
    {
      const double a = std::atan2(p.from[1] - p.arc_centre_z, p.from[0]);
      const double b = std::atan2(p.to[1] - p.arc_centre_z, p.to[0]);
      for (int k = 1; k < 16; ++k)
      {
        const double t = a + (b - a) * k / 16.0;
        runs.back().push_back({Rs * std::cos(t), 0.0, p.arc_centre_z + Rs * std::sin(t)});
      }
    }
    runs.back().push_back({p.to[0], 0.0, p.to[1]});
  }
  return runs;
}
} // namespace

ParameterSet ccnbd_mesh_parameters()
{
  ParameterSet p("CCNBD mesh (meshes/, gmsh 4.8, OpenCASCADE)");
  p.declare_text("mesh.model",
                 "eighth",
                 {"eighth", "quarter", "half", "full"},
                 "reduced model: eighth (x, y, z >= 0; symmetric fronts), quarter (x, y >= 0), "
                 "half (y >= 0) or full disc (crack with duplicated nodes)");
  p.declare_real("mesh.h_front",
                 0.25e-3,
                 Range::positive(),
                 "m",
                 "target tetrahedron size at the crack front");
  p.declare_real("mesh.h_global", 5e-3, Range::positive(), "m", "far-field element size");
  p.declare_real("mesh.refine_layers",
                 8,
                 Range::closed(0, 100),
                 "1",
                 "size h_front up to refine_layers * h_front from the front (domain-integral "
                 "rings)");
  p.declare_real("mesh.grading_over_R",
                 0.5,
                 Range{0, 2, false, true},
                 "1",
                 "the size reaches h_global at grading_over_R * R from the front");
  p.declare_real("mesh.load_half_width",
                 2e-3,
                 Range::positive(),
                 "m",
                 "half-width of the load patch on the rim, |y| <= w at x = +-R (fem/ computes it "
                 "from Hertz contact)");
  p.declare_real("mesh.kerf_width",
                 0,
                 Range{0, 1e308, true, true},
                 "m",
                 "full width of the saw slot; 0 = zero-thickness notch (part of the crack face)");
  p.declare_real("mesh.h_front_end",
                 0,
                 Range{0, 1e308, true, true},
                 "m",
                 "element size at the ends of the front, where it meets the saw-cut edge or a disc "
                 "face (the corner whose mesh moves J there by +-5 %), up to mesh.front_end_radius "
                 "from them; 0 = off (the STCA default), else (0, h_front]");
  p.declare_real("mesh.front_end_radius",
                 1e-3,
                 Range::positive(),
                 "m",
                 "radius of the h_front_end region around each front end (0, R/4]");
  p.declare_text("mesh.algorithm_3d",
                 "delaunay",
                 {"delaunay", "hxt"},
                 "gmsh 3D mesher (Mesh.Algorithm3D 1 or 10), on one thread: delaunay gives the "
                 "same mesh on every run; hxt is 3-15x faster with better worst elements but "
                 "its mesh changes from run to run (docs/meshes.md)");
  return p;
}

CcnbdMeshRequest mesh_request(const ParameterSet& p, const ChevronGeometry& g)
{
  CcnbdMeshRequest r;
  r.geometry         = g;
  r.model            = model_from_string(p.text("mesh.model"));
  r.h_front          = p.real("mesh.h_front");
  r.h_global         = p.real("mesh.h_global");
  r.refine_radius    = p.real("mesh.refine_layers") * r.h_front;
  r.grading_distance = p.real("mesh.grading_over_R") * g.R;
  r.load_half_width  = p.real("mesh.load_half_width");
  r.kerf_width       = p.real("mesh.kerf_width");
  r.h_front_end      = p.real("mesh.h_front_end");
  r.front_end_radius = p.real("mesh.front_end_radius");
  r.algorithm_3d     = p.text("mesh.algorithm_3d");
  return r;
}

CheckedCrack check_request(const CcnbdMeshRequest& r)
{
  const auto& g = r.geometry;
  if (!(g.R > 0) || !(g.B > 0) || !(g.a0 > 0) || !(g.a1 > g.a0) || !(g.Rs > 0))
    throw GeometryError("mesh: the chevron geometry is not set (R = " + mm(g.R) +
                        ", B = " + mm(g.B) + ", a0 = " + mm(g.a0) + ", a1 = " + mm(g.a1) +
                        "); build it with ChevronGeometry::from_notch");
  if (r.msh_path.size() < 5 || r.msh_path.substr(r.msh_path.size() - 4) != ".msh")
    throw InputError("mesh: output path '" + r.msh_path + "' must end in .msh");
  require(r.h_front > 0 && r.h_front <= 0.25 * g.B,
          "h_front",
          r.h_front,
          "(0, B/4 = " + mm(0.25 * g.B) + "]");
  require(r.h_global >= r.h_front && r.h_global <= g.R,
          "h_global",
          r.h_global,
          "[h_front = " + mm(r.h_front) + ", R = " + mm(g.R) + "]");
  require(r.refine_radius >= 0 && r.refine_radius < 0.5 * g.R,
          "refine_radius",
          r.refine_radius,
          "[0, R/2 = " + mm(0.5 * g.R) + ")");
  require(r.grading_distance > r.refine_radius && r.grading_distance <= 2 * g.R,
          "grading_distance",
          r.grading_distance,
          "(refine_radius = " + mm(r.refine_radius) + ", 2R = " + mm(2 * g.R) + "]");
  require(r.load_half_width > 0 && r.load_half_width <= 0.5 * g.R,
          "load_half_width",
          r.load_half_width,
          "(0, R/2 = " + mm(0.5 * g.R) + "]");
  if (!(r.kerf_width >= 0) || !(r.kerf_width < g.a0))
    throw GeometryError("mesh: kerf_width = " + mm(r.kerf_width) +
                        " is out of range: the slot must be narrower than the notch is long at "
                        "mid-thickness (valid range [0, a0 = " +
                        mm(g.a0) + "))");
  require(r.h_front_end == 0 || (r.h_front_end > 0 && r.h_front_end <= r.h_front),
          "h_front_end",
          r.h_front_end,
          "0 (off) or (0, h_front = " + mm(r.h_front) + "]");
  if (r.h_front_end > 0)
    require(r.front_end_radius > 0 && r.front_end_radius <= 0.25 * g.R,
            "front_end_radius",
            r.front_end_radius,
            "(0, R/4 = " + mm(0.25 * g.R) + "]");
  if (r.algorithm_3d != "delaunay" && r.algorithm_3d != "hxt")
    throw InputError("mesh: algorithm_3d = '" + r.algorithm_3d +
                     "' is not one of the valid choices (delaunay, hxt)");
  CheckedCrack c;
  if (r.crack == CrackKind::straight)
    c.front = straight_front(g, r.model, r.crack_length);
  else if (r.crack == CrackKind::polyline)
    c.front = clip_front(g, r.model, r.front, 1e-4 * g.R, r.front_source);
  c.outline = cracked_outline(g, r.model, r.crack == CrackKind::notch ? nullptr : &c.front);
  return c;
}

namespace
{
/// What the steps of one mesh share: the request, its checked front and outline, and the derived
/// sizes of the model (half-thickness h, kerf width w, tolerance).
struct MeshJob
{
  const CcnbdMeshRequest& r;
  const ChevronGeometry&  g;
  const std::vector<OutlinePiece>& outline;
  double                  h = 0, w = 0, tol = 0;
  bool                    eighth = false, full = false, sym_x = false, has_crack_surface = false;
};

/// The boundary of the fragmented volume: the surfaces of each physical tag, the kerf walls on
/// the saw cylinders, and the curves of the crack front and of the notch edge.
struct Boundaries
{
  std::map<int, std::vector<int>> groups;   ///< physical tag -> surfaces
  std::vector<int>                saw_rims; ///< kerf walls on the saw cylinders
  std::vector<int>                front_curves, notch_curves;
  bool                            rim_front = false; ///< the front is the saw rim (no crack)
};

// The sidecar's description of the request (mesh_info.hpp), before gmsh runs: the exact front
// length and crack area of the outline, the slot's part of the notch left out.
MeshInfo describe(const CcnbdMeshRequest& r, const std::vector<OutlinePiece>& outline)
{
  const auto& g = r.geometry;
  const double w = r.kerf_width;
  MeshInfo info;
  info.msh_path = r.msh_path, info.model = r.model;
  info.R = g.R, info.B = g.B, info.a0 = g.a0, info.a1 = g.a1, info.Rs = g.Rs, info.zc = g.zc;
  info.load_half_width = r.load_half_width;
  info.crack_length    = r.crack == CrackKind::straight ? r.crack_length : 0.0;
  info.crack_kind      = r.crack == CrackKind::notch      ? "notch"
                         : r.crack == CrackKind::straight ? "straight"
                                                          : "polyline";
  info.kerf_width = w, info.h_front = r.h_front, info.h_global = r.h_global;
  info.refine_radius = r.refine_radius, info.grading_distance = r.grading_distance;
  info.fronts             = front_polylines(outline, g.Rs);
  info.front_length_exact = outline_length(outline, OutlinePiece::Role::front, g.Rs);
  info.crack_area_exact   = outline_area(outline, g.Rs);
  if (w > 0) // the notch is a slot: only the part of the cracked region outside it is crack face
  {
    auto notch_only = cracked_outline(g, r.model, nullptr);
    info.crack_area_exact -= outline_area(notch_only, g.Rs);
  }

  return info;
}

// Step 1: the model volume, a cylinder (half, quarter or eighth of it), with the saw slot cut
// out when the kerf has a width. Returns the volume's tag.
int model_volume(const MeshJob& m)
{
  const auto& g = m.g;
  const double h = m.h, w = m.w;
  const bool   eighth = m.eighth, full = m.full, sym_x = m.sym_x;
  const double            z_lo = eighth ? 0.0 : -h, t = h - z_lo;
  int                     vol = full ? occ::addCylinder(0, 0, z_lo, 0, 0, t, g.R)
                                     : occ::addCylinder(0, 0, z_lo, 0, 0, t, g.R, -1, sym_x ? M_PI / 2 : M_PI);
  vectorpair              ov;
  std::vector<vectorpair> ovv;
  if (w > 0)
  {
    vectorpair saws;
    for (const double c : eighth ? std::vector<double>{g.zc} : std::vector<double>{g.zc, -g.zc})
      saws.push_back({3, occ::addCylinder(0, -0.5 * w, c, 0, w, 0, g.Rs)});
    occ::cut({{3, vol}}, saws, ov, ovv);
    if (ov.size() != 1)
      throw std::runtime_error("the saw cut left " + std::to_string(ov.size()) + " volumes");
    vol = ov[0].second;
  }
  return vol;
}

// Steps 2 and 3: the cracked region (a plane surface bounded by the outline) and the load
// patches (rim strips under the platens), fragmented with the volume; surfaces that bound no
// volume are removed. Returns the surfaces from the crack and from the patches.
std::pair<std::set<int>, std::set<int>> fragment_crack_and_patches(const MeshJob& m, int vol)
{
  const auto& r = m.r;
  const auto& g = m.g;
  const auto& outline = m.outline;
  const double h = m.h;
  const bool   eighth = m.eighth, full = m.full, has_crack_surface = m.has_crack_surface;
  const double z_lo = eighth ? 0.0 : -h, t = h - z_lo;
  vectorpair              ov;
  std::vector<vectorpair> ovv;
  vectorpair tools;
  if (has_crack_surface)
  {
    std::vector<int> pts, curves;
    for (const auto& p : outline)
      pts.push_back(occ::addPoint(p.from[0], 0, p.from[1]));
    for (std::size_t i = 0; i < outline.size(); ++i)
    {
      const int a = pts[i], b = pts[(i + 1) % pts.size()];
      if (outline[i].kind == OutlinePiece::Kind::line)
        curves.push_back(occ::addLine(a, b));
      else
      {
        const int c = occ::addPoint(0, 0, outline[i].arc_centre_z);
        curves.push_back(occ::addCircleArc(a, c, b));
        occ::remove({{0, c}});
      }
    }
    tools.push_back({2, occ::addPlaneSurface({occ::addCurveLoop(curves)})});
  }
  const double                           th = std::asin(r.load_half_width / g.R);
  std::vector<std::pair<double, double>> spans{{0, th}};
  if (r.model == Model::half)
    spans.push_back({M_PI - th, M_PI});
  if (full)
    spans = {{-th, th}, {M_PI - th, M_PI + th}};
  for (const auto& [a1, a2] : spans)
  {
    vectorpair ex;
    occ::extrude({{1, occ::addCircle(0, 0, z_lo, g.R, -1, a1, a2)}}, 0, 0, t, ex);
    for (const auto& d : ex)
      if (d.first == 2)
        tools.push_back(d);
  }
  occ::fragment({{3, vol}}, tools, ov, ovv);
  occ::synchronize();
  std::set<int> from_crack, from_patch;
  for (std::size_t i = 0; i < tools.size(); ++i)
    for (const auto& d : ovv.at(i + 1))
      if (d.first == 2)
        (has_crack_surface && i == 0 ? from_crack : from_patch).insert(d.second);
  vectorpair surfaces, dangling;
  gmsh::model::getEntities(surfaces, 2);
  for (const auto& [d, s] : surfaces)
  {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(2, s, up, down);
    if (up.empty())
      dangling.push_back({2, s});
  }
  if (!dangling.empty())
  {
    occ::remove(dangling, true);
    occ::synchronize();
  }
  return {from_crack, from_patch};
}

// Step 4: the physical tags (mesh_contract.hpp): every surface by where it lies, the front and
// notch-edge curves in the crack plane, and the material volume.
Boundaries tag_boundaries(const MeshJob& m, const std::set<int>& from_crack,
                          const std::set<int>& from_patch)
{
  const auto&  g = m.g;
  const auto&  outline = m.outline;
  const double h = m.h, w = m.w, tol = m.tol;
  const bool   eighth = m.eighth, full = m.full, sym_x = m.sym_x,
               has_crack_surface = m.has_crack_surface;
  Boundaries   bd;
  auto&        groups = bd.groups;
  auto&        saw_rims = bd.saw_rims;
  auto&        front_curves = bd.front_curves;
  auto&        notch_curves = bd.notch_curves;
  vectorpair   surfaces;
  gmsh::model::getEntities(surfaces, 2);
  const auto flat = [&](const Box& b, int axis, double v)
  {
    const double lo = axis == 0 ? b.x0 : axis == 1 ? b.y0 : b.z0;
    const double hi = axis == 0 ? b.x1 : axis == 1 ? b.y1 : b.z1;
    return hi - lo < tol && std::abs(0.5 * (lo + hi) - v) < tol;
  };
  for (const auto& [d, s] : surfaces)
  {
    const Box  b = bbox(2, s);
    const auto p = sample(2, s);
    int        tag;
    if (from_crack.count(s))
      tag = crack_face;
    else if (from_patch.count(s))
      tag = load_patch;
    else if (flat(b, 1, 0.0))
      tag = ligament;
    else if (w > 0 && (flat(b, 1, 0.5 * w) || flat(b, 1, -0.5 * w)))
      tag = kerf_wall;
    else if (sym_x && flat(b, 0, 0.0))
      tag = symmetry_x;
    else if (eighth && flat(b, 2, 0.0))
      tag = symmetry_z;
    else if (flat(b, 2, h) || flat(b, 2, -h) || std::abs(std::hypot(p[0], p[1]) - g.R) < tol)
      tag = outer_surface;
    else if (w > 0 && (std::abs(std::hypot(p[0], p[2] - g.zc) - g.Rs) < tol ||
                       std::abs(std::hypot(p[0], p[2] + g.zc) - g.Rs) < tol))
      tag = kerf_wall, saw_rims.push_back(s);
    else
      throw std::logic_error("surface " + std::to_string(s) + " (" + std::to_string(p[0]) + ", " +
                             std::to_string(p[1]) + ", " + std::to_string(p[2]) +
                             ") m is on no known boundary");
    groups[tag].push_back(s);
  }
  vectorpair       curves;
  gmsh::model::getEntities(curves, 1);
  for (const auto& [d, c] : curves)
  {
    if (!flat(bbox(1, c), 1, 0.0))
      continue;
    const auto p = sample(1, c);
    for (const auto& piece : outline)
      if (piece.role != OutlinePiece::Role::boundary &&
          distance_to(piece, {p[0], p[2]}, g.Rs) < tol)
      {
        (piece.role == OutlinePiece::Role::front ? front_curves : notch_curves).push_back(c);
        break;
      }
  }
  // the full model with a slot and no crack has no crack plane: the front is the saw rim
  bd.rim_front = front_curves.empty() && full && w > 0 && !has_crack_surface;
  if (front_curves.empty() && !bd.rim_front)
    throw std::logic_error("no front curve found in the crack plane");

  vectorpair vols;
  gmsh::model::getEntities(vols, 3);
  std::vector<int> vol_tags;
  for (const auto& v : vols)
    vol_tags.push_back(v.second);
  gmsh::model::addPhysicalGroup(3, vol_tags, material_tag);
  for (const auto& [tag, list] : groups)
    gmsh::model::addPhysicalGroup(2, list, tag);
  if (!front_curves.empty())
    gmsh::model::addPhysicalGroup(1, front_curves, front_curve_tag);
  if (!notch_curves.empty())
    gmsh::model::addPhysicalGroup(1, notch_curves, notch_edge_curve_tag);

  return bd;
}

// Step 5: the size field (h_front within refine_radius of the front, graded to h_global; an
// optional h_front_end about the front's ends) and the tetrahedral mesh.
void size_fields_and_mesh(const MeshJob& m, const Boundaries& bd, const MeshInfo& info)
{
  const auto&  r = m.r;
  const auto&  g = m.g;
  const double tol = m.tol;
  const bool   eighth = m.eighth, rim_front = bd.rim_front;
  const auto&  front_curves = bd.front_curves;
  const auto&  saw_rims = bd.saw_rims;
  namespace field = gmsh::model::mesh::field;
  std::vector<double> fc(front_curves.begin(), front_curves.end());
  field::add("Distance", 1);
  if (rim_front)
  {
    std::vector<double> rims(saw_rims.begin(), saw_rims.end());
    field::setNumbers(1, "SurfacesList", rims);
    field::setNumber(1, "NumPointsPerCurve", 4 * g.B / r.h_front);
  }
  else
  {
    field::setNumbers(1, "CurvesList", fc);
    field::setNumber(1,
                     "NumPointsPerCurve",
                     std::max(20.0, 4 * info.front_length_exact / r.h_front / fc.size()));
  }
  // Size `size` within `radius` of the distance field `in`, graded to h_global at
  // grading_distance: the front field (2) and the front-end field (4).
  auto threshold = [&](int id, int in, double size, double radius)
  {
    field::add("Threshold", id);
    field::setNumber(id, "InField", in);
    field::setNumber(id, "SizeMin", size);
    field::setNumber(id, "SizeMax", r.h_global);
    field::setNumber(id, "DistMin", radius);
    field::setNumber(id, "DistMax", r.grading_distance);
  };
  threshold(2, 1, r.h_front, r.refine_radius);
  // optional: size h_front_end around the ends of the front (a Threshold on the distance to
  // the end points, combined with the front field by Min); the ends are the points bounding
  // one front curve only, except those on the symmetry plane z = 0 of the 1/8 model
  std::vector<double> ends;
  if (r.h_front_end > 0 && !rim_front)
  {
    std::map<int, int> bounding;
    for (int c : front_curves)
    {
      vectorpair pts;
      gmsh::model::getBoundary({{1, c}}, pts, false, false, false);
      for (const auto& [d, t] : pts)
        ++bounding[std::abs(t)];
    }
    for (const auto& [t, n] : bounding)
      if (n == 1 && !(eighth && std::abs(bbox(0, t).z0) < tol))
        ends.push_back(t);
  }
  if (!ends.empty())
  {
    field::add("Distance", 3);
    field::setNumbers(3, "PointsList", ends);
    threshold(4, 3, r.h_front_end, r.front_end_radius);
    field::add("Min", 5);
    field::setNumbers(5, "FieldsList", {2, 4});
    field::setAsBackgroundMesh(5);
    log::info("mesh: size " + mm(r.h_front_end) + " within " + mm(r.front_end_radius) + " of " +
              std::to_string(ends.size()) + " front end(s)");
  }
  else
    field::setAsBackgroundMesh(2);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", r.h_global);
  gmsh::option::setNumber("Mesh.Algorithm", 6);
  gmsh::option::setNumber("Mesh.Algorithm3D", r.algorithm_3d == "hxt" ? 10 : 1);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::option::setNumber("Mesh.Optimize", 1);
  gmsh::model::mesh::generate(3);

}

// Step 6, full model: the crack opened by duplicating its nodes (gmsh Plugin(Crack)), its open
// boundary the crack curves that touch other surfaces.
void open_crack(const std::vector<int>& crack_surfaces)
{
  {
    std::set<int>    crack_set(crack_surfaces.begin(), crack_surfaces.end());
    std::vector<int> open_curves;
    vectorpair       bnd;
    std::vector<std::pair<int, int>> crack_dimtags;
    for (int s : crack_set)
      crack_dimtags.push_back({2, s});
    gmsh::model::getBoundary(crack_dimtags, bnd, false, false, false);
    std::set<int> seen;
    for (const auto& [d, c] : bnd)
    {
      if (!seen.insert(std::abs(c)).second)
        continue;
      std::vector<int> up, down;
      gmsh::model::getAdjacencies(1, std::abs(c), up, down);
      for (int s : up)
        if (!crack_set.count(s))
        {
          open_curves.push_back(std::abs(c));
          break;
        }
    }
    const int open_group = 99;
    gmsh::model::addPhysicalGroup(1, open_curves, open_group);
    gmsh::plugin::setNumber("Crack", "Dimension", 2);
    gmsh::plugin::setNumber("Crack", "PhysicalGroup", crack_face);
    gmsh::plugin::setNumber("Crack", "OpenBoundaryPhysicalGroup", open_group);
    gmsh::plugin::run("Crack");
    gmsh::model::removePhysicalGroups({{1, open_group}});
  }
}
} // namespace

// A CCNBD mesh (ccnbd_mesh.hpp): the request checked, then the gmsh steps 1-7 of the OCC model in
// the order they happen, the MSH file written atomically, and its JSON sidecar.
MeshInfo generate_ccnbd_mesh(const CcnbdMeshRequest& r)
{
  const auto t0      = std::chrono::steady_clock::now();
  const auto checked = check_request(r);
  const auto& g      = r.geometry;
  MeshJob    m{r, g, checked.outline};
  m.h                 = 0.5 * g.B;
  m.w                 = r.kerf_width;
  m.tol               = 1e-4 * g.R;
  m.eighth            = r.model == Model::eighth;
  m.full              = r.model == Model::full;
  m.sym_x             = m.eighth || r.model == Model::quarter;
  m.has_crack_surface = !(m.w > 0 && r.crack == CrackKind::notch);
  MeshInfo info       = describe(r, checked.outline);

  GmshModel   session("ccnbd");
  std::string tmp_path;
  try
  {
    const int  vol           = model_volume(m);
    const auto [crack, patch] = fragment_crack_and_patches(m, vol);
    Boundaries bd            = tag_boundaries(m, crack, patch);
    size_fields_and_mesh(m, bd, info);
    // statistics before the crack is opened (one lip)
    const MeshStatistics st = mesh_statistics(bd.groups[crack_face], bd.front_curves);
    info.crack_area         = st.surface_area;
    info.n_crack_triangles  = st.n_triangles;
    info.front_length       = st.curve_length;
    info.n_front_segments   = st.n_lines;
    info.quality_min = st.quality_min, info.quality_max = st.quality_max;
    if (m.full && !bd.groups[crack_face].empty())
      open_crack(bd.groups[crack_face]);
    const MeshCounts counts = mesh_counts();
    info.n_tets = counts.n_tets, info.n_nodes = counts.n_nodes;

    // 7. output
    namespace fs = std::filesystem;
    const fs::path out(r.msh_path);
    if (out.has_parent_path())
      fs::create_directories(out.parent_path());
    tmp_path = r.msh_path + ".tmp" + std::to_string(::getpid()) + ".msh";
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 0);
    gmsh::option::setNumber("Mesh.SaveAll", 0);
    gmsh::write(tmp_path);
    fs::rename(tmp_path, r.msh_path);
    tmp_path.clear();
  }
  catch (const InputError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    if (!tmp_path.empty())
      std::remove(tmp_path.c_str());
    throw std::runtime_error("mesh: gmsh failed for " + r.msh_path + ": " + e.what() + " " +
                             GmshModel::last_error());
  }
  catch (...)
  {
    if (!tmp_path.empty())
      std::remove(tmp_path.c_str());
    throw std::runtime_error("mesh: gmsh failed for " + r.msh_path + ": " +
                             GmshModel::last_error());
  }
  info.generation_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_mesh_info(sidecar_path(r.msh_path), info, r.command_line);
  log::info("mesh: wrote " + r.msh_path + " (" + std::to_string(info.n_tets) + " tets, " +
            std::to_string(info.n_nodes) + " nodes) in " + std::to_string(info.generation_time_s) +
            " s");
  return info;
}
} // namespace ccnbd::meshes
