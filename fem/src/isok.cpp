// The iso-K front (isok.hpp): relaxation of a front towards uniform K at a fixed crack area,
// with remeshing at every step, and the family over a sequence of crack areas.
#include "ccnbd/fem/isok.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/lsq.hpp"
#include "ccnbd/core/log.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace ccnbd::fem
{
namespace
{
double length(const std::vector<Point2>& f)
{
  double L = 0;
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
    L += std::hypot(f[i + 1][0] - f[i][0], f[i + 1][1] - f[i][1]);
  return L;
}

/// In-plane unit normals (advance direction, away from the crack) at the nodes.
std::vector<Point2> normals(const std::vector<Point2>& f)
{
  std::vector<Point2> d(f.size());
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    const auto&  a  = f[i == 0 ? 0 : i - 1];
    const auto&  b  = f[i + 1 == f.size() ? i : i + 1];
    const double tx = b[0] - a[0], tz = b[1] - a[1], l = std::hypot(tx, tz);
    d[i]            = {tz / l, -tx / l};
  }
  return d;
}

/// The directions of motion of the nodes: the problem's, else the front normals.
std::vector<Point2> move_directions(const IsoKProblem& p, const std::vector<Point2>& f)
{
  return p.directions ? p.directions(f) : normals(f);
}

/// Normalised arc length of the point of polyline f nearest p.
double arc_position(const std::vector<Point2>& f, const Point2& p)
{
  double best = 1e300, u = 0, s = 0;
  for (std::size_t i = 0; i + 1 < f.size(); ++i)
  {
    const double dx = f[i + 1][0] - f[i][0], dz = f[i + 1][1] - f[i][1], l2 = dx * dx + dz * dz;
    const double t =
      std::clamp(l2 > 0 ? ((p[0] - f[i][0]) * dx + (p[1] - f[i][1]) * dz) / l2 : 0.0, 0.0, 1.0);
    const double d = std::hypot(p[0] - f[i][0] - t * dx, p[1] - f[i][1] - t * dz);
    if (d < best)
      best = d, u = s + t * std::sqrt(l2);
    s += std::sqrt(l2);
  }
  return s > 0 ? u / s : 0;
}

/// Least-squares polynomial of degree <= deg through (u, w); returns the coefficients (QR,
/// core/lsq.hpp).
std::vector<double> polyfit(const std::vector<double>& u, const std::vector<double>& w, int deg)
{
  return polyfit_qr(u, w, deg);
}

double polyval(const std::vector<double>& c, double u)
{
  double v = 0;
  for (std::size_t k = c.size(); k-- > 0;)
    v = v * u + c[k];
  return v;
}

} // namespace

std::vector<Point2> resample_nodes(const std::vector<Point2>& f, int n)
{
  const double        L = length(f);
  std::vector<Point2> out;
  std::size_t         i = 0;
  double              s = 0;
  for (int k = 0; k < n; ++k)
  {
    const double target = L * k / (n - 1.0);
    while (i + 2 < f.size() && s + std::hypot(f[i + 1][0] - f[i][0], f[i + 1][1] - f[i][1]) < target)
    {
      s += std::hypot(f[i + 1][0] - f[i][0], f[i + 1][1] - f[i][1]);
      ++i;
    }
    const double l = std::hypot(f[i + 1][0] - f[i][0], f[i + 1][1] - f[i][1]);
    const double t = l > 0 ? std::clamp((target - s) / l, 0.0, 1.0) : 0.0;
    out.push_back({f[i][0] + t * (f[i + 1][0] - f[i][0]), f[i][1] + t * (f[i + 1][1] - f[i][1])});
  }
  out.front() = f.front();
  out.back()  = f.back();
  return out;
}

