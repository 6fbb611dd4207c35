// Method validation against closed-form stress intensity factors (issue 10, "Validation"):
// run by `ccnbd validate` and, at the coarse level, by tests/fem/test_validation.cpp.
#pragma once

#include <string>
#include <vector>

namespace ccnbd::fem
{
struct ValidationCase
{
  std::string name;      ///< e.g. "penny: K_I along the front (max error)"
  std::string reference; ///< formula and source
  double      computed = 0, expected = 0;
  double      error     = 0; ///< relative, signed for single values, max |.| for profiles
  double      tolerance = 0; ///< relative
  bool        pass      = false;
  std::size_t n_dofs    = 0;
  double      wall_s    = 0;
  std::string detail; ///< extra numbers (ring spread, the other estimate, ...)
};

/// Mesh level: 0 coarse (tests, seconds), 1 default, 2 fine. Meshes go to `workdir`.
std::vector<ValidationCase> validate_penny(int level, const std::string& workdir);
std::vector<ValidationCase> validate_edge_crack(int level, const std::string& workdir);
std::vector<ValidationCase> validate_brazilian(int level, const std::string& workdir);
/// Global G from the compliance C = 2U/P^2 at a -+ da (central difference) against int J ds
/// (edge crack, where the crack area is exact), and E- and P-scaling of K.
std::vector<ValidationCase> validate_energy_and_scaling(int level, const std::string& workdir);
std::vector<ValidationCase> validate_all(int level, const std::string& workdir);
} // namespace ccnbd::fem
