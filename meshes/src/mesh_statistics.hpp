// Statistics of the mesh in the current gmsh model (private to meshes/src).
#pragma once

#include <cstddef>
#include <vector>

namespace ccnbd::meshes
{
struct MeshStatistics
{
  double      surface_area = 0; ///< triangles on the given surfaces [m^2]
  std::size_t n_triangles  = 0;
  double      curve_length = 0; ///< line elements on the given curves [m]
  std::size_t n_lines      = 0;
  double      quality_min = 0, quality_max = 0; ///< tetrahedron mean ratio
};
MeshStatistics mesh_statistics(const std::vector<int>& surfaces, const std::vector<int>& curves);

struct MeshCounts
{
  std::size_t n_tets = 0, n_nodes = 0; ///< nodes: those used by tetrahedra
};
MeshCounts mesh_counts();

/// Mean-ratio quality of a tetrahedron, 12 (3|V|)^(2/3) / sum of squared edge lengths: 1 for the
/// regular tetrahedron, 0 for a flat one (Liu & Joe 1994).
double tet_mean_ratio(const double* p0, const double* p1, const double* p2, const double* p3);
} // namespace ccnbd::meshes