std::vector<Point2>
shift_to_area(const IsoKProblem& p, const std::vector<Point2>& nodes, double A, double h)
{
  const auto d     = move_directions(p, nodes);
  const auto moved = [&](double s)
  {
    auto f = nodes;
    for (std::size_t i = 0; i < f.size(); ++i)
      f[i] = {f[i][0] + s * d[i][0], f[i][1] + s * d[i][1]};
    p.constrain(f);
    return f;
  };
  const auto area_at = [&](double s) { return p.area(moved(s)); };
  // area at a trial shift of the bracket search; false where the constraint cannot put the
  // shifted front's end back on its boundary (GeometryError: e.g. the CCNBD's end segment that
  // would reach the disc face before the saw-cut edge). The search then backs off towards the
  // last shift that worked instead of stopping (it used to stop the 6-area family at alpha 0.62).
  const auto try_area = [&](double s, double& a)
  {
    try
    {
      a = area_at(s);
      return true;
    }
    catch (const GeometryError&)
    {
      return false;
    }
  };
  const auto unreachable = [&](double s_last, const char* why)
  {
    return InputError("iso-K: cannot reach the crack area " + format_g(A * 1e6, 4) + " mm^2 by shifting the front (" +
                      why + "; last shift that worked " + format_g(s_last * 1e3, 4) + " mm, area there " +
                      format_g(s_last == 0 ? area_at(0) * 1e6 : area_at(s_last) * 1e6, 4) + " mm^2)");
  };
  // bracket [lo, hi] with area(lo) < A <= area(hi): trial shifts double from h (as before); a
  // trial that fails is halved towards the last good one
  const double a0  = area_at(0);
  const double sgn = a0 < A ? 1.0 : -1.0;
  double       good = 0, trial = sgn * h, a = a0;
  for (;;)
  {
    if (!try_area(trial, a))
    {
      trial = 0.5 * (good + trial);
      if (std::abs(trial - good) < 1e-6 * h)
        throw unreachable(good, "the constraint fails beyond it");
      continue;
    }
    if ((sgn > 0) == (a >= A))
      break;
    good  = trial;
    trial = 2 * trial;
    if (std::abs(trial) > 1e3 * h)
      throw unreachable(good, "more than 1000 start steps");
  }
  double lo = sgn > 0 ? good : trial, hi = sgn > 0 ? trial : good;
  for (int k = 0; k < 60; ++k)
  {
    const double m = 0.5 * (lo + hi);
    (area_at(m) < A ? lo : hi) = m;
  }
  return moved(0.5 * (lo + hi));
}

IsoKFront relax_iso_k(const IsoKProblem&         p,
                      const std::vector<Point2>& start,
                      double                     A,
                      const IsoKOptions&         o,
                      const std::string&         name)
{
  IsoKFront out;
  out.target_area = A;
  auto nodes      = resample_nodes(start, o.nodes);
  p.constrain(nodes);
  nodes = shift_to_area(p, nodes, A, 0.01 * length(nodes));
  for (int it = 1; it <= o.max_iterations; ++it)
  {
    const auto prof = p.evaluate(nodes, name + "_it" + std::to_string(it));
    // the reference is the mean K over the interior points (those of the fit), not K_mean of
    // the whole front: K at an end on the saw-cut edge (where the front meets the notch edge
    // at an angle) is 15-50 % above the rest and lifts the energy mean by 1.5-2 %, an offset
    // that no shape change at fixed area removes (a uniform shift is undone by the area)
    double k_sum = 0;
    int    k_n   = 0;
    for (std::size_t j = 0; j < prof.x.size(); ++j)
      if (!prof.end[j])
        k_sum += prof.K[j], ++k_n;
    if (k_n == 0)
      throw InputError("iso-K " + name + ": no interior front point (front too short)");
    const double        K_ref = k_sum / k_n;
    std::vector<double> u, w;
    double              r_raw = 0;
    for (std::size_t j = 0; j < prof.x.size(); ++j)
      if (!prof.end[j])
      {
        u.push_back(arc_position(nodes, prof.x[j]));
        w.push_back(std::pow(prof.K[j] / K_ref, o.exponent) - 1);
        r_raw = std::max(r_raw, std::abs(prof.K[j] / K_ref - 1));
      }
    const auto c     = polyfit(u, w, o.fit_degree);
    double     r_fit = 0;
    for (double uj : u)
      r_fit = std::max(r_fit,
                       std::abs(std::pow(std::max(1e-9, 1 + polyval(c, uj)), 1 / o.exponent) - 1));
    IsoKIteration rec{it, p.area(nodes), prof.K_mean, r_fit, r_raw, nodes, K_ref};
    out.history.push_back(rec);
    out.iterations   = it;
    out.nodes        = nodes;
    out.profile      = prof;
    out.area         = rec.area;
    out.residual_fit = r_fit;
    out.residual_raw = r_raw;
    log::info("iso-K " + name + ": iteration " + std::to_string(it) + ", area " +
              format_g(rec.area * 1e6, 4) + " mm^2, max |K_fit/K_interior - 1| = " + format_g(100 * r_fit, 3) +
              " %, points " + format_g(100 * r_raw, 3) + " %");
    if (r_fit <= o.tolerance)
    {
      out.converged = true;
      break;
    }
    if (it == o.max_iterations)
      break;
    if (it >= 3 && r_fit > 0.95 * out.history[it - 2].residual_fit &&
        r_fit > 0.95 * out.history[it - 3].residual_fit)
    {
      out.stalled = true; // two steps without progress: more solves would not help
      break;
    }
    const double L    = length(nodes);
    const auto   d    = move_directions(p, nodes);
    auto         next = nodes;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
      const double ui = double(i) / (nodes.size() - 1);
      const double di = o.gain * (4 * L / M_PI) * polyval(c, ui) / o.exponent;
      next[i]         = {nodes[i][0] + di * d[i][0], nodes[i][1] + di * d[i][1]};
    }
    p.constrain(next);
    next = resample_nodes(next, o.nodes);
    p.constrain(next);
    nodes = shift_to_area(p, next, A, 0.01 * L);
  }
  if (!out.converged)
    log::warning("iso-K " + name + ": not converged after " + std::to_string(out.iterations) +
                 " solves" + (out.stalled ? " (stalled)" : "") + "; residual non-uniformity of K " + format_g(100 * out.residual_fit, 3) +
                 " % (fit), " + format_g(100 * out.residual_raw, 3) + " % (points), tolerance " +
                 format_g(100 * o.tolerance, 3) + " %");
  return out;
}

