// Y* for a curved crack front (curved_front.hpp). Eq. 1 of the paper (ISRM 1995):
// K_IC = P_max/(B sqrt(D)) Y*, so Y* = K B sqrt(D)/P; the front is any polyline in the ligament.
#include "ccnbd/fem/curved_front.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/fem/contact.hpp"
#include "ccnbd/fem/ystar.hpp"
#include "ccnbd/meshes/ccnbd_mesh.hpp"
#include "ystar_internal.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace ccnbd::fem
{
namespace
{
std::string fixed4(double v)
{
  std::ostringstream os;
  os.precision(4);
  os << std::fixed << v;
  return os.str();
}

double seg_distance(const Point2& p, const Point2& a, const Point2& b)
{
  const double dx = b[0] - a[0], dz = b[1] - a[1], L2 = dx * dx + dz * dz;
  double       t  = L2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dz) / L2 : 0.0;
  t               = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dz);
}

double polyline_distance(const Point2& p, const std::vector<Point2>& f)
{
  double d = 1e300;
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
    d = std::min(d, seg_distance(p, f[i], f[i + 1]));
  return d;
}

/// Point at normalised arc length u in [0, 1] of a polyline.
Point2 at_arc(const std::vector<Point2>& f, double u)
{
  double L = 0;
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
    L += std::hypot(f[i + 1][0] - f[i][0], f[i + 1][1] - f[i][1]);
  double target = u * L, s = 0;
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
  {
    const double l = std::hypot(f[i + 1][0] - f[i][0], f[i + 1][1] - f[i][1]);
    if (s + l >= target || i + 2 == f.size())
    {
      const double t = l > 0 ? std::clamp((target - s) / l, 0.0, 1.0) : 0.0;
      return {f[i][0] + t * (f[i + 1][0] - f[i][0]), f[i][1] + t * (f[i + 1][1] - f[i][1])};
    }
    s += l;
  }
  return f.back();
}

/// The z >= 0 half of a front that crosses z = 0 (from the crossing up), and the z <= 0 half
/// mirrored (from the crossing down, z -> -z). Empty if it does not cross.
std::pair<std::vector<Point2>, std::vector<Point2>> halves(const std::vector<Point2>& f)
{
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
    if (f[i][1] <= 0 && f[i + 1][1] > 0)
    {
      const double t = -f[i][1] / (f[i + 1][1] - f[i][1]);
      const Point2 c{f[i][0] + t * (f[i + 1][0] - f[i][0]), 0.0};
      std::vector<Point2> up{c}, down{c};
      for (std::size_t k = i + 1; k < f.size(); ++k)
        up.push_back(f[k]);
      for (std::size_t k = i + 1; k-- > 0;)
        if (f[k][1] < 0)
          down.push_back({f[k][0], -f[k][1]});
      return {up, down};
    }
  return {};
}

