// Y*_min,iso on a budget (isok.hpp, isok_ymin_near): the iso-K iteration of isok.cpp at a few
// crack areas around the STCA's alpha_m (the iso-K minimum of C-8 lies 0.002 from it,
// docs/fem-curved.md), the minimum fitted as for the STCA (ystar.hpp fit_minimum: least-squares
// quadratic over the equivalent alpha). Each area starts from the nearest converged front
// scaled to the new ligament width and shifted to the new area.
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/format.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/fem/isok.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <sstream>

namespace ccnbd::fem
{
namespace
{
} // namespace

IsoKBudgetResult isok_ymin_near(const CurvedFrontSetup& c,
                                double                  alpha_m,
                                const IsoKOptions&      o,
                                const IsoKBudget&       b)
{
  const auto    t0 = std::chrono::steady_clock::now();
  const clock_t c0 = std::clock();
  const auto&   g  = c.geometry;
  const double  al0 = g.a0 / g.R, al1 = g.a1 / g.R;
  const double  lo = al0 + b.margin * (al1 - al0), hi = al1 - b.margin * (al1 - al0);
  if (!(alpha_m > al0 && alpha_m < al1))
    throw InputError("iso-K budget: alpha_m = " + format_g(alpha_m, 4) + " must lie in (alpha0, alpha1) = (" +
                     format_g(al0, 4) + ", " + format_g(al1, 4) + ")");
  if (b.n_areas < 3 || b.max_areas < b.n_areas || !(b.half_width > 0))
    throw InputError("iso-K budget: n_areas = " + std::to_string(b.n_areas) + ", max_areas = " +
                     std::to_string(b.max_areas) + ", half_width = " + format_g(b.half_width, 4) +
                     " (valid: 3 <= n_areas <= max_areas, half_width > 0)");
  const double step = 2 * b.half_width / (b.n_areas - 1);
  // as compute_isok_family: the fit of degree d needs d + 2 interior points
  CurvedFrontSetup cs  = c;
  const long       np0 = cs.fem_params.integer("front.min_points");
  cs.fem_params.set("front.min_points", std::to_string(std::max<long>(np0, o.fit_degree + 3)));
  auto       last = std::make_shared<CurvedFrontResult>();
  const auto prob = ccnbd_isok_problem(cs, last);

  IsoKBudgetResult out;
  const auto       solve = [&](double alpha, const std::vector<Point2>& start)
  {
    const double        a = alpha * g.R, zb = g.ligament_half_width(a);
    std::vector<Point2> straight;
    for (int i = 0; i < o.nodes; ++i)
      straight.push_back({a, zb * i / (o.nodes - 1.0)});
    std::ostringstream name;
    name << "isokb_alpha_" << std::fixed << std::setprecision(4) << alpha;
    IsoKFamilyMember m;
    m.alpha_equivalent = alpha;
    m.front  = relax_iso_k(prob, start.empty() ? straight : start, g.ligament_area(a), o, name.str());
    m.result = *last;
    out.solves += m.front.iterations;
    if (!m.front.converged)
    {
      ++out.not_converged;
      out.flags.push_back("not_converged: alpha_eq " + format_g(alpha, 4) + " after " +
                          std::to_string(m.front.iterations) + " solves, residual " +
                          format_g(100 * m.front.residual_fit, 3) + " % (tolerance " +
                          format_g(100 * o.tolerance, 3) + " %)");
    }
    for (const auto& f : m.result.flags)
      out.flags.push_back("alpha_eq " + format_g(alpha, 4) + ": " + f);
    return m;
  };
  // a neighbour's front as the start: its shape scaled onto the new straight front
  // (scaled_front_start); shifting the neighbour itself to a smaller area pushes the node next
  // to the end into the notch
  const auto scaled = [&](const std::vector<Point2>& prev, double alpha)
  { return scaled_front_start(g, prev, alpha); };
  // the middle area first (from the straight front), then outwards from the nearest front
  std::vector<double> alphas;
  for (int i = 0; i < b.n_areas; ++i)
    alphas.push_back(std::clamp(alpha_m - b.half_width + i * step, lo, hi));
  alphas.erase(std::unique(alphas.begin(), alphas.end()), alphas.end());
  const std::size_t mid = alphas.size() / 2;
  out.members.push_back(solve(alphas[mid], {}));
  for (std::size_t k = mid + 1; k < alphas.size(); ++k)
    out.members.push_back(solve(alphas[k], scaled(out.members.back().front.nodes, alphas[k])));
  for (std::size_t k = mid; k-- > 0;)
    out.members.insert(out.members.begin(),
                       solve(alphas[k], scaled(out.members.front().front.nodes, alphas[k])));
  // while the smallest Y* is at an end, add one area beyond it (up to max_areas)
  FittedMinimum fm;
  for (;;)
  {
    std::vector<double> al, y;
    for (const auto& m : out.members)
      al.push_back(m.alpha_equivalent), y.push_back(m.result.Y_energy);
    fm = fit_minimum(al, y, "iso-K energy");
    if (fm.interior || int(out.members.size()) >= b.max_areas)
      break;
    const bool   low  = y.front() <= y.back();
    const double next = low ? al.front() - step : al.back() + step;
    if (!(next > lo && next < hi))
      break;
    if (low)
      out.members.insert(out.members.begin(), solve(next, scaled(out.members.front().front.nodes, next)));
    else
      out.members.push_back(solve(next, scaled(out.members.back().front.nodes, next)));
  }
  out.ymin     = fm.ymin;
  out.alpha_eq = fm.alpha_m;
  out.fitted   = fm.interior;
  out.area     = fm.alpha_m > 0 ? g.ligament_area(std::min(fm.alpha_m, al1) * g.R) : 0.0;
  if (!fm.interior)
    out.flags.push_back("minimum_at_end: the smallest Y* is at alpha_eq " + format_g(fm.alpha_m, 4) +
                        ", an end of the sampled range (not a fitted minimum)");
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cpu_s  = double(std::clock() - c0) / CLOCKS_PER_SEC;
  log::info("iso-K budget: Y*_min,iso " + format_g(out.ymin, 6) + " at alpha_eq " + format_g(out.alpha_eq, 4) +
            " (STCA alpha_m " + format_g(alpha_m, 4) + "), " + std::to_string(out.members.size()) +
            " areas, " + std::to_string(out.solves) + " solves, " + format_g(out.cpu_s, 3) + " s CPU");
  return out;
}

nlohmann::json to_json(const IsoKBudgetResult& r)
{
  nlohmann::json j = {{"ymin", r.ymin},
                      {"alpha_equivalent_m", r.alpha_eq},
                      {"area_m2", r.area},
                      {"fitted", r.fitted},
                      {"flags", r.flags},
                      {"solves", r.solves},
                      {"not_converged", r.not_converged},
                      {"wall_s", r.wall_s},
                      {"cpu_s", r.cpu_s}};
  for (const auto& m : r.members)
    j["fronts"].push_back({{"alpha_equivalent", m.alpha_equivalent},
                           {"Y_energy", m.result.Y_energy},
                           {"Y_mid", m.result.Y_mid},
                           {"iteration", to_json(m.front)}});
  return j;
}
} // namespace ccnbd::fem