ParameterSet isok_parameters()
{
  ParameterSet p = curved_front_parameters();
  // the iterations need the K profile only: the second route (two more solves) is for single fronts
  p.set("front.morph_check", "0", "isok_parameters");
  const IsoKOptions d;
  p.declare_real("isok.exponent", d.exponent, Range{0.5, 8, true, true}, "1",
                 "n: the front advances in proportion to (K/K_int)^n");
  p.declare_real("isok.gain", d.gain, Range{0.05, 2, true, true}, "1",
                 "fraction of the Newton step 4L/pi of the longest front mode (isok.hpp)");
  p.declare_integer("isok.max_iterations", d.max_iterations, Range::closed(1, 50),
                    "FEM solves per crack area; the front is flagged not converged after them");
  p.declare_real("isok.tolerance", d.tolerance, Range{1e-4, 0.5, true, true}, "1",
                 "convergence: max |K_fit/K_int - 1| over the interior front points (K_int: "
                 "their mean K; the end on the saw-cut edge is left out)");
  p.declare_integer("isok.fit_degree", d.fit_degree, Range::closed(0, 6),
                    "degree of the polynomial that smooths (K/K_int)^n - 1 along the front");
  p.declare_integer("isok.nodes", d.nodes, Range::closed(3, 60),
                    "front polyline nodes (1/8 model: z = 0 to the saw-cut edge)");
  p.declare_integer("isok.n_areas", 6, Range::closed(1, 40),
                    "crack areas of the family (straight-front alpha from isok.alpha_min to max)");
  p.declare_real("isok.alpha_min", 0.42, Range::open(0, 1), "1",
                 "first area: that of the straight front at this a/R");
  p.declare_real("isok.alpha_max", 0.62, Range::open(0, 1), "1",
                 "last area: that of the straight front at this a/R");
  return p;
}

IsoKOptions isok_options(const ParameterSet& p)
{
  IsoKOptions o;
  o.exponent       = p.real("isok.exponent");
  o.gain           = p.real("isok.gain");
  o.max_iterations = int(p.integer("isok.max_iterations"));
  o.tolerance      = p.real("isok.tolerance");
  o.fit_degree     = int(p.integer("isok.fit_degree"));
  o.nodes          = int(p.integer("isok.nodes"));
  return o;
}

IsoKProblem ccnbd_isok_problem(const CurvedFrontSetup& c, std::shared_ptr<CurvedFrontResult> last)
{
  IsoKProblem p;
  const auto  g = c.geometry;
  p.evaluate    = [&c, last](const std::vector<Point2>& nodes, const std::string& name)
  {
    *last = curved_front_ystar(c, nodes, name, "iso-K front " + name);
    KProfile k;
    for (const auto& q : last->eval.points)
    {
      k.x.push_back({q.x[0], q.x[2]});
      k.K.push_back(q.K_J);
      k.end.push_back(q.end_point);
    }
    k.K_mean = last->K_mean;
    return k;
  };
  p.area = [g](const std::vector<Point2>& nodes)
  {
    meshes::ClippedFront f{nodes};
    return cracked_ligament_area(g, meshes::Model::eighth, f);
  };
  p.directions = [](const std::vector<Point2>& f)
  { return std::vector<Point2>(f.size(), Point2{1.0, 0.0}); };
  p.constrain = [g](std::vector<Point2>& f)
  {
    f.front()[1] = 0;
    const auto n = f.size();
    f.back()     = extend_to_notch_edge(g, f[n - 2], f[n - 1]);
  };
  return p;
}

