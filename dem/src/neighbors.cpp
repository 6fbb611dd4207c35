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

template <class Visit> void visit_candidates(const Grid& g, const Vec3& p, Visit&& visit)
{
  long cx, cy, cz;
  g.cell_of(p, cx, cy, cz);
  for (long z = std::max(0L, cz - 1); z <= std::min(g.nz - 1, cz + 1); ++z)
    for (long y = std::max(0L, cy - 1); y <= std::min(g.ny - 1, cy + 1); ++y)
      for (long x = std::max(0L, cx - 1); x <= std::min(g.nx - 1, cx + 1); ++x)
      {
        const long c = (z * g.ny + y) * g.nx + x;
        for (std::int64_t k = g.cell_start[c]; k < g.cell_start[c + 1]; ++k)
          visit(g.cell_items[k]);
      }
}
} // namespace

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
  const double rmax   = *std::max_element(radius.begin(), radius.end());
  const Grid   g      = make_grid(pos, 2 * rmax + skin, skip);
  auto         within = [&](long i, long j)
  {
    const double c = radius[i] + radius[j] + skin;
    return norm2(pos[i] - pos[j]) < c * c;
  };
  // One pass: each thread lists the rows of its static range of particles (sorted) in a buffer
  // of its own, then the rows are copied into place after the prefix sum of their lengths. The
  // list is the same as a count pass and a fill pass would give (each distance is computed once).
  const int                              nt = std::max(1, threads);
  std::vector<std::vector<std::int32_t>> buf(nt);
#pragma omp parallel num_threads(nt)
  {
    const int t = detail::thread_id();
    auto& b = buf[t];
#pragma omp for schedule(static)
    for (long i = 0; i < n; ++i)
    {
      const std::size_t b0 = b.size();
      if (!(skip && (*skip)[i]))
        visit_candidates(g,
                         pos[i],
                         [&](std::int32_t j)
                         {
                           if (j != i && within(i, j))
                             b.push_back(j);
                         });
      std::sort(b.begin() + static_cast<std::ptrdiff_t>(b0), b.end());
      out.start[i + 1] = static_cast<std::int64_t>(b.size() - b0);
    }
  }
  for (long i = 0; i < n; ++i)
    out.start[i + 1] += out.start[i];
  out.j.resize(out.start[n]);
  // Thread t's rows are one ascending range of particles, so its buffer is one range of out.j;
  // the ranges follow in thread order.
  std::int64_t at = 0;
  for (int t = 0; t < nt; ++t)
  {
    std::copy(buf[t].begin(), buf[t].end(), out.j.begin() + at);
    at += static_cast<std::int64_t>(buf[t].size());
  }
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
