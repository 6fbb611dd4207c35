// Cohesive-crack model (issue 8): a symmetric half-space model whose crack plane y = 0 carries,
// on the ligament faces (tag 11), a traction-separation law t(delta) of the opening
// delta = 2 u_y (mirror symmetry: no interface elements). The bulk is linear isotropic
// elasticity (P1/P2 tets, deal.II 9.4); the load is a prescribed normal displacement of the load
// patch (tag 2), the reaction is P. Newton-Raphson with the consistent tangent; CG + Trilinos ML
// (six rigid-body modes); control by the load displacement or by a local opening (indirect
// displacement control, bordered Newton) for snap-back. Equations: docs/cohesive.md.
// The deal.II objects live behind a pointer (no deal.II in this header).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ccnbd::fem
{
enum class CohesiveLawKind
{
  bilinear,   ///< linear rise to sigma_t at delta_0, linear softening to 0 at delta_c
  exponential ///< t = sigma_t e (delta/d) exp(-delta/d), d = G_c/(e sigma_t)
};

/// Traction-separation law with irreversible damage (unloading to the origin).
/// Bilinear (Hillerborg-type, intrinsic): delta_c = 2 G_c / sigma_t, delta_0 = r delta_c,
/// penalty K0 = sigma_t/delta_0; compression (delta < 0) is a penalty K0 (no damage).
struct CohesiveLaw
{
  CohesiveLawKind kind         = CohesiveLawKind::bilinear;
  double          sigma_t      = 1e6; ///< tensile strength [Pa]
  double          G_c          = 100; ///< fracture energy [J/m^2]
  double          delta0_ratio = 0.01; ///< bilinear: delta_0/delta_c

  /// Opening at which the crack counts as formed (the front): 2 G_c/sigma_t for both laws (the
  /// exponential law has then dissipated 97 % of G_c) [m].
  double delta_c() const { return 2.0 * G_c / sigma_t; }
  double delta_0() const; ///< opening at peak traction [m]
  double K0() const;      ///< initial stiffness [Pa/m]

  struct State
  {
    double t  = 0; ///< traction [Pa]
    double dt = 0; ///< consistent tangent dt/ddelta [Pa/m]
  };
  /// Traction and tangent at opening delta with history kappa (max past opening); the caller
  /// updates kappa = max(kappa, delta) once the step has converged.
  State  traction(double delta, double kappa) const;
  /// The secant stiffness (1 - D) K0 at history kappa (always > 0 before full damage).
  double secant(double kappa) const;
  double damage(double kappa) const;      ///< D in [0, 1]: t = (1 - D) K0 delta on unloading
  double dissipation(double kappa) const; ///< dissipated energy per unit crack area [J/m^2]
  double recoverable(double delta, double kappa) const; ///< stored energy per unit area [J/m^2]
  /// Envelope traction T(delta) (monotonic loading).
  double envelope(double delta) const;
};

struct CohesiveSetup
{
  int    degree          = 2;  ///< P1 or P2 tets
  int    face_quadrature = 3;  ///< QGaussSimplex<2>(n) on the ligament faces (n = 1..6)
  int    load_component  = 0;  ///< displacement component prescribed on the load patch
  double load_sign       = -1; ///< u_c = load_sign * Delta on the load patch (-1: towards x = 0)
  /// Full-specimen values from the model: P = force_factor * reaction, displacement =
  /// displacement_factor * Delta, energies * energy_factor, areas * area_factor.
  double                force_factor = 1, displacement_factor = 1, energy_factor = 1,
                        area_factor  = 1;
  std::array<double, 3> control_point{}; ///< opening control / step measure: ligament node nearest
};

struct CohesiveControl
{
  enum class Mode
  {
    displacement, ///< prescribed load-patch displacement Delta
    opening       ///< prescribed opening at the control point (indirect displacement control)
  };
  Mode   mode              = Mode::displacement;
  /// first increment of the control opening / delta_c (opening mode); with step_tol = 0 the
  /// fixed target increment of the tip opening per step (both modes)
  double step_over_dc      = 0.02;
  /// adaptive steps (docs/cohesive.md Sect. 2): the next increment is scaled by
  /// sqrt(step_tol / e), e = |P_k - linear extrapolation from k-2, k-1| / P, within [0.5, 2];
  /// 0 = the fixed target increment step_over_dc
  double step_tol          = 0;
  double max_step_over_dc  = 0.2;  ///< adaptive steps: tip-opening increment cap / delta_c
  /// inexact Newton: CG to the relative tolerance max(cg_tol, min(cg_forcing, ||r||/ref));
  /// 0 = always cg_tol
  double cg_forcing        = 0;
  /// Newton starts each step from the secant extrapolation of the last converged step
  /// (u_k + (inc/inc_last)(u_k - u_{k-1})) instead of the last state with the new control
  bool   secant_predictor  = false;
  int    max_steps         = 400;
  double stop_fraction     = 0.5;  ///< stop once P < stop_fraction * P_max after the peak
  /// the (first) peak is confirmed once P < (1 - peak_drop) * the largest load so far; P_max is
  /// then frozen and the run stops if the load climbs above it again
  double peak_drop         = 0.01;
  double stop_after_peak   = 0;    ///< > 0: stop once P < (1 - this) P_max (inverse problem)
  double max_opening_over_dc = 50; ///< stop when the control opening exceeds this * delta_c
  int    max_newton        = 30;
  double newton_tol        = 1e-8; ///< ||r_free|| <= tol * max(||reaction||, ||f_cohesive||)
  int    max_cuts          = 6;    ///< step halvings before the scheme gives up
  double cg_tol            = 1e-10;
  int    rebuild_cg_iterations = 200; ///< rebuild the AMG when CG needs more than this
  double min_elements_per_zone = 3;   ///< warn/flag below this many node spacings per l_cz
};

/// One quadrature point of the ligament (for CSV output and crack fronts).
struct LigamentPoint
{
  double x = 0, z = 0, area = 0; ///< position [m], weight [m^2] (model)
  double opening = 0, kappa = 0, damage = 0;
};

struct CohesiveStep
{
  int    step = 0;
  double displacement = 0;  ///< full-specimen load-line displacement [m]
  double P = 0;             ///< full-specimen load [N]
  double control_opening = 0; ///< opening at the control point [m]
  double max_opening = 0;   ///< largest ligament opening [m]
  double W_ext = 0, U_elastic = 0, U_cohesive = 0, D_dissipated = 0; ///< full specimen [J]
  double balance_error = 0; ///< |W - U - Uc - D| / W (0 while W = 0)
  double cracked_area = 0;  ///< ligament area with opening >= delta_c (full specimen) [m^2]
  double process_zone_area = 0; ///< ligament area with 0 < D < 1 (full specimen) [m^2]
  int    newton_iterations = 0, cg_iterations = 0, cuts = 0;
  double h_zone_max = 0; ///< largest ligament face diameter in the process zone [m]
};

struct CohesiveResult
{
  std::vector<CohesiveStep> steps;
  double      P_max = 0, displacement_at_peak = 0; ///< largest sampled load [N], its displacement [m]
  int         peak_step = -1;
  bool        peak_passed = false; ///< the load fell by peak_drop after P_max (post-peak reached)
  bool        rise_after_peak = false; ///< the load climbed above P_max again after the peak
  double      P_global_max = 0;    ///< largest load of the whole run [N] (>= P_max)
  bool        completed   = false; ///< stopped by a stop rule, not by a failure
  std::string failure;             ///< empty, or why the scheme stopped (step, control, cause)
  std::vector<std::string> flags;  ///< warnings (coarse cohesive zone, cut steps, ...)
  double      l_cz = 0;            ///< E' G_c / sigma_t^2 [m]
  double      h_ligament_max = 0;  ///< largest ligament face diameter [m]
  double      min_elements_per_zone = 0; ///< l_cz p / h_zone_max (node spacings, p = degree), worst step
  std::size_t n_dofs = 0, n_cells = 0, n_ligament_faces = 0;
  double      wall_s = 0;
};

class CohesiveModel
{
public:
  /// Reads a gmsh mesh (mesh contract tags) with the stream reader.
  CohesiveModel(const std::string& msh_path, const CohesiveSetup& setup);
  /// A bar [0, w] x [0, L] x [0, w] of n_w x n_L x n_w hexes, each split into tets: y = 0 is the
  /// ligament (11), y = L the load patch (2), x = 0 symmetry_x (13), z = 0 symmetry_z (12); the
  /// others free. Under a prescribed u_y on y = L the state is uniaxial stress (exact in FE).
  static std::unique_ptr<CohesiveModel>
  bar(double L, double w, int n_L, int n_w, CohesiveSetup setup);
  ~CohesiveModel();
  CohesiveModel(const CohesiveModel&)            = delete;
  CohesiveModel& operator=(const CohesiveModel&) = delete;

  /// Runs the load history from the undeformed state (resets any previous state). `on_step` is
  /// called after every converged step (may be empty).
  CohesiveResult run(double E, double nu, const CohesiveLaw& law, const CohesiveControl& control,
                     const std::function<void(const CohesiveStep&)>& on_step = {});

  /// Ligament quadrature points of the current (last converged) state.
  std::vector<LigamentPoint> ligament_state() const;
  /// Total ligament area of the model [m^2].
  double ligament_area() const;
  /// Writes displacement and, per cell beside the ligament, the mean damage (VTU, atomic).
  void write_vtu(const std::string& path) const;

  struct Impl;

private:
  CohesiveModel();
  std::unique_ptr<Impl> impl_;
};
} // namespace ccnbd::fem
