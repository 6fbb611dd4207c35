// The iso-K crack front (issue 7, item 3): the front along which K is uniform, the shape that
// LEFM says a planar crack grows to, computed by FEM alone. At a prescribed crack area the front
// nodes are moved along the in-plane front normal by
//   delta_i = gain * (4 L / pi) * w(u_i) / n + s,   w = smooth fit of (K(s)/K_int)^n - 1,
// with s the uniform shift that keeps the area, and the model is remeshed and solved again,
// until max |K_fit/K_int - 1| over the interior front points is below the tolerance. K_int is
// the mean K over those points: an end on the saw-cut edge is left out of both (its K belongs
// to the corner where the front meets the notch edge, not to the shape of the front). The gain
// 4L/pi is the Newton step of the longest front mode of a half-plane crack (Rice 1985,
// J. Appl. Mech. 52, 571: dK/K = -|k| da / 2 for a front wavenumber k, lowest k = pi/(2L) for a
// front of length L with one symmetric and one free end); w is a least-squares polynomial in
// the normalised arc length (degree isok.fit_degree), which filters the point-to-point noise of
// the domain integrals (shorter modes would be amplified by the Newton gain).
// A family over a sequence of crack areas gives Y*(area) of the iso-K fronts and Y*_min,iso.
#pragma once

