#include "ccnbd/fem/contact.hpp"

#include "ccnbd/core/error.hpp"

#include <deal.II/base/config.h>

#include <petscversion.h>

#include <cmath>
#include <sstream>

namespace ccnbd::fem
{
HertzContact hertz_line_contact(double P,
                                double R,
                                double B,
                                double E,
                                double nu,
                                double E_platen,
                                double nu_platen)
{
  const auto check = [](bool ok, const std::string& what) {
    if (!ok)
      throw InputError("Hertz contact: " + what);
  };
  check(P > 0, "load P = " + std::to_string(P) + " N must be positive (valid range (0, inf))");
  check(R > 0, "radius R = " + std::to_string(R) + " m must be positive (valid range (0, inf))");
  check(B > 0, "thickness B = " + std::to_string(B) + " m must be positive (valid range (0, inf))");
  check(E > 0, "modulus E = " + std::to_string(E) + " Pa must be positive (valid range (0, inf))");
  check(nu > -1 && nu < 0.5,
        "Poisson's ratio nu = " + std::to_string(nu) + " is outside the valid range (-1, 0.5)");
  double inv = (1.0 - nu * nu) / E;
  if (E_platen > 0)
    inv += (1.0 - nu_platen * nu_platen) / E_platen;
  HertzContact c;
  c.effective_modulus_Pa = 1.0 / inv;
  c.half_width           = std::sqrt(4.0 * P * R / (M_PI * B * c.effective_modulus_Pa));
  check(c.half_width < R,
        "the contact half-width " + std::to_string(c.half_width) + " m exceeds the radius");
  c.half_angle_rad   = std::asin(c.half_width / R);
  c.peak_pressure_Pa = 2.0 * P / (M_PI * c.half_width * B);
  return c;
}

std::string backend_versions()
{
  std::ostringstream os;
  os << "deal.II " << DEAL_II_PACKAGE_VERSION << ", PETSc " << PETSC_VERSION_MAJOR << "."
     << PETSC_VERSION_MINOR << "." << PETSC_VERSION_SUBMINOR;
  return os.str();
}
} // namespace ccnbd::fem
