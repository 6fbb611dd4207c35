// Validation specimens (penny crack, edge crack, cracked Brazilian disc) meshed with gmsh/OCC
// under the mesh contract (mesh_contract.hpp); see validation_meshes.hpp for the references.
#include "ccnbd/meshes/validation_meshes.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/meshes/gmsh_session.hpp"
#include "ccnbd/meshes/mesh_info.hpp"
#include "gmsh_recipe.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/output.hpp"

#include <gmsh.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

namespace ccnbd::meshes
{
namespace
{
namespace occ = gmsh::model::occ;
using detail::Box;
using detail::Recipe;
using detail::tag_mesh_write;

void require(bool ok, const std::string& what)
{
  if (!ok)
    throw InputError("validation mesh: " + what);
}

int rectangle_y0(double x0, double x1, double z0, double z1)
{
  const int p1 = occ::addPoint(x0, 0, z0), p2 = occ::addPoint(x1, 0, z0);
  const int p3 = occ::addPoint(x1, 0, z1), p4 = occ::addPoint(x0, 0, z1);
  const int l1 = occ::addLine(p1, p2), l2 = occ::addLine(p2, p3), l3 = occ::addLine(p3, p4),
            l4 = occ::addLine(p4, p1);
  return occ::addPlaneSurface({occ::addCurveLoop({l1, l2, l3, l4})});
}

std::vector<Point> straight_front(double x, double z0, double z1, int n)
{
  std::vector<Point> f;
  for (int i = 0; i < n; ++i)
    f.push_back({x, 0.0, z0 + (z1 - z0) * i / (n - 1.0)});
  return f;
}

void finish(MeshInfo& info, const std::string& path, std::pair<std::size_t, std::size_t> counts)
{
  info.msh_path = path;
  info.n_tets   = counts.first;
  info.n_nodes  = counts.second;
  write_mesh_info(sidecar_path(path), info);
}
// The sidecar of a disc-like specimen `s` (radius R, thickness B, load half-width
// patch_half_width) with a straight front at x = a over 0 <= z <= B/2; writes it and returns it.
template <class DiscSpec>
MeshInfo finish_disc(Model                               model,
                     const DiscSpec&                     s,
                     int                                 n_front,
                     const std::string&                  path,
                     std::pair<std::size_t, std::size_t> counts)
{
  MeshInfo info;
  info.model           = model;
  info.R               = s.R;
  info.B               = s.B;
  info.crack_length    = s.a;
  info.load_half_width = s.patch_half_width;
  info.h_front         = s.h_front;
  info.h_global        = s.h_global;
  info.fronts          = {straight_front(s.a, 0, 0.5 * s.B, n_front)};
  finish(info, path, counts);
  return info;
}

// The part inside `body` of the plane y = yc (0 <= x <= x1, 0 <= z <= zt): fragmenting with it
// splits the boundary faces there (a load or support strip).
gmsh::vectorpair plane_y_inside(double yc, double x1, double zt, const gmsh::vectorpair& body)
{
  const int                     q1 = occ::addPoint(0, yc, 0), q2 = occ::addPoint(x1, yc, 0);
  const int                     q3 = occ::addPoint(x1, yc, zt), q4 = occ::addPoint(0, yc, zt);
  const int                     cut = occ::addPlaneSurface({occ::addCurveLoop(
      {occ::addLine(q1, q2), occ::addLine(q2, q3), occ::addLine(q3, q4), occ::addLine(q4, q1)})});
  gmsh::vectorpair              inside;
  std::vector<gmsh::vectorpair> ovv;
  occ::intersect({{2, cut}}, body, inside, ovv, -1, true, false);
  return inside;
}
} // namespace

namespace detail
{
Point curve_midpoint(int tag)
{
  std::vector<double> lo, hi, xyz;
  gmsh::model::getParametrizationBounds(1, tag, lo, hi);
  gmsh::model::getValue(1, tag, {0.5 * (lo[0] + hi[0])}, xyz);
  return {xyz[0], xyz[1], xyz[2]};
}

std::pair<std::size_t, std::size_t> tag_mesh_write(const Recipe& r, const std::string& path)
{
  occ::synchronize();
  // drop surfaces that bound no volume (pieces of tool surfaces outside the body)
  gmsh::vectorpair surfaces, volumes, curves;
  gmsh::model::getEntities(surfaces, 2);
  for (const auto& [dim, tag] : surfaces)
  {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(dim, tag, up, down);
    if (up.empty())
      occ::remove({{dim, tag}}, true);
  }
  occ::synchronize();
  gmsh::model::getEntities(volumes, 3);
  gmsh::model::getEntities(surfaces, 2);
  gmsh::model::getEntities(curves, 1);
  std::vector<int> vol_tags;
  for (const auto& dt : volumes)
    vol_tags.push_back(dt.second);
  gmsh::model::addPhysicalGroup(3, vol_tags, material_tag);

  std::map<int, std::vector<int>> by_tag;
  for (const auto& [dim, tag] : surfaces)
  {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(dim, tag, up, down);
    if (up.size() != 1)
      continue; // internal surface between two material volumes
    Box   b;
    Point c;
    gmsh::model::getBoundingBox(dim, tag, b[0], b[1], b[2], b[3], b[4], b[5]);
    occ::getCenterOfMass(dim, tag, c[0], c[1], c[2]);
    by_tag[r.surface_tag(b, c)].push_back(tag);
  }
  for (const auto& [phys, tags] : by_tag)
    gmsh::model::addPhysicalGroup(2, tags, phys);

  std::vector<int>              front;
  std::vector<std::vector<int>> refine(r.refinements.size());
  for (const auto& [dim, tag] : curves)
  {
    const Point m = curve_midpoint(tag);
    if (r.is_front(m))
      front.push_back(tag);
    for (std::size_t k = 0; k < r.refinements.size(); ++k)
      if (r.refinements[k].select(m))
        refine[k].push_back(tag);
  }
  if (front.empty())
    throw InputError("validation mesh: no front curve found (geometry error)");
  gmsh::model::addPhysicalGroup(1, front, front_curve_tag);

  namespace field = gmsh::model::mesh::field;
  std::vector<double> thresholds;
  int                 next = 1;
  for (std::size_t k = 0; k < r.refinements.size(); ++k)
  {
    if (refine[k].empty())
      continue;
    const int d = next++, t = next++;
    field::add("Distance", d);
    field::setNumbers(d, "CurvesList", std::vector<double>(refine[k].begin(), refine[k].end()));
    field::setNumber(d, "NumPointsPerCurve", r.refinements[k].points_per_curve);
    field::add("Threshold", t);
    field::setNumber(t, "InField", d);
    field::setNumber(t, "SizeMin", r.refinements[k].h_min);
    field::setNumber(t, "SizeMax", r.h_global);
    field::setNumber(t, "DistMin", r.refinements[k].dist_min);
    field::setNumber(t, "DistMax", r.refinements[k].dist_max);
    thresholds.push_back(t);
  }
  const int mn = next++;
  field::add("Min", mn);
  field::setNumbers(mn, "FieldsList", thresholds);
  field::setAsBackgroundMesh(mn);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", r.h_global);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::model::mesh::generate(3);

  std::vector<std::size_t> tets, tet_nodes, nodes;
  std::vector<double>      coord, param;
  gmsh::model::mesh::getElementsByType(4, tets, tet_nodes);
  gmsh::model::mesh::getNodes(nodes, coord, param, -1, -1, false, false);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::option::setNumber("Mesh.Binary", 0);
  gmsh::option::setNumber("Mesh.SaveAll", 0);
  // write through a temporary name so that a failure leaves nothing half-written
  const std::string tmp = path + ".tmp.msh";
  gmsh::write(tmp);
  std::ifstream     in(tmp);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  std::remove(tmp.c_str());
  write_file_atomic(path, text.str());
  return {tets.size(), nodes.size()};
}

} // namespace detail

double tada_edge_crack_factor(double r)
{
  return 1.12 - 0.231 * r + 10.55 * r * r - 21.72 * r * r * r + 30.39 * r * r * r * r;
}

// Penny crack of radius a (Sneddon 1946: K_I = 2 sigma sqrt(a/pi)); 1/8 model of the cylinder.
MeshInfo make_penny_crack_mesh(const PennyCrackSpec& s0, const std::string& path, int n_front)
{
  PennyCrackSpec s = s0;
  require(s.a > 0 && s.a < s.Rc,
          "penny: crack radius a = " + format_g(s.a, 6) + " m must lie in (0, Rc = " + format_g(s.Rc, 6) + " m)");
  require(s.H > s.a, "penny: half-height H = " + format_g(s.H, 6) + " m must exceed a = " + format_g(s.a, 6));
  require(n_front >= 3, "penny: n_front_points = " + std::to_string(n_front) + " must be >= 3");
  if (s.h_front <= 0)
    s.h_front = s.a / 12;
  if (s.h_global <= 0)
    s.h_global = s.Rc / 4;
  GmshModel                     session("penny");
  const int                     cyl = occ::addCylinder(0, 0, 0, 0, s.H, 0, s.Rc);
  const int                     box = occ::addBox(0, 0, 0, 2 * s.Rc, 2 * s.H, 2 * s.Rc);
  gmsh::vectorpair              ov;
  std::vector<gmsh::vectorpair> ovv;
  occ::intersect({{3, cyl}}, {{3, box}}, ov, ovv);
  const int p0 = occ::addPoint(0, 0, 0), p1 = occ::addPoint(s.a, 0, 0),
            p2 = occ::addPoint(0, 0, s.a);
  const int l1 = occ::addLine(p0, p1), arc = occ::addCircleArc(p1, p0, p2),
            l2          = occ::addLine(p2, p0);
  const int        disk = occ::addPlaneSurface({occ::addCurveLoop({l1, arc, l2})});
  gmsh::vectorpair out;
  occ::fragment(ov, {{2, disk}}, out, ovv);

  const double eps = 1e-5 * s.Rc;
  Recipe       r;
  r.h_global    = s.h_global;
  r.surface_tag = detail::quarter_cylinder_tags(
      eps, s.H, [a = s.a](double x, double z) { return std::hypot(x, z) < a; });
  r.is_front = [&](const Point& m)
  { return std::abs(m[1]) < eps && std::abs(std::hypot(m[0], m[2]) - s.a) < 1e-6 * s.a; };
  r.refinements.push_back({r.is_front, s.h_front, 0.25 * s.a, 2.0 * s.a});
  const auto counts = tag_mesh_write(r, path);

  MeshInfo info;
  info.model        = Model::eighth;
  info.R            = s.Rc;
  info.B            = 2 * s.H;
  info.crack_length = s.a;
  info.h_front      = s.h_front;
  info.h_global     = s.h_global;
  std::vector<Point> f;
  for (int i = 0; i < n_front; ++i)
  {
    const double phi = 0.5 * M_PI * i / (n_front - 1.0);
    f.push_back({s.a * std::cos(phi), 0.0, s.a * std::sin(phi)});
  }
  info.fronts = {f};
  finish(info, path, counts);
  return info;
}

// Edge crack in a plate under tension (Tada et al. 2000, p. 2.11); half model, plane strain.
MeshInfo make_edge_crack_mesh(const EdgeCrackSpec& s0, const std::string& path, int n_front)
{
  EdgeCrackSpec s = s0;
  require(s.a > 0 && s.a <= 0.6 * s.W,
          "edge crack: a = " + format_g(s.a, 6) +
              " m must lie in (0, 0.6 W] (Tada's range), W = " + format_g(s.W, 6) + " m");
  require(s.H >= s.W, "edge crack: half-height H = " + format_g(s.H, 6) + " m must be >= W");
  require(s.t > 0, "edge crack: thickness t = " + format_g(s.t, 6) + " m must be positive");
  require(n_front >= 2, "edge crack: n_front_points must be >= 2");
  if (s.h_front <= 0)
    s.h_front = s.a / 12;
  if (s.h_global <= 0)
    s.h_global = s.W / 4;
  GmshModel                     session("edge_crack");
  const int                     box  = occ::addBox(0, 0, 0, s.W, s.H, s.t);
  const int                     rect = rectangle_y0(0, s.a, 0, s.t);
  gmsh::vectorpair              out;
  std::vector<gmsh::vectorpair> ovv;
  occ::fragment({{3, box}}, {{2, rect}}, out, ovv);

  const double eps = 1e-5 * s.W;
  Recipe       r;
  r.h_global    = s.h_global;
  r.surface_tag = [&](const Box& b, const Point& c)
  {
    if (b[4] - b[1] < eps && std::abs(b[1]) < eps)
      return c[0] < s.a ? int(crack_face) : int(ligament);
    if (b[5] - b[2] < eps)
      return int(symmetry_z); // both faces: plane strain
    if (b[4] - b[1] < eps && std::abs(b[1] - s.H) < eps)
      return int(load_patch);
    return int(outer_surface);
  };
  r.is_front = [&](const Point& m) { return std::abs(m[1]) < eps && std::abs(m[0] - s.a) < eps; };
  r.refinements.push_back({r.is_front, s.h_front, 0.25 * s.a, 1.5 * s.a});
  const auto counts = tag_mesh_write(r, path);

  MeshInfo info;
  info.model        = Model::half;
  info.R            = s.W;
  info.B            = s.t;
  info.crack_length = s.a;
  info.h_front      = s.h_front;
  info.h_global     = s.h_global;
  info.fronts       = {straight_front(s.a, 0, s.t, n_front)};
  finish(info, path, counts);
  return info;
}

// Centrally cracked Brazilian disc (Atkinson et al. 1982, small-crack limit); 1/8 model.
MeshInfo
make_brazilian_crack_mesh(const BrazilianCrackSpec& s0, const std::string& path, int n_front)
{
  BrazilianCrackSpec s = s0;
  require(s.a > 0 && s.a < 0.8 * s.R,
          "brazilian: crack half-length a = " + format_g(s.a, 6) + " m must lie in (0, 0.8 R)");
  require(s.patch_half_width > 0 && s.patch_half_width < 0.3 * s.R,
          "brazilian: patch_half_width = " + format_g(s.patch_half_width, 6) + " m must lie in (0, 0.3 R)");
  require(s.B > 0, "brazilian: thickness B = " + format_g(s.B, 6) + " m must be positive");
  if (s.h_front <= 0)
    s.h_front = s.a / 10;
  if (s.h_global <= 0)
    s.h_global = s.R / 5;
  GmshModel                     session("brazilian");
  const double                  zt  = 0.5 * s.B;
  const int                     cyl = occ::addCylinder(0, 0, 0, 0, 0, zt, s.R);
  const int                     box = occ::addBox(0, 0, 0, 2 * s.R, 2 * s.R, s.B);
  gmsh::vectorpair              body, out;
  std::vector<gmsh::vectorpair> ovv;
  occ::intersect({{3, cyl}}, {{3, box}}, body, ovv);
  const int crack = rectangle_y0(0, s.a, 0, zt);
  // a plane y = yb splits the rim so that the strip y < yb becomes the load patch
  const double     yb     = s.patch_half_width;
  gmsh::vectorpair inside = plane_y_inside(yb, 1.2 * s.R, zt, body);
  inside.push_back({2, crack});
  occ::fragment(body, inside, out, ovv);

  const double eps = 1e-5 * s.R;
  Recipe       r;
  r.h_global    = s.h_global;
  r.surface_tag = [&](const Box& b, const Point& c)
  {
    if (b[4] - b[1] < eps && std::abs(b[1]) < eps)
      return c[0] < s.a ? int(crack_face) : int(ligament);
    if (b[3] - b[0] < eps && std::abs(b[0]) < eps)
      return int(symmetry_x);
    if (b[5] - b[2] < eps && std::abs(b[2]) < eps)
      return int(symmetry_z);
    if (b[5] - b[2] < eps)
      return s.plane_strain ? int(symmetry_z) : int(outer_surface);
    return c[1] < yb ? int(load_patch) : int(outer_surface);
  };
  r.is_front = [&](const Point& m) { return std::abs(m[1]) < eps && std::abs(m[0] - s.a) < eps; };
  r.refinements.push_back({r.is_front, s.h_front, 0.25 * s.a, 2.0 * s.a});
  r.refinements.push_back({[&](const Point& m) {
                             return std::abs(std::hypot(m[0], m[1]) - s.R) < 1e-6 * s.R &&
                                    m[1] < yb + eps;
                           },
                           0.4 * s.patch_half_width,
                           0.5 * s.patch_half_width,
                           0.3 * s.R});
  const auto counts = tag_mesh_write(r, path);

  return finish_disc(Model::eighth, s, n_front, path, counts);
}

double scb_geometry_factor(double b, double s)
{
  return -1.297 + 9.516 * s - (0.47 + 16.457 * s) * b + (1.071 + 34.401 * s) * b * b;
}

// Semi-circular bend specimen (Kuruppu et al. 2014); 1/4 model y >= 0, z >= 0.
MeshInfo make_scb_mesh(const ScbSpec& s0, const std::string& path, int n_front)
{
  ScbSpec s = s0;
  require(s.R > 0 && s.B > 0,
          "scb: R = " + format_g(s.R, 6) + " m and B = " + format_g(s.B, 6) + " m must be positive");
  require(s.a > 0 && s.a < 0.8 * s.R,
          "scb: notch length a = " + format_g(s.a, 6) + " m must lie in (0, 0.8 R)");
  require(s.S > s.support_half_width && s.S + s.support_half_width < s.R,
          "scb: support half-span S = " + format_g(s.S, 6) +
              " m must lie in (support_half_width, R - "
              "support_half_width)");
  require(s.patch_half_width > 0 && s.patch_half_width < 0.3 * s.R,
          "scb: patch_half_width = " + format_g(s.patch_half_width, 6) + " m must lie in (0, 0.3 R)");
  require(s.support_half_width > 0, "scb: support_half_width must be positive");
  require(n_front >= 2, "scb: n_front_points must be >= 2");
  if (s.h_front <= 0)
    s.h_front = s.a / 10;
  if (s.h_global <= 0)
    s.h_global = s.R / 5;
  GmshModel                     session("scb");
  const double                  zt  = 0.5 * s.B;
  const int                     cyl = occ::addCylinder(0, 0, 0, 0, 0, zt, s.R);
  const int                     box = occ::addBox(0, 0, 0, 2 * s.R, 2 * s.R, s.B);
  gmsh::vectorpair              body, out, inside;
  std::vector<gmsh::vectorpair> ovv;
  occ::intersect({{3, cyl}}, {{3, box}}, body, ovv);
  // Planes y = const split the rim (load strip) and the flat face (support strip).
  for (const double yc :
       {s.patch_half_width, s.S - s.support_half_width, s.S + s.support_half_width})
  {
    const auto piece = plane_y_inside(yc, 1.2 * s.R, zt, body);
    inside.insert(inside.end(), piece.begin(), piece.end());
  }
  inside.push_back({2, rectangle_y0(0, s.a, 0, zt)});
  occ::fragment(body, inside, out, ovv);

  const double eps = 1e-5 * s.R;
  Recipe       r;
  r.h_global    = s.h_global;
  r.surface_tag = [&](const Box& b, const Point& c)
  {
    if (b[4] - b[1] < eps && std::abs(b[1]) < eps)
      return c[0] < s.a ? int(crack_face) : int(ligament);
    if (b[5] - b[2] < eps && std::abs(b[2]) < eps)
      return int(symmetry_z);
    if (b[5] - b[2] < eps)
      return int(outer_surface);
    if (b[3] - b[0] < eps && std::abs(b[0]) < eps) // the flat face x = 0
      return std::abs(c[1] - s.S) < s.support_half_width ? int(support_patch) : int(outer_surface);
    return c[1] < s.patch_half_width ? int(load_patch) : int(outer_surface);
  };
  r.is_front = [&](const Point& m) { return std::abs(m[1]) < eps && std::abs(m[0] - s.a) < eps; };
  r.refinements.push_back({r.is_front, s.h_front, 0.25 * s.a, 2.0 * s.a});
  const double hp = std::min(s.patch_half_width, s.support_half_width);
  r.refinements.push_back({[&](const Point& m)
                           {
                             const bool apex =
                                 std::abs(std::hypot(m[0], m[1]) - s.R) < 1e-6 * s.R &&
                                 m[1] < s.patch_half_width + eps;
                             const bool support = std::abs(m[0]) < eps &&
                                                  std::abs(m[1] - s.S) < s.support_half_width + eps;
                             return apex || support;
                           },
                           0.4 * hp,
                           0.5 * hp,
                           0.3 * s.R});
  const auto counts = tag_mesh_write(r, path);

  return finish_disc(Model::quarter, s, n_front, path, counts);
}

} // namespace ccnbd::meshes