#include "ccnbd/fem/curved_front.hpp"
#include "ccnbd/fem/ystar.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ccnbd::fem
{
struct IsoKOptions
{
  double exponent       = 2;    ///< n in (K/K_mean)^n
  double gain           = 0.5;  ///< fraction of the Newton step of the longest mode
  int    max_iterations = 6;    ///< FEM solves per crack area
  double tolerance      = 0.01; ///< max |K_fit/K_int - 1| over interior points for convergence
  int    fit_degree     = 2;    ///< polynomial degree of the smoothed K(s)
  int    nodes          = 9;    ///< front polyline nodes (equally spaced in arc length)
};

/// K along a front as one FEM evaluation sees it.
struct KProfile
{
  std::vector<Point2> x;   ///< domain-integral points (x, z) [m]
  std::vector<double> K;   ///< K_J at each point [Pa m^0.5]
  std::vector<bool>   end; ///< end points (excluded from the fit and the residual)
  double              K_mean = 0;
};

/// What the iteration needs to know of a specimen: K of a front, the crack area of a front and
/// the constraint that puts the end nodes back on their boundary curves.
struct IsoKProblem
{
  std::function<KProfile(const std::vector<Point2>& nodes, const std::string& name)> evaluate;
  std::function<double(const std::vector<Point2>& nodes)>                            area;
  std::function<void(std::vector<Point2>& nodes)>                                    constrain;
  /// Unit vectors along which the nodes move (shape update and area shift); empty: the in-plane
  /// front normals (the penny crack). The CCNBD moves them along x, the cracking direction:
  /// shifting a polyline along its normals by more than its radius of curvature folds it, and
  /// a shift of a few mm from one area to the next puts waves into a front with kinks.
  std::function<std::vector<Point2>(const std::vector<Point2>& nodes)>               directions;
};

struct IsoKIteration
{
  int                 iteration = 0;
  double              area = 0, K_mean = 0;
  double              residual_fit = 0, residual_raw = 0; ///< max |K/K_interior - 1| (fit, points)
  std::vector<Point2> nodes;
  double              K_interior = 0; ///< mean K over the interior points, the reference [Pa m^0.5]
};

struct IsoKFront
{
  double                     target_area = 0, area = 0;
  std::vector<Point2>        nodes;      ///< the last front evaluated
  std::vector<IsoKIteration> history;    ///< one per FEM solve
  int                        iterations = 0;
  double                     residual_fit = 0, residual_raw = 0;
  bool                       converged = false;
  bool                       stalled   = false; ///< stopped: residual did not fall for 2 steps
  KProfile                   profile;    ///< K along `nodes`
};

/// Moves every node along the front normal by s so that area(nodes) = A (bisection on s). A
/// trial shift whose constraint throws GeometryError is halved towards the last good one; an
/// area that cannot be reached is an InputError ("cannot reach the crack area").
std::vector<Point2>
shift_to_area(const IsoKProblem& p, const std::vector<Point2>& nodes, double A, double s_scale);
/// The polyline resampled at n nodes equally spaced in arc length (ends kept).
std::vector<Point2> resample_nodes(const std::vector<Point2>& nodes, int n);

/// Relaxes `start` (any front) at crack area `target_area` towards uniform K.
IsoKFront relax_iso_k(const IsoKProblem&         p,
                      const std::vector<Point2>& start,
                      double                     target_area,
                      const IsoKOptions&         o,
                      const std::string&         name);

// ---- the CCNBD specimen (1/8 model: fronts symmetric about z = 0) ----------------------------

/// Iteration options from a parameter set with section "isok" (isok_parameters()).
ParameterSet isok_parameters(); ///< curved_front_parameters() plus section isok
IsoKOptions  isok_options(const ParameterSet& p);

struct IsoKFamilyMember
{
  double            alpha_equivalent = 0; ///< straight front of the same area: a/R
  IsoKFront         front;
  CurvedFrontResult result;               ///< the last solve (Y*, K along the front)
  CurvedFrontResult stca;                 ///< the straight front of the same area, same mesh level
};

struct IsoKFamily
{
  std::vector<IsoKFamilyMember> members;
  FittedMinimum                 iso_min, stca_min; ///< over alpha_equivalent (ystar.hpp fit)
  double                        area_at_iso_min = 0; ///< ligament area of the iso-K minimum [m^2]
  int                           solves = 0, not_converged = 0;
  double                        wall_s = 0;
  /// areas whose iso-K front could not be reached (alpha, why): left out of the fit and flagged;
  /// the family fails only when skipped areas leave fewer than min(3, requested) (short chevron
  /// ligaments, issue 27)
  std::vector<std::pair<double, std::string>> skipped;

  /// The member of the smallest Y*_energy, the family's critical front (the first on a tie);
  /// the family must have a member.
  std::size_t lowest_member() const
  {
    std::size_t best = 0;
    for (std::size_t k = 0; k < members.size(); ++k)
      if (members[k].result.Y_energy < members[best].result.Y_energy)
        best = k;
    return best;
  }
};

/// The K-problem of the CCNBD 1/8 model (nodes from z = 0 to the upper saw-cut edge);
/// `last` receives the result of every solve.
IsoKProblem ccnbd_isok_problem(const CurvedFrontSetup& setup,
                               std::shared_ptr<CurvedFrontResult> last);

/// A 1/8-model front (z = 0 to the saw-cut edge) as the start at another alpha (a/R),
/// re-parameterised on the new ligament: its shape relative to its end on the saw-cut edge,
/// scaled by k = zb(a)/zb(a_prev) (a_prev: the straight front of the same area as `prev`) and
/// hung from the saw-cut edge at z = k z_end, so its end lies on the edge (isok.cpp).
std::vector<Point2>
scaled_front_start(const meshes::ChevronGeometry& g, const std::vector<Point2>& prev, double alpha);

/// The iso-K family at the crack areas of straight fronts at `alphas` (a/R, increasing): the
/// first starts from the straight front, each next one from the previous iso-K front
/// re-parameterised on the new ligament (scaled_front_start) and shifted to the new area.
/// with_stca: also the straight front of each area (the STCA on the same mesh).
IsoKFamily compute_isok_family(const CurvedFrontSetup&    setup,
                               const IsoKOptions&         o,
                               const std::vector<double>& alphas,
                               bool                       with_stca);

/// Y*_min,iso on a budget (isok_budget.cpp), for the report: iso-K fronts at a few crack areas
/// bracketing the STCA's alpha_m, each started from the neighbouring converged front.
struct IsoKBudget
{
  int    n_areas    = 3;    ///< first areas: alpha_m - half_width, alpha_m, alpha_m + half_width
  double half_width = 0.06; ///< [a/R]
  int    max_areas  = 5;    ///< one more area beyond an end is added while the minimum is there
  double margin     = 0.05; ///< areas kept within (alpha0, alpha1) by this fraction of the range
};
struct IsoKBudgetResult
{
  double                        ymin = 0;     ///< fitted Y*_min,iso (energy average)
  double                        alpha_eq = 0; ///< equivalent alpha (straight front, same area)
  double                        area = 0;     ///< ligament area at the minimum [m^2]
  bool                          fitted = false; ///< a quadratic minimum inside the sampled range
  std::vector<IsoKFamilyMember> members;      ///< fronts in alpha order (nodes, K, Y*, history)
  std::vector<std::string>      flags;        ///< not converged, minimum at an end, solver flags
  int                           solves = 0, not_converged = 0;
  double                        wall_s = 0, cpu_s = 0; ///< process CPU time of the call [s]
};
/// Throws InputError when alpha_m_stca is not inside (alpha0, alpha1) of the specimen.
IsoKBudgetResult isok_ymin_near(const CurvedFrontSetup& setup,
                                double                  alpha_m_stca,
                                const IsoKOptions&      o,
                                const IsoKBudget&       b = {});

nlohmann::json to_json(const IsoKFront& f);
nlohmann::json to_json(const IsoKFamily& f);
nlohmann::json to_json(const IsoKBudgetResult& r);
} // namespace ccnbd::fem
