#include "mesh_statistics.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ccnbd::meshes
{
namespace
{
/// Node coordinates of the whole model, indexed by node tag.
struct Nodes
{
  std::vector<double> xyz;
  Nodes()
  {
    std::vector<std::size_t> tags;
    std::vector<double>      coords, params;
    gmsh::model::mesh::getNodes(tags, coords, params, -1, -1, true, false);
    std::size_t max_tag = 0;
    for (auto t : tags)
      max_tag = std::max(max_tag, t);
    xyz.assign(3 * (max_tag + 1), 0.0);
    for (std::size_t i = 0; i < tags.size(); ++i)
      for (int k = 0; k < 3; ++k)
        xyz[3 * tags[i] + k] = coords[3 * i + k];
  }
  const double* operator[](std::size_t tag) const { return &xyz[3 * tag]; }
};

double dist2(const double* a, const double* b)
{
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
         (a[2] - b[2]) * (a[2] - b[2]);
}

void elements_of(int dim, int tag, int type, std::vector<std::size_t>& nodes)
{
  std::vector<int>                      types;
  std::vector<std::vector<std::size_t>> etags, enodes;
  gmsh::model::mesh::getElements(types, etags, enodes, dim, tag);
  for (std::size_t i = 0; i < types.size(); ++i)
    if (types[i] == type)
      nodes.insert(nodes.end(), enodes[i].begin(), enodes[i].end());
}
} // namespace

double tet_mean_ratio(const double* p0, const double* p1, const double* p2, const double* p3)
{
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k)
    u[k] = p1[k] - p0[k], v[k] = p2[k] - p0[k], w[k] = p3[k] - p0[k];
  const double vol6 =
      std::abs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
               u[2] * (v[0] * w[1] - v[1] * w[0]));
  const double l2 =
      dist2(p0, p1) + dist2(p0, p2) + dist2(p0, p3) + dist2(p1, p2) + dist2(p1, p3) + dist2(p2, p3);
  return l2 > 0 ? 12.0 * std::pow(0.5 * vol6, 2.0 / 3.0) / l2 : 0.0;
}

MeshStatistics mesh_statistics(const std::vector<int>& surfaces, const std::vector<int>& curves)
{
  const Nodes    x;
  MeshStatistics s;
  for (int tag : surfaces)
  {
    std::vector<std::size_t> n;
    elements_of(2, tag, 2, n);
    for (std::size_t i = 0; i + 2 < n.size(); i += 3)
    {
      const double *a = x[n[i]], *b = x[n[i + 1]], *c = x[n[i + 2]];
      const double  u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double  v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
      s.surface_area += 0.5 * std::sqrt(std::pow(u[1] * v[2] - u[2] * v[1], 2) +
                                        std::pow(u[2] * v[0] - u[0] * v[2], 2) +
                                        std::pow(u[0] * v[1] - u[1] * v[0], 2));
      ++s.n_triangles;
    }
  }
  for (int tag : curves)
  {
    std::vector<std::size_t> n;
    elements_of(1, tag, 1, n);
    for (std::size_t i = 0; i + 1 < n.size(); i += 2)
      s.curve_length += std::sqrt(dist2(x[n[i]], x[n[i + 1]])), ++s.n_lines;
  }
  std::vector<std::size_t> et, en;
  gmsh::model::mesh::getElementsByType(4, et, en, -1);
  s.quality_min = std::numeric_limits<double>::max();
  s.quality_max = 0;
  for (std::size_t i = 0; i + 3 < en.size(); i += 4)
  {
    const double q = tet_mean_ratio(x[en[i]], x[en[i + 1]], x[en[i + 2]], x[en[i + 3]]);
    s.quality_min  = std::min(s.quality_min, q);
    s.quality_max  = std::max(s.quality_max, q);
  }
  if (en.empty())
    s.quality_min = 0;
  return s;
}

MeshCounts mesh_counts()
{
  std::vector<std::size_t> et, en;
  gmsh::model::mesh::getElementsByType(4, et, en, -1);
  std::sort(en.begin(), en.end());
  MeshCounts c;
  c.n_tets  = et.size();
  c.n_nodes = static_cast<std::size_t>(std::unique(en.begin(), en.end()) - en.begin());
  return c;
}
} // namespace ccnbd::meshes
