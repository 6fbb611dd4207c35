#include "ccnbd/dem/neighbors.hpp"

#include "thread_id.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ccnbd::dem
{
namespace
{
struct Grid
{
  Vec3                      lo;
  double                    h  = 1;
  long                      nx = 1, ny = 1, nz = 1;
  std::vector<std::int64_t> cell_start; ///< CSR of particles per cell (ascending index)
  std::vector<std::int32_t> cell_items;

  long cell_of(const Vec3& p, long& cx, long& cy, long& cz) const
  {
    cx = std::clamp(static_cast<long>((p.x - lo.x) / h), 0L, nx - 1);
    cy = std::clamp(static_cast<long>((p.y - lo.y) / h), 0L, ny - 1);
    cz = std::clamp(static_cast<long>((p.z - lo.z) / h), 0L, nz - 1);
    return (cz * ny + cy) * nx + cx;
  }
};

Grid make_grid(const std::vector<Vec3>& pos, double h, const std::vector<std::uint8_t>* skip)
{
  Grid        g;
  std::size_t first = 0;
  while (skip && first + 1 < pos.size() && (*skip)[first])
    ++first;
  Vec3 lo = pos[first], hi = pos[first];
  for (std::size_t i = 0; i < pos.size(); ++i)
  {
    const Vec3& p = pos[i];
    if (skip && (*skip)[i])
      continue;
    if (!finite(p))
      throw std::runtime_error("dem neighbour search: a particle position is not finite (NaN or "
                               "inf): the simulation became unstable");
    lo = {std::fmin(lo.x, p.x), std::fmin(lo.y, p.y), std::fmin(lo.z, p.z)};
    hi = {std::fmax(hi.x, p.x), std::fmax(hi.y, p.y), std::fmax(hi.z, p.z)};
  }
  // At most ~4 cells per particle: cells never smaller than the cut-off h.
  const double n = static_cast<double>(pos.size());
  for (;;)
  {
    g.nx = std::max(1L, static_cast<long>((hi.x - lo.x) / h) + 1);
    g.ny = std::max(1L, static_cast<long>((hi.y - lo.y) / h) + 1);
    g.nz = std::max(1L, static_cast<long>((hi.z - lo.z) / h) + 1);
    if (static_cast<double>(g.nx) * g.ny * g.nz <= 4 * n + 64)
      break;
    h *= 1.25;
  }
  g.lo                            = lo;
  g.h                             = h;
  const long                ncell = g.nx * g.ny * g.nz;
  std::vector<std::int32_t> cell(pos.size());
  g.cell_start.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < pos.size(); ++i)
  {
    long cx, cy, cz;
    cell[i] = skip && (*skip)[i] ? -1 : static_cast<std::int32_t>(g.cell_of(pos[i], cx, cy, cz));
    if (cell[i] >= 0)
      ++g.cell_start[cell[i] + 1];
  }
  for (long c = 0; c < ncell; ++c)
    g.cell_start[c + 1] += g.cell_start[c];
  g.cell_items.resize(g.cell_start[ncell]);
  std::vector<std::int64_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (cell[i] >= 0)
      g.cell_items[fill[cell[i]]++] = static_cast<std::int32_t>(i);
  return g;
}

} // namespace

