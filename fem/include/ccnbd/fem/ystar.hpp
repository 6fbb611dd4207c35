// Y*(alpha) of a CCNBD specimen under the straight-through crack assumption (STCA), and Y*_min
// from a fitted minimum: Y* = K B sqrt(D) / P (ISRM 1995, Eq. 1: K_IC = P_max/(B sqrt(D)) Y*_min).
//
// At each crack length a = alpha R the 1/8 model (meshes/ccnbd_mesh.hpp) is solved with the
// diametral load as a Hertz pressure over the platen contact strip (contact.hpp), and the domain
// integrals give J(s), K_I(s) along the front x = a, 0 <= z <= b(a)/2. Three definitions:
//   energy   Y*_G    = (B sqrt(D)/P) sqrt(E' G_avg),  G_avg = int J ds / L (what compliance and
//                      slice-synthesis STCA calibrations mean; ../shared/notes/fem-methods.md s. 0)
//   mid      Y*_mid  = (B sqrt(D)/P) K_J(z = 0)        (mid-thickness, from J)
//   meanK    Y*_K    = (B sqrt(D)/P) mean_s K_I(s)     (interaction integral, length-weighted)
// plus the global check Y*_C from the compliance, G = (P^2/2) dC/dA = -dPi/dA at fixed load, on
// one mesh family (ystar.compliance = morph, the default): the mesh of each crack length morphed
// by +-delta along the crack, the whole front advancing and its ends sliding along the saw-cut
// edge; it equals int J ds / L up to discretisation (a test: within 0.5 % on C-8). The earlier
// definition (polyfit: a polynomial of U across the meshes of different crack lengths) is kept as
// an option; its mesh noise put it -20 % to +28 % off (issue 27).
// Optional check (ystar.morph_check): Y*_morph from G = -dPi/dA of a virtual crack extension by
// mesh morphing at fixed topology (Parks 1974; deLorenzi 1982), two extra solves per alpha.
#pragma once

#include "ccnbd/core/params.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/fem/contact.hpp"
#include "ccnbd/fem/domain_integral.hpp"
#include "ccnbd/fem/elasticity.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ccnbd::fem
{
/// The FEM parameters of `ccnbd ystar`, declared once: sections material, platen, load, ystar,
/// fem, rings.
ParameterSet ystar_parameters();
/// The mesh parameters (meshes::ccnbd_mesh_parameters) with the defaults of the Y* sweep:
/// h_front 0.5 mm, h_global 8 mm, the cheapest level of the C-8 mesh study within 0.5 % of the
/// finest (docs/fem-ystar.md, "Mesh study").
ParameterSet ystar_mesh_parameters();

/// The CG + AMG options (section fem of ystar_parameters()): the one solver of ccnbd ystar and of
/// the curved-front and iso-K models.
SolverOptions ystar_solver_options(const ParameterSet& fem_params);

struct AlphaPoint
{
  double      alpha = 0, a = 0, b = 0; ///< crack length ratio, a [m], ligament width b(a) [m]
  double      Y_energy = 0, Y_mid = 0, Y_meanK = 0, Y_compliance = 0; ///< 0: not available
  double      G_avg = 0, U_model = 0, int_J = 0;                      ///< [J/m^2], [J], [J/m]
  double      G_compliance = 0; ///< (P^2/2) dC/dA on this mesh, morphed (ystar.compliance) [J/m^2]
  double      ring_spread = 0;                                        ///< worst interior point [1]
  /// Optional (ystar.morph_check = 1): G from a same-topology virtual crack extension (mesh
  /// morphing, +-delta, outermost ring, q_t = sum c_i tent_i) and G_morph_ref, the domain
  /// integral with the same q (sum c_i J_i w_i / sum c_i w_i); 0 = not computed.
  double G_morph = 0, G_morph_ref = 0, Y_morph = 0, t_morph = 0; ///< [J/m^2], [1], [s]
  std::size_t n_dofs = 0, n_cells = 0;
  int         iterations = 0;
  bool        converged  = false;
  double      t_mesh = 0, t_read = 0, t_setup = 0, t_assemble = 0, t_precondition = 0, t_solve = 0,
         t_integrals = 0, t_total = 0; ///< wall seconds of the phases and of the whole solve
  bool                          amg_nodal = false; ///< ML aggregated the 3 DoFs of a node
  std::vector<FrontPointResult> front;
  std::vector<std::string>      flags; ///< e.g. "front_too_short", "rings_disagree"
};

struct FittedMinimum
{
  std::string definition;
  double      alpha_m = 0, ymin = 0;
  bool        interior = false; ///< the fitted vertex lies inside the sampled alpha range
};

struct YstarResult
{
  Specimen                   specimen;
  HertzContact               contact;
  double                     P = 0, E_prime = 0, nu = 0;
  double                     patch_half_width = 0; ///< used: Hertz b times load.patch_scale [m]
  std::vector<AlphaPoint>    curve;
  std::vector<FittedMinimum> minima;          ///< energy, mid, meanK
  std::string                parameters_text; ///< the used parameters (both sets)
  std::string                vtu_path;        ///< written at alpha_m (energy), if requested
  double                     wall_s = 0;
  double                     t_vtu  = 0; ///< the extra solve at alpha_m and the VTU [s]
  bool                       alpha_parallel = false; ///< MPI ranks solved different alphas
  std::string                compliance_mode = "morph"; ///< ystar.compliance
};

/// Runs the sweep. `workdir` receives the meshes; `vtu_path` ("" = none) the solution at alpha_m.
YstarResult compute_ystar(const Specimen&     s,
                          const ParameterSet& fem_params,
                          const ParameterSet& mesh_params,
                          const std::string&  workdir,
                          const std::string&  vtu_path = "");

/// Least-squares quadratic through the (up to) 5 points around the smallest sample; the vertex.
FittedMinimum fit_minimum(const std::vector<double>& alpha,
                          const std::vector<double>& y,
                          const std::string&         definition);

nlohmann::json to_json(const YstarResult& r);
/// front_K.csv: one row per (alpha, front point), units in the column names.
std::string front_csv(const YstarResult& r);
} // namespace ccnbd::fem
