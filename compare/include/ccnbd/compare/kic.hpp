// Fracture toughness formulas of the CCNBD test.
#pragma once

#include "ccnbd/core/specimen.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ccnbd::compare
{
/// Eq. 1 of the paper (ISRM, Fowell 1995): K_IC = P_max / (B sqrt(D)) * Y*_min  [Pa*m^0.5].
double kic_from_ystar(double Pmax, double B, double D, double ystar);

enum class Condition
{
  plane_strain,
  plane_stress
};
/// Eq. 3 (Irwin 1957): K = sqrt(G E) (plane stress), sqrt(G E / (1 - nu^2)) (plane strain).
double kic_from_energy_release_rate(double G, double E, double nu, Condition c);

struct KicEntry
{
  std::string specimen;
  std::string method; ///< Y* column name, e.g. "isrm", "wang2013"
  double      ystar = 0;
  double      kic   = 0; ///< computed by Eq. 1 [Pa*m^0.5]
  bool        has_published = false;
  double      kic_published = 0; ///< from the KIC_<method> column [Pa*m^0.5]
};

struct MethodSummary
{
  std::string method;
  int         n    = 0;
  double      mean = 0; ///< [Pa*m^0.5]
  double      sd   = 0; ///< sample standard deviation (n - 1) [Pa*m^0.5]
};

struct KicTable
{
  std::vector<KicEntry>      entries; ///< specimen-major, methods in column order
  std::vector<MethodSummary> summary;
};

/// K_IC by Eq. 1 for every specimen and every Y*_min column of the set.
KicTable kic_table(const SpecimenSet& set);

/// The table as JSON (SI units, keys carry the unit).
nlohmann::json to_json(const KicTable& t, const SpecimenSet& set);
/// The table as fixed-width text for a terminal (K in MPa*m^0.5).
std::string to_text(const KicTable& t);
} // namespace ccnbd::compare