// The list of a particle is the same whatever order the candidates are visited in (each row is
// sorted), so the search runs in cell order on copies of the positions and radii in cell order:
// the candidates of a particle are 9 runs of contiguous memory (the three cells of a row in x
// follow each other), shared by the particles of the same cell. The packing's particles lie in
// random order, and reading them in index order made the search half of the packing's time.
NeighborList neighbors_cell_list(const std::vector<Vec3>&         pos,
                                 const std::vector<double>&       radius,
                                 double                           skin,
                                 int                              threads,
                                 const std::vector<std::uint8_t>* skip)
{
  NeighborList out;
  const long   n = static_cast<long>(pos.size());
  out.start.assign(n + 1, 0);
  if (n == 0)
    return out;
  const double        rmax = *std::max_element(radius.begin(), radius.end());
  const Grid          g    = make_grid(pos, 2 * rmax + skin, skip);
  const long          m    = static_cast<long>(g.cell_items.size());
  std::vector<Vec3>   cp(m);
  std::vector<double> cr(m);
  for (long q = 0; q < m; ++q)
  {
    cp[q] = pos[g.cell_items[q]];
    cr[q] = radius[g.cell_items[q]];
  }
  // Each thread lists the rows of its static range of cell-ordered particles in a buffer of its
  // own (row i at at[i] of buffer owner[i]); the rows are copied into place after the prefix sum
  // of their lengths.
  const int                              nt = std::max(1, threads);
  std::vector<std::vector<std::int32_t>> buf(nt);
  std::vector<std::int64_t>              at(n, 0);
  std::vector<std::int32_t>              owner(n, 0);
#pragma omp parallel num_threads(nt)
  {
    const int t = detail::thread_id();
    auto&     b = buf[t];
#pragma omp for schedule(static)
    for (long k = 0; k < m; ++k)
    {
      const std::int32_t i  = g.cell_items[k];
      const Vec3         pi = cp[k];
      const double       ri = cr[k];
      const std::size_t  b0 = b.size();
      long               cx, cy, cz;
      g.cell_of(pi, cx, cy, cz);
      const long x0 = std::max(0L, cx - 1), x1 = std::min(g.nx - 1, cx + 1);
      for (long z = std::max(0L, cz - 1); z <= std::min(g.nz - 1, cz + 1); ++z)
        for (long y = std::max(0L, cy - 1); y <= std::min(g.ny - 1, cy + 1); ++y)
        {
          const long row = (z * g.ny + y) * g.nx;
          for (std::int64_t q = g.cell_start[row + x0]; q < g.cell_start[row + x1 + 1]; ++q)
          {
            const double c = ri + cr[q] + skin; // as within(i, j): radius[i] + radius[j] + skin
            if (q != k && norm2(pi - cp[q]) < c * c)
              b.push_back(g.cell_items[q]);
          }
        }
      std::sort(b.begin() + static_cast<std::ptrdiff_t>(b0), b.end());
      out.start[i + 1] = static_cast<std::int64_t>(b.size() - b0);
      at[i]            = static_cast<std::int64_t>(b0);
      owner[i]         = t;
    }
  }
  for (long i = 0; i < n; ++i)
    out.start[i + 1] += out.start[i];
  out.j.resize(out.start[n]);
#pragma omp parallel for schedule(static) num_threads(nt)
  for (long i = 0; i < n; ++i)
    std::copy_n(buf[owner[i]].begin() + at[i],
                out.start[i + 1] - out.start[i],
                out.j.begin() + out.start[i]);
  return out;
}

NeighborList neighbors_brute_force(const std::vector<Vec3>&         pos,
                                   const std::vector<double>&       radius,
                                   double                           skin,
                                   const std::vector<std::uint8_t>* skip)
{
  NeighborList out;
  const long   n = static_cast<long>(pos.size());
  out.start.assign(n + 1, 0);
  for (long i = 0; i < n; ++i)
  {
    for (long j = 0; j < n; ++j)
    {
      const double c    = radius[i] + radius[j] + skin;
      const bool   left = skip && ((*skip)[i] || (*skip)[j]);
      if (j != i && !left && norm2(pos[i] - pos[j]) < c * c)
        out.j.push_back(static_cast<std::int32_t>(j));
    }
    out.start[i + 1] = static_cast<std::int64_t>(out.j.size());
  }
  return out;
}

void half_pairs(const NeighborList&        list,
                std::vector<std::int32_t>& I,
                std::vector<std::int32_t>& J)
{
  I.clear();
  J.clear();
  const long n = static_cast<long>(list.start.size()) - 1;
  for (long i = 0; i < n; ++i)
    for (std::int64_t k = list.start[i]; k < list.start[i + 1]; ++k)
      if (list.j[k] > i)
      {
        I.push_back(static_cast<std::int32_t>(i));
        J.push_back(list.j[k]);
      }
}

double deterministic_sum(const std::vector<double>& v, int threads)
{
  constexpr long      block = 2048;
  const long          n     = static_cast<long>(v.size());
  const long          nb    = (n + block - 1) / block;
  std::vector<double> partial(nb, 0.0);
  // Short sums run on one thread (a parallel region costs more than it saves); the blocks and
  // their order are the same, hence the same bits.
  if (n < 262144)
    threads = 1;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long b = 0; b < nb; ++b)
  {
    double s = 0;
    for (long k = b * block; k < std::min(n, (b + 1) * block); ++k)
      s += v[k];
    partial[b] = s;
  }
  double s = 0;
  for (double p : partial)
    s += p;
  return s;
}
} // namespace ccnbd::dem