/// The second route's virtual extension (ystar_internal.hpp, MorphSpec) for the mesh's own front
/// polyline: every node advances along its in-plane normal (oriented as the domain integral's
/// advance direction at the nearest of its points), c = 1 everywhere, so G_morph is G_avg. An
/// end on a symmetry plane advances in the plane; an end on the saw-cut edge or a disc face
/// slides along that boundary (end_tangent), scaled so that its normal advance is 1.
MorphSpec morph_spec(const meshes::MeshInfo& info,
                     const FrontResult&      r,
                     const FrontOptions&     fo,
                     double                  delta,
                     const EndTangent&       end_tangent)
{
  using V       = Vec3;
  const auto& P = info.fronts[0];
  const auto  sub = [](const V& a, const V& b) { return V{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  const auto  dot = [](const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const auto  unit = [&](V a)
  {
    const double n = std::sqrt(dot(a, a));
    return V{a[0] / n, a[1] / n, a[2] / n};
  };
  MorphSpec ms;
  ms.front                  = P;
  ms.ring                   = fo.rings.back();
  ms.delta                  = delta;
  ms.half_space             = fo.half_space;
  ms.plane_normal           = fo.normal;
  ms.slide_on_free_surfaces = true;
  ms.edge_tangent           = end_tangent;
  const std::size_t n       = P.size();
  const double      tol     = 1e-6 * info.R;
  for (std::size_t k = 0; k < n; ++k)
  {
    const V t  = unit(sub(P[std::min(k + 1, n - 1)], P[k == 0 ? 0 : k - 1]));
    const V& N = fo.normal;
    V        d = unit({t[1] * N[2] - t[2] * N[1], t[2] * N[0] - t[0] * N[2], t[0] * N[1] - t[1] * N[0]});
    std::size_t near = 0;
    for (std::size_t i = 0; i < r.points.size(); ++i)
      if (dot(sub(r.points[i].x, P[k]), sub(r.points[i].x, P[k])) <
          dot(sub(r.points[near].x, P[k]), sub(r.points[near].x, P[k])))
        near = i;
    if (dot(d, r.points[near].d) < 0)
      d = {-d[0], -d[1], -d[2]};
    if (k == 0 || k + 1 == n)
    {
      const auto& end = k == 0 ? r.points.front() : r.points.back();
      V           e   = d;
      if (end.end_point && end_tangent)
        e = end_tangent(P[k]); // along the saw-cut edge or the disc face
      else if (!end.end_point)
      {
        // on a symmetry plane: advance in the plane
        if (std::abs(P[k][2]) < tol)
          e[2] = 0;
        if (std::abs(P[k][0]) < tol)
          e[0] = 0;
      }
      const double en = dot(e, d);
      if (!(std::abs(en) > 1e-3))
        throw GeometryError("front: the boundary at the front end (" + std::to_string(P[k][0] * 1e3) +
                            ", " + std::to_string(P[k][2] * 1e3) +
                            ") mm runs along the front, so it cannot advance there");
      d = {e[0] / en, e[1] / en, e[2] / en};
    }
    ms.directions.push_back(d);
  }
  return ms;
}

double load_fraction(meshes::Model m)
{
  return m == meshes::Model::eighth ? 0.25 : m == meshes::Model::quarter ? 0.5 : 1.0;
}
} // namespace

MorphSpec front_morph_spec(const meshes::MeshInfo& info,
                           const FrontResult&      r,
                           const FrontOptions&     fo,
                           double                  delta,
                           const EndTangent&       end_tangent)
{
  return morph_spec(info, r, fo, delta, end_tangent);
}

Vec3 boundary_tangent(const meshes::ChevronGeometry& g, const Vec3& p)
{
  if (std::abs(std::abs(p[2]) - 0.5 * g.B) < 1e-6 * g.B)
    return {1.0, 0.0, 0.0};
  const double dz = 1e-6 * g.B, z = std::clamp(p[2], -0.5 * g.B + dz, 0.5 * g.B - dz);
  const double dx = (g.notch_half_length(z + dz) - g.notch_half_length(z - dz)) / (2 * dz);
  const double n  = std::hypot(dx, 1.0);
  return {dx / n, 0.0, 1.0 / n};
}

bool on_saw_cut_edge(const meshes::ChevronGeometry& g, const Vec3& X)
{
  const double tol = 1e-4 * g.R;
  return std::abs(X[1]) < tol && std::abs(X[2]) <= 0.5 * g.B + tol &&
         std::abs(X[0] - g.notch_half_length(std::clamp(X[2], -0.5 * g.B, 0.5 * g.B))) < tol;
}

std::function<bool(const Vec3&, Vec3*)> saw_cut_edge_tangent(const meshes::ChevronGeometry& g)
{
  return [g](const Vec3& X, Vec3* e)
  {
    if (!on_saw_cut_edge(g, X))
      return false;
    *e = boundary_tangent(g, X);
    return true;
  };
}

ParameterSet curved_front_parameters()
{
  ParameterSet p = ystar_parameters();
  p.declare_text("front.model",
                 "auto",
                 {"auto", "eighth", "quarter"},
                 "reduced model for a front: auto = eighth (1/8, mean of the two halves) when the "
                 "front is symmetric about z = 0 within front.symmetry_tol, else quarter (1/4)");
  p.declare_real("front.symmetry_tol",
                 0.3e-3,
                 Range{0, 1, true, true},
                 "m",
                 "largest distance of the mirrored front (z -> -z) from the front for the 1/8 model");
  p.declare_integer("front.morph_check",
                    1,
                    Range::closed(0, 1),
                    "1: the second route to Y*_energy on every front: the same mesh morphed by "
                    "+-delta along the front's in-plane normal, its ends sliding along the saw-cut "
                    "edge (virtual crack extension); two more solves a front");
  p.declare_real("front.morph_delta",
                 0.02,
                 Range{0, 1, false, true},
                 "h_front",
                 "virtual extension of the second route, in units of the front element size");
  p.declare_real("front.morph_tolerance",
                 0.005,
                 Range{0, 1, false, true},
                 "1",
                 "largest |Y*_morph/Y*_domain - 1| (Y*_energy by the two routes) before the "
                 "front is flagged energy_routes_disagree");
  p.declare_integer("front.min_points",
                    2,
                    Range::closed(2, 200),
                    "least number of domain-integral points along the model's front (more than "
                    "front_point_count gives, spacing < 3 h_front, biases the point values)");
  return p;
}

FrontEvaluation evaluate_front(const meshes::MeshInfo& info,
                               const Material&         mat,
                               const Load&             load,
                               int                     degree,
                               double                  ring_c,
                               int                     n_rings,
                               double                  ring_tolerance,
                               const SolverOptions&    so,
                               int                     min_points,
                               double                  morph_delta,
                               const EndTangent&       end_tangent,
                               const std::function<bool(const Vec3&, Vec3*)>& edge_tangent)
{
  const auto      t0 = std::chrono::steady_clock::now();
  FrontEvaluation e;
  if (info.fronts.empty() || info.fronts[0].size() < 2)
    throw InputError("front evaluation: mesh " + info.msh_path + " has no front polyline");
  ElasticModel model(info.msh_path, degree, 0);
  // The 1/8 model has u_z = 0 on z = 0; the 1/4 model (full thickness) has no support along z,
  // so its stiffness matrix is singular (rigid translation in z). CG with ML mostly copes with
  // that consistent singular system, but on the C-35 DEM front (report 2026-12-14) it ran 4000
  // (then 500) iterations without converging and gave negative J. One u_z pin on the symmetry
  // plane x = 0 removes the mode; the load has no z resultant, so the pin carries no force and
  // J is unchanged (test CurvedFront.QuarterModelPinRemovesTheZTranslation).
  if (info.model != meshes::Model::eighth)
    model.add_point_constraint({{0.0, 0.5 * info.R, 0.0}, 2});
  e.stats = model.solve(mat, load, so);
  double L = 0;
  for (std::size_t i = 0; i + 1 < info.fronts[0].size(); ++i)
  {
    const auto &a = info.fronts[0][i], &b = info.fronts[0][i + 1];
    L += std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
  }
  FrontOptions fo;
  fo.points =
    resample_polyline(info.fronts[0], std::max(min_points, front_point_count(L, info.h_front)));
  fo.rings             = default_rings(ring_c, n_rings);
  fo.half_space        = info.model != meshes::Model::full;
  fo.ring_tolerance    = ring_tolerance;
  fo.edge_tangent      = edge_tangent;
  const auto        r  = domain_integrals(model, mat, fo);
  const std::size_t k0 = fo.rings.size() >= 3 ? 1 : 0;
  for (std::size_t k = k0; k < fo.rings.size(); ++k)
    e.int_J += r.integrated_J[k] / double(fo.rings.size() - k0);
  e.points                 = r.points;
  e.length                 = r.length;
  e.U_model                = model.strain_energy();
  e.any_rings_disagree     = r.any_rings_disagree;
  e.any_reaches_load_patch = r.any_reaches_load_patch;
  e.any_reaches_kerf       = r.any_reaches_kerf;
  if (morph_delta > 0)
  {
    const auto mr     = morph_energy_release(model, mat, load, so,
                                         morph_spec(info, r, fo, morph_delta, end_tangent));
    e.G_morph         = mr.G;
    e.G_morph_ref     = e.int_J / e.length; // G_avg: all weights 1, as the morph's
    e.t_morph         = mr.t_total;
    e.morph_converged = mr.converged;
    e.morph_moved     = mr.n_moved;
  }
  e.t_total = seconds_since(t0);
  return e;
}

CurvedFrontSetup curved_front_setup(const Specimen&     s,
                                    const ParameterSet& fp,
                                    const ParameterSet& mp,
                                    const std::string&  workdir)
{
  CurvedFrontSetup c;
  c.specimen    = s;
  c.geometry    = meshes::ChevronGeometry::of(s);
  c.mat         = Material{fp.real("material.E"), fp.real("material.nu")};
  c.P           = fp.real("load.P") > 0 ? fp.real("load.P") : s.Pmax;
  c.fem_params  = fp;
  c.mesh_params = mp;
  c.workdir     = workdir;
  if (!(c.P > 0))
    throw InputError("front: load.P = 0 and specimen " + s.name + " has no P_max");
  const auto hc = hertz_line_contact(
    c.P, s.R, s.B, c.mat.E, c.mat.nu, fp.real("platen.E"), fp.real("platen.nu"));
  c.b_load = hc.half_width * fp.real("load.patch_scale");
  c.scale  = s.B * std::sqrt(s.D()) / c.P;
  // workdir is made by the first mesh written into it (generate_ccnbd_mesh), so that a front
  // refused before any mesh leaves nothing behind (issue 31)
  return c;
}

double cracked_ligament_area(const meshes::ChevronGeometry& g,
                             meshes::Model                  model,
                             const meshes::ClippedFront&    f)
{
  const auto outline = meshes::cracked_outline(g, model, &f);
  return meshes::outline_area(outline, g.Rs) / meshes::side_count(model) - meshes::notch_area(g);
}

double straight_length_for_area(const meshes::ChevronGeometry& g, double A)
{
  return g.straight_front_for_area(A);
}

std::vector<Point2> drop_collinear_nodes(const std::vector<Point2>& f, double tol)
{
  if (f.size() <= 2)
    return f;
  // greedy: a node is dropped when every node since the last kept one lies within tol of the
  // chord from that kept node to the next node
  std::vector<Point2> out{f.front()};
  std::size_t         anchor = 0;
  for (std::size_t i = 1; i + 1 < f.size(); ++i)
  {
    bool ok = true;
    for (std::size_t k = anchor + 1; k <= i && ok; ++k)
      ok = seg_distance(f[k], f[anchor], f[i + 1]) <= tol;
    if (!ok)
    {
      out.push_back(f[i]);
      anchor = i;
    }
  }
  out.push_back(f.back());
  return out;
}

bool straight_front_length(const meshes::ChevronGeometry& g,
                           meshes::Model                  model,
                           const std::vector<Point2>&     f,
                           double                         tol,
                           double*                        a)
{
  if (f.size() != 2 || std::abs(f[0][0] - f[1][0]) > tol)
    return false;
  // the 1/8 front starts at z = 0, where the symmetrised front keeps the given x exactly (its
  // end comes from a bisection on the saw-cut edge and may differ in the last digit)
  const double x = model == meshes::Model::eighth ? f[0][0] : 0.5 * (f[0][0] + f[1][0]);
  if (!(x > g.a0 && x < g.a1))
    return false; // past a1 the ends are on the faces: keep the polyline mesh
  const double ze  = g.ligament_half_width(x);
  const double zlo = model == meshes::Model::eighth ? 0.0 : -ze;
  if (std::abs(f[0][1] - zlo) > tol || std::abs(f[1][1] - ze) > tol)
    return false;
  if (a)
    *a = x;
  return true;
}

CurvedFrontResult curved_front_ystar(const CurvedFrontSetup&    c,
                                     const std::vector<Point2>& front_in,
                                     const std::string&         name,
                                     const std::string&         source)
{
  const auto        t0 = std::chrono::steady_clock::now();
  const auto&       g  = c.geometry;
  const auto&       fp = c.fem_params;
  CurvedFrontResult r;
  r.name   = name;
  r.source = source;
  r.P      = c.P;
  if (front_in.size() < 2)
    throw InputError(source + ": a front needs at least 2 points (has " +
                     std::to_string(front_in.size()) + ")");
  const double tol_edge = 1e-4 * g.R;
  const std::string choice = fp.text("front.model");
  bool half_given = std::all_of(
    front_in.begin(), front_in.end(), [](const Point2& p) { return p[1] >= 0; });
  std::vector<Point2> mesh_front;
  if (half_given)
  {
    // z >= 0 only: taken as the upper half of a front symmetric about z = 0
    const auto cl = meshes::clip_front(g, meshes::Model::eighth, front_in, tol_edge, source);
    r.front       = cl.points;
    r.model       = choice == "quarter" ? meshes::Model::quarter : meshes::Model::eighth;
    if (r.model == meshes::Model::eighth)
      mesh_front = cl.points;
    else
    {
      for (std::size_t k = cl.points.size(); k-- > 1;)
        mesh_front.push_back({cl.points[k][0], -cl.points[k][1]});
      mesh_front.insert(mesh_front.end(), cl.points.begin(), cl.points.end());
    }
    if (r.model == meshes::Model::quarter)
      r.front = mesh_front;
    else
    {
      std::vector<Point2> full;
      for (std::size_t k = cl.points.size(); k-- > 1;)
        full.push_back({cl.points[k][0], -cl.points[k][1]});
      full.insert(full.end(), cl.points.begin(), cl.points.end());
      r.front = full;
    }
  }
  else
  {
    const auto cl = meshes::clip_front(g, meshes::Model::quarter, front_in, tol_edge, source);
    r.front       = cl.points;
    for (const auto& p : cl.points)
      r.asymmetry = std::max(r.asymmetry, polyline_distance({p[0], -p[1]}, cl.points));
    const bool sym = r.asymmetry <= fp.real("front.symmetry_tol");
    r.model        = choice == "eighth"    ? meshes::Model::eighth
                     : choice == "quarter" ? meshes::Model::quarter
                     : sym                 ? meshes::Model::eighth
                                           : meshes::Model::quarter;
    if (r.model == meshes::Model::quarter)
      mesh_front = cl.points;
    else
    {
      // mean of the upper half and the mirrored lower half, at equal normalised arc length
      auto [up, down] = halves(cl.points);
      if (up.size() < 2 || down.size() < 2)
        throw InputError(source + ": the front does not cross z = 0, so it has no 1/8 model");
      const auto graph = [](const std::vector<Point2>& f)
      {
        for (std::size_t i = 0; i + 1 < f.size(); ++i)
          if (!(f[i + 1][1] > f[i][1]))
            return false;
        return true;
      };
      if (graph(up) && graph(down))
      {
        // both halves are graphs x(z): the mean x at the union of their z values (up to the
        // lower of the two end heights; the end goes back onto the edge below)
        const auto x_at = [](const std::vector<Point2>& f, double z)
        {
          for (std::size_t i = 0; i + 1 < f.size(); ++i)
            if (z <= f[i + 1][1])
              return f[i][0] + (f[i + 1][0] - f[i][0]) * (z - f[i][1]) / (f[i + 1][1] - f[i][1]);
          return f.back()[0];
        };
        const double        z_end = std::min(up.back()[1], down.back()[1]);
        std::vector<double> zs;
        for (const auto* h : {&up, &down})
          for (const auto& q : *h)
            if (q[1] < z_end)
              zs.push_back(q[1]);
        zs.push_back(z_end);
        std::sort(zs.begin(), zs.end());
        for (double z : zs)
          if (mesh_front.empty() || z > mesh_front.back()[1] + 1e-9 * g.B)
            mesh_front.push_back({0.5 * (x_at(up, z) + x_at(down, z)), z});
      }
      else
      {
        // mean of the two halves at equal normalised arc length
        const int n = int(std::max<std::size_t>(std::max(up.size(), down.size()), 8));
        for (int i = 0; i < n; ++i)
        {
          const double u = double(i) / (n - 1);
          const Point2 a = at_arc(up, u), b = at_arc(down, u);
          mesh_front.push_back({0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])});
        }
      }
      if (mesh_front.size() < 2)
        throw InputError(source + ": the symmetrised front has fewer than 2 points");
      const std::size_t n = mesh_front.size();
      mesh_front.front()[1] = 0;
      // the end: the mean of two face points lies on the face (a front past a1); the mean of two
      // edge points lies off the (curved) edge: put it back on it
      if (!(meshes::on_disc_face(g, up.back()) && meshes::on_disc_face(g, down.back())))
        mesh_front.back() = extend_to_notch_edge(g, mesh_front[n - 2], mesh_front[n - 1]);
      r.symmetrised = true;
    }
  }
  const auto checked = meshes::clip_front(g, r.model, mesh_front, tol_edge, source);
  r.area_ligament    = cracked_ligament_area(g, r.model, checked);
  r.alpha_equivalent = straight_length_for_area(g, r.area_ligament) / g.R;

  auto req            = meshes::mesh_request(c.mesh_params, g);
  req.model           = r.model;
  req.crack           = meshes::CrackKind::polyline;
  req.front           = checked.points;
  // A straight front x = a from edge to edge (z = 0 to the edge in the 1/8 model) is the STCA's
  // crack: mesh it as ccnbd ystar does (CrackKind::straight), so that both paths solve the same
  // mesh. Two meshes of one crack differ in Y*_G by up to 1.2 % at the default level (the FE
  // solution at the corner where the front meets the saw-cut edge; docs/fem-curved.md).
  r.straight_mesh = straight_front_length(
    g, r.model, drop_collinear_nodes(checked.points, 1e-9 * g.R), 1e-9 * g.R, &req.crack_length);
  if (r.straight_mesh)
  {
    req.crack = meshes::CrackKind::straight;
    req.front.clear();
  }
  req.front_source    = source;
  req.load_half_width = c.b_load;
  req.msh_path        = (std::filesystem::path(c.workdir) / (name + ".msh")).string();
  const auto        tm = std::chrono::steady_clock::now();
  meshes::MeshInfo  info;
  if (model_rank() == 0)
    info = meshes::generate_ccnbd_mesh(req);
  model_barrier();
  if (model_rank() != 0)
    info = meshes::read_mesh_info(meshes::sidecar_path(req.msh_path));
  const double t_mesh = seconds_since(tm);

  Load load;
  load.profile    = Load::Profile::hertz;
  load.force      = c.P * load_fraction(r.model);
  load.half_width = c.b_load;
  const SolverOptions so = ystar_solver_options(fp);
  const double ring_c    = fp.real("rings.size_over_h") * req.h_front;
  r.eval                 = evaluate_front(info,
                          c.mat,
                          load,
                          int(fp.integer("fem.degree")),
                          ring_c,
                          int(fp.integer("rings.n")),
                          fp.real("rings.tolerance"),
                          so,
                          int(fp.integer("front.min_points")),
                          fp.integer("front.morph_check") == 1
                            ? fp.real("front.morph_delta") * req.h_front
                            : 0.0,
                          [&g](const Vec3& p) { return boundary_tangent(g, p); },
                          fp.integer("rings.edge_slide") == 1
                            ? saw_cut_edge_tangent(g) // the rule of ccnbd ystar (ystar.cpp)
                            : std::function<bool(const Vec3&, Vec3*)>());
  r.eval.t_mesh          = t_mesh;
  r.E_prime              = c.mat.plane_strain_modulus();
  r.patch_half_width     = c.b_load;
  r.length               = r.eval.length;
  r.G_avg                = r.eval.int_J / r.length;
  r.K_mean               = std::sqrt(r.E_prime * std::max(r.G_avg, 0.0));
  r.Y_energy             = c.scale * r.K_mean;
  std::size_t imid       = 0;
  double      wsum = 0, ksum = 0;
  const auto& pts        = r.eval.points;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    if (std::abs(pts[i].x[2]) < std::abs(pts[imid].x[2]))
      imid = i;
    wsum += pts[i].weight;
    ksum += pts[i].weight * pts[i].K_I_avg;
    if (!pts[i].end_point)
      r.K_nonuniformity = std::max(r.K_nonuniformity, std::abs(pts[i].K_J / r.K_mean - 1));
  }
  r.Y_mid   = c.scale * pts[imid].K_J;
  r.Y_meanK = c.scale * ksum / wsum;
  const double r_max = default_rings(ring_c, int(fp.integer("rings.n"))).back().r_out;
  if (r.length < r_max)
    r.flags.push_back("front_too_short: model front length " + std::to_string(r.length * 1e3) +
                      " mm < outer ring radius " + std::to_string(r_max * 1e3) + " mm");
  if (r.eval.any_reaches_load_patch)
    r.flags.push_back("domain_reaches_load_patch");
  if (r.eval.any_reaches_kerf)
    r.flags.push_back("domain_reaches_notch_walls");
  if (r.eval.any_rings_disagree)
    r.flags.push_back("rings_disagree");
  if (!r.eval.stats.converged)
    r.flags.push_back("solver_not_converged");
  if (r.eval.G_morph_ref > 0)
  {
    // the two routes to Y*_energy on the same mesh (docs/fem-curved.md, "Two routes")
    r.morph_checked    = true;
    r.Y_morph          = c.scale * std::sqrt(r.E_prime * std::max(r.eval.G_morph, 0.0));
    r.Y_morph_ref      = r.Y_energy;
    r.morph_difference = r.Y_morph / r.Y_energy - 1;
    const double tol   = fp.real("front.morph_tolerance");
    r.morph_tolerance  = tol;
    if (std::abs(r.morph_difference) > tol)
      r.flags.push_back("energy_routes_disagree: Y*_energy of the morphed mesh " +
                        fixed4(r.Y_morph) + " differs by " +
                        std::to_string(100 * r.morph_difference) +
                        " % from the domain integral's " + fixed4(r.Y_energy) + " (tolerance " +
                        std::to_string(100 * tol) +
                        " %): the front's energy average is not resolved at this mesh");
    if (!r.eval.morph_converged)
      r.flags.push_back("solver_not_converged: a morphed solve");
  }
  // J = (K_I^2 + K_II^2)/E' + K_III^2/(2 mu) >= 0 for any linear elastic crack: a negative J
  // is a solve or a domain that cannot be trusted (the unpinned C-35 DEM front gave 9 of 22)
  int n_negative = 0;
  for (const auto& q : pts)
    n_negative += q.J_avg < 0 ? 1 : 0;
  if (n_negative > 0)
    r.flags.push_back("negative_J: " + std::to_string(n_negative) + " of " +
                      std::to_string(pts.size()) + " front points");
  for (const auto& f : r.flags)
    log::warning("front " + name + ": " + f);
  r.wall_s = seconds_since(t0);
  log::info("front " + name + " (" + meshes::to_string(r.model) + " model): Y*_G = " +
            std::to_string(r.Y_energy) + ", area " + std::to_string(r.area_ligament * 1e6) +
            " mm^2, " + std::to_string(r.eval.stats.n_dofs) + " DoFs, " +
            std::to_string(r.wall_s) + " s");
  return r;
}