// The start front at a new crack area, re-parameterised on the new ligament: the previous
// front's shape relative to its end on the saw-cut edge, scaled by k = zb(a_new)/zb(a_prev)
// (zb the ligament half-width of the straight front, a_prev that of the previous front's area),
// hung from the new saw-cut edge at z = k z_end. Its end lies on the edge by construction and
// its area is within a few % of the target (C-8, the 0.58 iso-K front scaled to 0.42..0.64:
// 0.96..1.13 of it), so the shift that follows is a fraction of a mm. The first version scaled
// about the node at z = 0 (x - x(0), z times zb_new/z_end): at 0.62 that start lagged the area
// by 22 % and its end segment, shifted forward by 1.6 mm in the bracket search, passed the
// disc face before reaching the saw-cut edge (the 6-area family stopped there).
std::vector<Point2>
scaled_front_start(const meshes::ChevronGeometry& g, const std::vector<Point2>& prev, double alpha)
{
  if (prev.size() < 2)
    throw InputError("iso-K: the previous front has " + std::to_string(prev.size()) +
                     " nodes (at least 2 needed)");
  const double a      = alpha * g.R;
  const double A_prev = cracked_ligament_area(g, meshes::Model::eighth, meshes::ClippedFront{prev});
  const double a_prev = straight_length_for_area(g, A_prev);
  const double zb_old = g.ligament_half_width(std::min(a_prev, g.a1));
  const double k      = zb_old > 0 ? g.ligament_half_width(a) / zb_old : 1.0;
  const Point2 e      = prev.back();
  // the new end: on the saw-cut edge at z = k z_end (kept inside the faces)
  const double z_end = std::min(k * e[1], 0.5 * g.B);
  const double x_end = g.notch_half_length(z_end);
  std::vector<Point2> f;
  for (const auto& q : prev)
    f.push_back({x_end + k * (q[0] - e[0]), k * (q[1] - e[1]) + z_end});
  f.front()[1] = 0;
  return f;
}

IsoKFamily compute_isok_family(const CurvedFrontSetup&    c,
                               const IsoKOptions&         o,
                               const std::vector<double>& alphas,
                               bool                       with_stca)
{
  const auto t0   = std::chrono::steady_clock::now();
  IsoKFamily fam;
  auto       last = std::make_shared<CurvedFrontResult>();
  // the fit of degree d needs d + 2 interior points at least (one more for the end point),
  // even where the front is short and front_point_count would give fewer
  CurvedFrontSetup cs  = c;
  const long       np0 = cs.fem_params.integer("front.min_points");
  cs.fem_params.set("front.min_points", std::to_string(std::max<long>(np0, o.fit_degree + 3)));
  const auto prob = ccnbd_isok_problem(cs, last);
  const auto& g   = c.geometry;
  std::vector<Point2> prev;
  for (std::size_t k = 0; k < alphas.size(); ++k)
  {
    const double a = alphas[k] * g.R;
    if (!(a > g.a0 && a < g.a1))
      throw InputError("iso-K: alpha = " + format_g(alphas[k], 4) + " must lie in (alpha0, alpha1) = (" +
                       format_g(g.a0 / g.R, 4) + ", " + format_g(g.a1 / g.R, 4) + ")");
    const double        A = g.ligament_area(a);
    std::vector<Point2> straight;
    const double        zb = g.ligament_half_width(a);
    for (int i = 0; i < o.nodes; ++i)
      straight.push_back({a, zb * i / (o.nodes - 1.0)});
    std::ostringstream name;
    name << "isok_alpha_" << std::fixed << std::setprecision(4) << alphas[k];
    IsoKFamilyMember m;
    m.alpha_equivalent = alphas[k];
    // the previous front's shape scaled to the new ligament width (shifting it along x to the
    // new area tilted its end segment past the saw-cut edge at alpha 0.58 of the 6-area family)
    try
    {
      m.front = relax_iso_k(
        prob, prev.empty() ? straight : scaled_front_start(g, prev, alphas[k]), A, o, name.str());
    }
    catch (const InputError& e) // GeometryError too: this area cannot hold an iso-K front
    {
      if (prev.empty())
      {
        fam.skipped.push_back({alphas[k], e.what()});
        continue;
      }
      try // once more from the straight front instead of the previous area's shape
      {
        m.front = relax_iso_k(prob, straight, A, o, name.str() + "_straight_start");
      }
      catch (const InputError& e2)
      {
        fam.skipped.push_back({alphas[k], e2.what()});
        continue;
      }
    }
    m.result           = *last;
    fam.solves += m.front.iterations;
    if (!m.front.converged)
      ++fam.not_converged;
    prev = m.front.nodes;
    if (with_stca)
    {
      m.stca = curved_front_ystar(c, straight, name.str() + "_stca", "straight front");
      ++fam.solves;
    }
    fam.members.push_back(m);
  }
  // a family of 1 or 2 areas (tests, a cheap report level) is what was asked for; skipped
  // areas may not leave fewer than min(3, requested) for the fitted minimum
  if (fam.members.empty() ||
      (!fam.skipped.empty() && fam.members.size() < std::min<std::size_t>(3, alphas.size())))
  {
    std::string why;
    for (const auto& [a, w] : fam.skipped)
      why += "; alpha " + format_g(a, 4) + ": " + w;
    throw InputError("iso-K: " + std::to_string(fam.members.size()) + " of " +
                     std::to_string(alphas.size()) +
                     " areas reached, a fitted minimum needs " +
                     std::to_string(std::min<std::size_t>(3, alphas.size())) + why);
  }
  std::vector<double> al, yi, ys;
  for (const auto& m : fam.members)
  {
    al.push_back(m.alpha_equivalent);
    yi.push_back(m.result.Y_energy);
    ys.push_back(m.stca.Y_energy);
  }
  fam.iso_min         = fit_minimum(al, yi, "iso-K energy");
  fam.area_at_iso_min = g.ligament_area(fam.iso_min.alpha_m * g.R);
  if (with_stca)
    fam.stca_min = fit_minimum(al, ys, "STCA energy");
  fam.wall_s = seconds_since(t0);
  return fam;
}

