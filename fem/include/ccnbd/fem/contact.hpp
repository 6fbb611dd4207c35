// Load model of the diametral test: the platen-disc contact patch (Hertz line contact).
// Y* is sensitive to the patch width at the percent level (../docs/fem-load-model.md), so the
// FEM applies the load as a pressure over a patch whose width comes from contact physics.
#pragma once

#include <string>

namespace ccnbd::fem
{
struct HertzContact
{
  double half_width       = 0; ///< b [m], half-width of the contact strip on the rim
  double half_angle_rad   = 0; ///< asin(b/R): half-angle of the loaded arc [rad]
  double peak_pressure_Pa = 0; ///< p0 = 2P/(pi b B)
  double effective_modulus_Pa = 0; ///< E*
};

/// Hertz contact of a cylinder (the disc: radius R, length B, modulus E, Poisson nu) pressed by
/// force P against a flat platen (modulus E_platen, Poisson nu_platen; E_platen <= 0 = rigid):
///   1/E* = (1 - nu^2)/E + (1 - nu_p^2)/E_p,   b = sqrt(4 P R / (pi B E*)),   p0 = 2P/(pi b B).
/// (K. L. Johnson, Contact Mechanics, 1985, Sect. 4.2, Eqs. 4.43-4.45.)
HertzContact hertz_line_contact(double P,
                                double R,
                                double B,
                                double E,
                                double nu,
                                double E_platen  = 0.0,
                                double nu_platen = 0.3);

/// "deal.II 9.4.1, PETSc 3.18.5": the versions the FEM is built against (for provenance).
std::string backend_versions();
} // namespace ccnbd::fem
