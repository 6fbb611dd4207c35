// CCNBD specimens: geometry, peak load and published dimensionless SIFs, read from a CSV file.
//
// File format (docs/specimen-format.md): lines starting with '#' are comments (the source of the
// data must be named there); the first other line is the header. Columns:
//   specimen        name (unique)
//   R_mm, B_mm      disc radius and thickness in mm
//   alpha0, alpha1  a0/R and a1/R of the chevron notch (0 < alpha0 < alpha1 < 1)
//   alphaB          B/R (must agree with B_mm/R_mm within 0.005)
//   Pmax_N          peak load in N
//   Ymin_<method>   optional, any number: published Y*_min by <method>
//   KIC_<method>    optional, any number: published K_IC by <method> in MPa*m^0.5
// Inside the program all quantities are SI (m, N, Pa*m^0.5).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace ccnbd
{
struct Specimen
{
  std::string name;
  double      R      = 0; ///< disc radius [m]
  double      B      = 0; ///< disc thickness [m]
  double      alpha0 = 0; ///< a0/R
  double      alpha1 = 0; ///< a1/R
  double      alphaB = 0; ///< B/R as given in the file
  double      Pmax   = 0; ///< peak load [N]
  std::map<std::string, double> ymin;          ///< published Y*_min by method name
  std::map<std::string, double> kic_published; ///< published K_IC by method name [Pa*m^0.5]
  std::string source_file;
  int         source_line = 0;

  double D() const { return 2.0 * R; }
  double a0() const { return alpha0 * R; }
  double a1() const { return alpha1 * R; }
};

struct SpecimenSet
{
  std::vector<Specimen>    specimens;
  std::vector<std::string> ymin_methods; ///< in column order
  std::vector<std::string> kic_methods;  ///< in column order
  std::vector<std::string> comments;     ///< the '#' lines (source of the data)
  std::string              path;

  /// The specimen called `name`. Otherwise InputError "WHERE: value 'NAME' is not in PATH
  /// (valid: A, B, ...)", `where` naming the option or key that gave the name.
  const Specimen& find(const std::string& name, const std::string& where) const;
};

/// Reads and validates a specimen file. Throws InputError naming file, line, field, value and
/// valid range on any defect.
SpecimenSet read_specimens(const std::string& path);

/// The same from text already in memory; `path` is used in messages only.
SpecimenSet parse_specimens(const std::string& text, const std::string& path);
} // namespace ccnbd
