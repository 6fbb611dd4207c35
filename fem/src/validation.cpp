// Validation cases with closed-form answers (validation.hpp). Every reference value is a formula
// with its source; every tolerance is stated with the case.
#include "ccnbd/fem/validation.hpp"

#include "ccnbd/core/format.hpp"
#include "ccnbd/fem/domain_integral.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/meshes/validation_meshes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace ccnbd::fem
{
namespace
{
double level_factor(int level)
{
  static const double f[] = {1.0, 1.6, 2.5}; // mesh density relative to level 0
  return f[std::clamp(level, 0, 2)];
}

std::string path_in(const std::string& dir, const std::string& name)
{
  std::filesystem::create_directories(dir);
  return (std::filesystem::path(dir) / name).string();
}

ValidationCase make_case(const std::string& name,
                         const std::string& ref,
                         double             computed,
                         double             expected,
                         double             error,
                         double             tol)
{
  ValidationCase c;
  c.name      = name;
  c.reference = ref;
  c.computed  = computed;
  c.expected  = expected;
  c.error     = error;
  c.tolerance = tol;
  c.pass      = std::abs(error) <= tol;
  return c;
}

struct EdgeRun
{
  double      U = 0, K_J_mid = 0, K_I_mid = 0, int_J = 0, spread = 0;
  std::size_t n_dofs = 0;
};

// Edge crack in a plane-strain plate under tension sigma (validation_meshes.hpp).
EdgeRun
run_edge(const meshes::EdgeCrackSpec& s, const Material& m, double sigma, const std::string& msh)
{
  const auto   info  = meshes::make_edge_crack_mesh(s, msh, 9);
  const auto   front = resample_polyline(info.fronts[0], front_point_count(s.t, s.h_front));
  ElasticModel model(msh, 2, 0);
  model.add_point_constraint({{s.W, 0.0, 0.0}, 0}); // x-translation; the load has no x-resultant
  Load load;
  load.pressure = -sigma;
  model.solve(m, load);
  FrontOptions fo;
  fo.points      = front;
  fo.rings       = default_rings(0.08 * s.a);
  const auto res = domain_integrals(model, m, fo);
  EdgeRun    r;
  r.U             = model.strain_energy();
  const auto& mid = res.points[res.points.size() / 2];
  r.K_J_mid       = mid.K_J;
  r.K_I_mid       = mid.K_I_avg;
  r.int_J         = res.integrated_J.back();
  r.spread        = mid.ring_spread;
  r.n_dofs        = model.stats().n_dofs;
  return r;
}
} // namespace

// Penny crack: K_I = 2 sigma sqrt(a/pi) (Sneddon 1946; Tada, Paris & Irwin 2000, p. 26.2).
std::vector<ValidationCase> validate_penny(int level, const std::string& dir)
{
  const auto             t0 = std::chrono::steady_clock::now();
  meshes::PennyCrackSpec s;
  s.h_front              = s.a / (16 * level_factor(level));
  s.h_global             = s.Rc / 8;
  const int      n_front = front_point_count(0.5 * M_PI * s.a, s.h_front); // spacing >= 3 h
  const double   ringc   = 0.08;
  const auto     info    = meshes::make_penny_crack_mesh(s, path_in(dir, "penny.msh"), n_front);
  const Material m{10e9, 0.25};
  const double   sigma = 1e6;
  ElasticModel   model(info.msh_path, 2, 0);
  Load           load;
  load.pressure = -sigma;
  model.solve(m, load);
  FrontOptions fo;
  fo.points        = info.fronts[0];
  fo.rings         = default_rings(ringc * s.a);
  const auto   res = domain_integrals(model, m, fo);
  const double K   = 2 * sigma * std::sqrt(s.a / M_PI);
  double       eJ = 0, eI = 0, kJ = 0, kI = 0, spread = 0;
  for (const auto& p : res.points)
  {
    if (std::abs(p.K_J / K - 1) >= std::abs(eJ))
      eJ = p.K_J / K - 1, kJ = p.K_J;
    if (std::abs(p.K_I_avg / K - 1) >= std::abs(eI))
      eI = p.K_I_avg / K - 1, kI = p.K_I_avg;
    spread = std::max(spread, p.ring_spread);
  }
  const std::string ref = "K = 2 sigma sqrt(a/pi) (Sneddon 1946)";
  auto cJ = make_case("penny crack, K from J (worst of " + std::to_string(res.points.size()) +
                          " front points)",
                      ref,
                      kJ,
                      K,
                      eJ,
                      0.01);
  // The auxiliary field is the straight-front Williams field: on a curved front it misses terms
  // of order r/rho (front radius rho), so the interaction integral gets a looser tolerance.
  auto cI =
      make_case("penny crack, K_I from interaction integral (worst point)", ref, kI, K, eI, 0.02);
  for (auto* c : {&cJ, &cI})
  {
    c->n_dofs = model.stats().n_dofs;
    c->wall_s = seconds_since(t0);
    c->detail = "ring spread of J <= " + format_g(100 * spread, 2) + " %; a/Rc = " + format_g(s.a / s.Rc, 4);
  }
  return {cJ, cI};
}

// Edge crack: K_I = sigma sqrt(pi a) F(a/W), Tada et al. 2000, p. 2.11 (0.5 % for a/W <= 0.6).
std::vector<ValidationCase> validate_edge_crack(int level, const std::string& dir)
{
  const auto            t0 = std::chrono::steady_clock::now();
  meshes::EdgeCrackSpec s;
  s.h_front  = s.a / (8 * level_factor(level));
  s.h_global = s.W / 4;
  const Material    m{10e9, 0.25};
  const double      sigma = 1e6;
  const auto        r     = run_edge(s, m, sigma, path_in(dir, "edge.msh"));
  const double      K   = sigma * std::sqrt(M_PI * s.a) * meshes::tada_edge_crack_factor(s.a / s.W);
  const std::string ref = "K = sigma sqrt(pi a) F(a/W), Tada (2000) p. 2.11, a/W = 0.3";
  auto              cJ  = make_case("edge crack (plane strain), mid-thickness K from J",
                      ref,
                      r.K_J_mid,
                      K,
                      r.K_J_mid / K - 1,
                      0.015);
  auto              cI  = make_case("edge crack (plane strain), mid-thickness K_I (interaction)",
                      ref,
                      r.K_I_mid,
                      K,
                      r.K_I_mid / K - 1,
                      0.015);
  for (auto* c : {&cJ, &cI})
  {
    c->n_dofs = r.n_dofs;
    c->wall_s = seconds_since(t0);
    c->detail = "ring spread " + format_g(100 * r.spread, 2) + " %";
  }
  return {cJ, cI};
}

// Cracked Brazilian disc, small-crack limit K -> sigma_t sqrt(pi a), sigma_t = 2P/(pi D B)
// (Atkinson, Smelser & Sanchez, Int. J. Fract. 18 (1982) 279). At a/R = 0.1 the exact factor
// exceeds 1 by about 1 % and the finite load strip lowers sigma_t by < 0.1 %: tolerance 2 %.
std::vector<ValidationCase> validate_brazilian(int level, const std::string& dir)
{
  const auto                 t0 = std::chrono::steady_clock::now();
  meshes::BrazilianCrackSpec s;
  s.h_front           = s.a / (6 * level_factor(level));
  s.h_global          = s.R / 5;
  const auto     info = meshes::make_brazilian_crack_mesh(s, path_in(dir, "brazilian.msh"), 9);
  const Material m{10e9, 0.25};
  const double   P = 10e3; // N, whole disc
  ElasticModel   model(info.msh_path, 2, 0);
  Load           load;
  load.profile    = Load::Profile::hertz;
  load.force      = P / 4; // 1/8 model: a quarter of the platen force acts on the patch
  load.half_width = s.patch_half_width;
  model.solve(m, load);
  FrontOptions fo;
  fo.points = resample_polyline(info.fronts[0], front_point_count(0.5 * s.B, s.h_front));
  fo.rings  = default_rings(0.08 * s.a);
  const auto        res = domain_integrals(model, m, fo);
  const auto&       mid = res.points[res.points.size() / 2];
  const double      st  = 2 * P / (M_PI * 2 * s.R * s.B);
  const double      K   = st * std::sqrt(M_PI * s.a);
  const std::string ref = "K -> sigma_t sqrt(pi a), sigma_t = 2P/(pi D B), a/R = 0.1";
  auto              c   = make_case(
      "cracked Brazilian disc (plane strain), K from J", ref, mid.K_J, K, mid.K_J / K - 1, 0.02);
  c.n_dofs = model.stats().n_dofs;
  c.wall_s = seconds_since(t0);
  c.detail = "K_I (interaction) / reference = " + format_g(mid.K_I_avg / K, 5) + ", ring spread " +
             format_g(100 * mid.ring_spread, 2) + " %";
  return {c};
}

// Energy release rate from the compliance at fixed load: G = dU/dA with U the strain energy
// (Irwin-Kies; Anderson, Fracture Mechanics, Sect. 2.4). Half model: G t da = 2 dU_model.
std::vector<ValidationCase> validate_energy_and_scaling(int level, const std::string& dir)
{
  const auto            t0 = std::chrono::steady_clock::now();
  meshes::EdgeCrackSpec s;
  s.h_front  = s.a / (8 * level_factor(level));
  s.h_global = s.W / 4;
  const Material m{10e9, 0.25};
  const double   sigma = 1e6, da = 0.04 * s.a;
  const EdgeRun  mid = run_edge(s, m, sigma, path_in(dir, "edge_mid.msh"));
  auto           sm = s, sp = s;
  sm.a -= da;
  sp.a += da;
  const EdgeRun lo = run_edge(sm, m, sigma, path_in(dir, "edge_lo.msh"));
  const EdgeRun hi = run_edge(sp, m, sigma, path_in(dir, "edge_hi.msh"));
  const double  G  = 2 * (hi.U - lo.U) / (2 * da * s.t);
  auto cG   = make_case("edge crack: front-integrated J vs compliance G (2U/P^2 at a -+ 4 %)",
                      "G = dU/dA at fixed load (Irwin-Kies)",
                      mid.int_J / s.t,
                      G,
                      mid.int_J / (s.t * G) - 1,
                      0.01);
  cG.n_dofs = mid.n_dofs;
  cG.detail = "U(a-da) = " + format_g(lo.U, 8) + " J, U(a+da) = " + format_g(hi.U, 8) + " J";

  // Y* = K B sqrt(D)/P is independent of E and K is linear in the load
  const EdgeRun e2 = run_edge(s, Material{2 * m.E, m.nu}, sigma, path_in(dir, "edge_mid.msh"));
  const EdgeRun p3 = run_edge(s, m, 3 * sigma, path_in(dir, "edge_mid.msh"));
  auto          cE = make_case("K independent of E (E doubled)",
                      "exact",
                      e2.K_J_mid,
                      mid.K_J_mid,
                      e2.K_J_mid / mid.K_J_mid - 1,
                      1e-6);
  auto          cP = make_case("K proportional to the load (load x 3)",
                      "exact",
                      p3.K_J_mid,
                      3 * mid.K_J_mid,
                      p3.K_J_mid / (3 * mid.K_J_mid) - 1,
                      1e-6);
  for (auto* c : {&cG, &cE, &cP})
  {
    c->wall_s = seconds_since(t0);
    c->n_dofs = mid.n_dofs;
  }
  return {cG, cE, cP};
}

std::vector<ValidationCase> validate_all(int level, const std::string& dir)
{
  std::vector<ValidationCase> all;
  for (auto f :
       {validate_penny, validate_edge_crack, validate_brazilian, validate_energy_and_scaling})
  {
    auto v = f(level, dir);
    all.insert(all.end(), v.begin(), v.end());
  }
  return all;
}
} // namespace ccnbd::fem