Point2 extend_to_notch_edge(const meshes::ChevronGeometry& g, const Point2& from, const Point2& through)
{
  // phi > 0 inside the notch (x below the saw-cut edge), < 0 in the ligament
  const auto   phi = [&](const Point2& p) { return g.notch_half_length(p[1]) - p[0]; };
  const double dx = through[0] - from[0], dz = through[1] - from[1];
  const auto   at = [&](double t) { return Point2{from[0] + t * dx, from[1] + t * dz}; };
  if (!(phi(from) < 0))
    throw GeometryError("front: point (" + std::to_string(from[0] * 1e3) + ", " +
                        std::to_string(from[1] * 1e3) +
                        ") mm next to the end is not inside the ligament");
  double t_hi = 1;
  while (phi(at(t_hi)) < 0)
  {
    t_hi *= 1.5;
    if (std::abs(at(t_hi)[1]) >= 0.5 * g.B || t_hi > 1e3)
      throw GeometryError("front: the end segment does not reach the saw-cut edge inside the "
                          "faces |z| < B/2");
  }
  double t_lo = 0;
  for (int i = 0; i < 80; ++i)
  {
    const double t = 0.5 * (t_lo + t_hi);
    (phi(at(t)) < 0 ? t_lo : t_hi) = t;
  }
  return at(0.5 * (t_lo + t_hi));
}

