// The mesh study of `ccnbd ystar --convergence` (issue 10, docs/fem-ystar.md "Mesh study"): the
// Y*(alpha) sweep repeated on finer meshes, level k dividing h_front and h_global by 1.3^k, and
// its table, summary and chart: Y*_min of every level against the finest, and the cheapest
// level within 0.5 % of it.
#pragma once

#include "ccnbd/core/params.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/fem/ystar.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ccnbd::pipeline
{
struct MeshStudyLevel
{
  int         level = 0;
  double      h_front = 0, h_global = 0; ///< [m]
  std::size_t max_dofs = 0;              ///< the largest model of the sweep
  double      wall_s   = 0;              ///< of the whole sweep
  double      ymin_energy = 0, error_vs_finest = 0, ymin_mid = 0, ymin_meanK = 0,
         ymin_compliance = 0;
};

struct MeshStudy
{
  std::vector<fem::YstarResult> runs; ///< one sweep per level, coarsest first
  std::vector<MeshStudyLevel>   levels;
  int cheapest_within_half_percent = 0; ///< the first level within 0.5 % of the finest

  /// convergence.csv, convergence.json (less the provenance) and convergence.svg.
  std::string    csv() const;
  nlohmann::json json() const;
  std::string    svg(const std::string& specimen) const;
};

/// The sweep at `n_levels` >= 2 mesh levels (every rank takes part; the study's tables are
/// filled on every rank from the gathered curves). Meshes go to workdir/level<k>.
MeshStudy ystar_mesh_study(const Specimen&     s,
                           const ParameterSet& fem_params,
                           const ParameterSet& mesh_params,
                           int                 n_levels,
                           const std::string&  workdir);
} // namespace ccnbd::pipeline