nlohmann::json to_json(const IsoKFront& f)
{
  nlohmann::json j = {{"target_area_m2", f.target_area},
                      {"area_m2", f.area},
                      {"iterations", f.iterations},
                      {"converged", f.converged},
                      {"stalled", f.stalled},
                      {"residual_nonuniformity_fit", f.residual_fit},
                      {"residual_nonuniformity_points", f.residual_raw}};
  for (const auto& h : f.history)
    j["history"].push_back({{"iteration", h.iteration},
                            {"area_m2", h.area},
                            {"K_mean_Pa_sqrt_m", h.K_mean},
                            {"K_interior_mean_Pa_sqrt_m", h.K_interior},
                            {"residual_fit", h.residual_fit},
                            {"residual_points", h.residual_raw}});
  for (const auto& p : f.nodes)
    j["nodes_x_z_m"].push_back({p[0], p[1]});
  return j;
}

nlohmann::json to_json(const IsoKFamily& f)
{
  nlohmann::json j;
  for (const auto& m : f.members)
  {
    nlohmann::json e = {{"alpha_equivalent", m.alpha_equivalent},
                        {"iteration", to_json(m.front)},
                        {"Y_energy", m.result.Y_energy},
                        {"Y_mid", m.result.Y_mid},
                        {"K_nonuniformity_points", m.result.K_nonuniformity},
                        {"dofs", m.result.eval.stats.n_dofs}};
    if (m.stca.Y_energy > 0)
      e["stca"] = {{"Y_energy", m.stca.Y_energy},
                   {"Y_mid", m.stca.Y_mid},
                   {"K_nonuniformity_points", m.stca.K_nonuniformity}};
    j["family"].push_back(e);
  }
  j["iso_min"] = {{"ymin", f.iso_min.ymin},
                  {"alpha_equivalent_m", f.iso_min.alpha_m},
                  {"area_m2", f.area_at_iso_min},
                  {"fitted", f.iso_min.interior}};
  if (!f.stca_min.definition.empty())
    j["stca_min_same_mesh"] = {
      {"ymin", f.stca_min.ymin}, {"alpha_m", f.stca_min.alpha_m}, {"fitted", f.stca_min.interior}};
  j["solves"]        = f.solves;
  j["not_converged"] = f.not_converged;
  j["skipped_areas"] = nlohmann::json::array();
  for (const auto& [a, why] : f.skipped)
    j["skipped_areas"].push_back({{"alpha_equivalent", a}, {"why", why}});
  j["wall_s"]        = f.wall_s;
  return j;
}
} // namespace ccnbd::fem