nlohmann::json to_json(const CurvedFrontResult& r)
{
  nlohmann::json j = {{"name", r.name},
                      {"source", r.source},
                      {"model", meshes::to_string(r.model)},
                      {"symmetrised", r.symmetrised},
                      {"straight_mesh", r.straight_mesh},
                      {"asymmetry_m", r.asymmetry},
                      {"area_ligament_m2", r.area_ligament},
                      {"alpha_equivalent", r.alpha_equivalent},
                      {"Y_energy", r.Y_energy},
                      {"Y_mid", r.Y_mid},
                      {"Y_meanK", r.Y_meanK},
                      {"second_route",
                       r.morph_checked
                         ? nlohmann::json{{"method",
                                           "same mesh morphed by +-delta along the front's "
                                           "in-plane normal, the ends sliding along the saw-cut "
                                           "edge; G_avg = -dPi/dA with dA the swept area (Parks "
                                           "1974)"},
                                          {"G_morph_J_per_m2", r.eval.G_morph},
                                          {"G_avg_domain_integral_J_per_m2", r.eval.G_morph_ref},
                                          {"Y_energy_morph", r.Y_morph},
                                          {"Y_energy_domain_integral", r.Y_morph_ref},
                                          {"difference", r.morph_difference},
                                          {"tolerance", r.morph_tolerance},
                                          {"vertices_moved", r.eval.morph_moved},
                                          {"wall_s", r.eval.t_morph}}
                         : nlohmann::json()},
                      {"K_mean_Pa_sqrt_m", r.K_mean},
                      {"K_nonuniformity", r.K_nonuniformity},
                      {"G_avg_J_per_m2", r.G_avg},
                      {"front_length_model_m", r.length},
                      {"strain_energy_model_J", r.eval.U_model},
                      {"P_N", r.P},
                      {"dofs", r.eval.stats.n_dofs},
                      {"iterations", r.eval.stats.iterations},
                      {"converged", r.eval.stats.converged},
                      {"flags", r.flags},
                      {"wall_s",
                       {{"total", r.wall_s},
                        {"mesh", r.eval.t_mesh},
                        {"read", r.eval.stats.t_read},
                        {"setup", r.eval.stats.t_setup},
                        {"assembly", r.eval.stats.t_assemble},
                        {"amg_setup", r.eval.stats.t_precondition},
                        {"solve", r.eval.stats.t_solve}}}};
  for (const auto& p : r.front)
    j["front_x_z_m"].push_back({p[0], p[1]});
  return j;
}

std::string front_K_csv(const std::vector<CurvedFrontResult>& rs, double scale)
{
  std::ostringstream os;
  os.precision(10);
  os << "front,point,x_m,z_m,s_m,J_J_per_m2,K_J_Pa_sqrt_m,K_I_Pa_sqrt_m,Ystar_local,ring_spread,"
        "end_point,on_free_surface,rings_disagree\n";
  for (const auto& r : rs)
    for (std::size_t i = 0; i < r.eval.points.size(); ++i)
    {
      const auto& f = r.eval.points[i];
      os << r.name << "," << i << "," << f.x[0] << "," << f.x[2] << "," << f.s << "," << f.J_avg
         << "," << f.K_J << "," << f.K_I_avg << "," << scale * f.K_J << "," << f.ring_spread << ","
         << f.end_point << "," << f.on_free_surface << "," << f.rings_disagree << "\n";
    }
  return os.str();
}
} // namespace ccnbd::fem
