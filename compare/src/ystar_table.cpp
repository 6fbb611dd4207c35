// The Y*_min table: grid, file and interpolation (ystar_table.hpp).
#include "ccnbd/core/format.hpp"
#include "ccnbd/compare/ystar_table.hpp"

#include "ccnbd/core/csv.hpp"
#include "ccnbd/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace ccnbd::compare
{
namespace
{

std::vector<double> spaced(double lo, double hi, int n)
{
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i)
    v[i] = n == 1 ? lo : lo + (hi - lo) * i / (n - 1.0);
  return v;
}

bool valid(double alpha1, double alphaB, const ValidityRange& range)
{
  Specimen s;
  s.alpha0 = 0;
  s.alpha1 = alpha1;
  s.alphaB = alphaB;
  return validity_violations(s, range).empty();
}

/// Lagrange interpolation through the k nodes of `x` nearest to `q` (a window clamped at the
/// ends), of values f(index).
template <class F>
double lagrange(const std::vector<double>& x, double q, int k, const F& f)
{
  const int n = int(x.size());
  k           = std::min(k, n);
  int lo = 0;
  while (lo + 1 < n && x[lo + 1] <= q)
    ++lo;
  lo = std::clamp(lo - (k - 1) / 2, 0, n - k);
  double v = 0;
  for (int i = lo; i < lo + k; ++i)
  {
    double w = 1;
    for (int j = lo; j < lo + k; ++j)
      if (j != i)
        w *= (q - x[j]) / (x[i] - x[j]);
    v += w * f(i);
  }
  return v;
}
} // namespace

std::vector<double> TableGrid::alpha0_nodes() const { return spaced(alpha0_min, alpha0_max, n_alpha0); }
std::vector<double> TableGrid::alphaB_nodes() const { return spaced(alphaB_min, alphaB_max, n_alphaB); }

ParameterSet ystar_table_parameters()
{
  const TableGrid d;
  ParameterSet    p("ccnbd ystar-table: the grid of CCNBD geometries of the Y*_min table");
  p.declare_real("table.alpha0_min", d.alpha0_min, Range{0, 1, false, false}, "1",
                 "smallest alpha0 = a0/R (the chevron tip; 0.05 = a tip 1.9 mm from the centre "
                 "of a 75 mm disc)");
  p.declare_real("table.alpha0_max", d.alpha0_max, Range{0, 1, false, false}, "1",
                 "largest alpha0; at most alpha1_min - 0.1, so that every grid point keeps a "
                 "chevron ligament of 0.1 R or more");
  p.declare_integer("table.n_alpha0", d.n_alpha0, Range::closed(1, 50), "alpha0 nodes");
  p.declare_real("table.alphaB_min", d.alphaB_min, Range{0, 2, false, true}, "1",
                 "smallest alphaB = B/R (the validity range allows 1.1729 * 0.4^1.6666 = 0.255)");
  p.declare_real("table.alphaB_max", d.alphaB_max, Range{0, 2, false, true}, "1",
                 "largest alphaB (validity range: 1.04)");
  p.declare_integer("table.n_alphaB", d.n_alphaB, Range::closed(1, 50), "alphaB nodes");
  p.declare_real("table.alpha1_min", d.alpha1_min, Range{0, 1, false, false}, "1",
                 "smallest alpha1 (validity range: 0.4)");
  p.declare_real("table.alpha1_max", d.alpha1_max, Range{0, 1, false, false}, "1",
                 "largest alpha1 (validity range: 0.8; lower where alphaB < 1.1729 "
                 "alpha1^1.6666)");
  p.declare_real("table.alpha1_step", d.alpha1_step, Range{0, 1, false, true}, "1",
                 "largest spacing of the alpha1 nodes on a line (Y*_min grows fastest along "
                 "alpha1: the finest direction of the grid)");
  p.declare_integer("table.n_alpha1_min", d.n_alpha1_min, Range::closed(2, 50),
                    "fewest alpha1 nodes on a line");
  p.declare_real("table.R", d.R, Range{0, 10, false, true}, "m",
                 "disc radius of every member (Y* is dimensionless; R sets the mesh size "
                 "relative to the disc, as in ccnbd ystar's default level)");
  p.declare_real("table.line_load", d.line_load, Range{0, 1e9, false, true}, "N/m",
                 "P/B of every member: sets the Hertz strip half-width (Dazhou C-8: "
                 "5448 N / 30.5 mm = 1.79e5 N/m)");
  return p;
}

TableGrid table_grid(const ParameterSet& p)
{
  TableGrid t;
  t.alpha0_min   = p.real("table.alpha0_min");
  t.alpha0_max   = p.real("table.alpha0_max");
  t.n_alpha0     = int(p.integer("table.n_alpha0"));
  t.alphaB_min   = p.real("table.alphaB_min");
  t.alphaB_max   = p.real("table.alphaB_max");
  t.n_alphaB     = int(p.integer("table.n_alphaB"));
  t.alpha1_min   = p.real("table.alpha1_min");
  t.alpha1_max   = p.real("table.alpha1_max");
  t.alpha1_step  = p.real("table.alpha1_step");
  t.n_alpha1_min = int(p.integer("table.n_alpha1_min"));
  t.R            = p.real("table.R");
  t.line_load    = p.real("table.line_load");
  const auto order = [](const char* lo, double a, const char* hi, double b, int n)
  {
    if (n > 1 && !(a < b))
      throw InputError(std::string("table.") + lo + " = " + format_g(a) + " must be < table." + hi +
                       " = " + format_g(b));
  };
  order("alpha0_min", t.alpha0_min, "alpha0_max", t.alpha0_max, t.n_alpha0);
  order("alphaB_min", t.alphaB_min, "alphaB_max", t.alphaB_max, t.n_alphaB);
  order("alpha1_min", t.alpha1_min, "alpha1_max", t.alpha1_max, 2);
  if (t.alpha0_max > t.alpha1_min - 0.1 + 1e-12)
    throw InputError("table.alpha0_max = " + format_g(t.alpha0_max) + " must be <= table.alpha1_min - "
                     "0.1 = " + format_g(t.alpha1_min - 0.1) + " (a chevron ligament of 0.1 R at least)");
  return t;
}

double alpha1_upper(double alphaB, const TableGrid& grid, const ValidityRange& range)
{
  if (!valid(grid.alpha1_min, alphaB, range))
    throw InputError("ystar table: alphaB = " + format_g(alphaB) + " admits no valid alpha1 >= " +
                     format_g(grid.alpha1_min) + " under " + range.path + ": outside the validity range (check table.alphaB_min and table.alphaB_max)");
  if (valid(grid.alpha1_max, alphaB, range))
    return grid.alpha1_max;
  double lo = grid.alpha1_min, hi = grid.alpha1_max;
  for (int it = 0; it < 60; ++it)
  {
    const double m = 0.5 * (lo + hi);
    (valid(m, alphaB, range) ? lo : hi) = m;
  }
  return lo;
}

double alpha1_lower(double alpha0, double alphaB, const TableGrid& grid)
{
  return std::max(grid.alpha1_min, (1 + 1e-3) * std::sqrt(0.25 * alphaB * alphaB + alpha0 * alpha0));
}

std::vector<TableMember> table_members(const TableGrid& grid, const ValidityRange& range)
{
  std::vector<TableMember> out;
  const auto               a0 = grid.alpha0_nodes(), aB = grid.alphaB_nodes();
  for (int i0 = 0; i0 < int(a0.size()); ++i0)
    for (int iB = 0; iB < int(aB.size()); ++iB)
    {
      const double hi = alpha1_upper(aB[iB], grid, range), lo = alpha1_lower(a0[i0], aB[iB], grid);
      if (!(lo < hi))
        throw InputError("ystar table: alpha0 = " + format_g(a0[i0]) + ", alphaB = " + format_g(aB[iB]) +
                         " leave no alpha1: a circular saw needs alpha1 >= " + format_g(lo) +
                         ", the validity range allows alpha1 <= " + format_g(hi) +
                         " (lower table.alpha0_max or table.alphaB_max)");
      const int n1 = std::max(grid.n_alpha1_min,
                              int(std::ceil((hi - lo) / grid.alpha1_step - 1e-9)) + 1);
      for (int i1 = 0; i1 < n1; ++i1)
      {
        TableMember m;
        m.index  = int(out.size());
        m.i0     = i0;
        m.iB     = iB;
        m.i1     = i1;
        m.n1     = n1;
        m.t      = i1 / (n1 - 1.0);
        m.alpha0 = a0[i0];
        m.alphaB = aB[iB];
        m.alpha1 = lo + m.t * (hi - lo);
        char id[96];
        std::snprintf(id, sizeof id, "a0_%.4f_aB_%.4f_a1_%.4f", m.alpha0, m.alphaB, m.alpha1);
        m.id = id;
        out.push_back(m);
      }
    }
  return out;
}

std::string to_csv(const YstarTable& t)
{
  std::ostringstream os;
  for (const auto& c : t.comments)
    os << "# " << c << "\n";
  const auto& d = t.grid;
  os << "# grid: alpha0 " << format_g(d.alpha0_min) << " " << format_g(d.alpha0_max) << " " << d.n_alpha0
     << "; alphaB " << format_g(d.alphaB_min) << " " << format_g(d.alphaB_max) << " " << d.n_alphaB
     << "; alpha1 " << format_g(d.alpha1_min) << " " << format_g(d.alpha1_max) << " " << format_g(d.alpha1_step) << " "
     << d.n_alpha1_min << "; R_m " << format_g(d.R) << "; line_load_N_per_m " << format_g(d.line_load) << "\n";
  os << "alpha0,alpha1,alphaB,t,Ymin_energy,alpha_m_energy,Ymin_mid,alpha_m_mid,Ymin_meanK,"
        "alpha_m_meanK,minimum_interior,max_dofs,flags\n";
  for (const auto& r : t.rows)
  {
    std::string flags;
    for (const auto& f : r.flags)
      flags += (flags.empty() ? "" : "|") + f.substr(0, f.find(':'));
    os << format_g(r.member.alpha0, 8) << "," << format_g(r.member.alpha1, 8) << "," << format_g(r.member.alphaB, 8)
       << "," << format_g(r.member.t, 8) << "," << format_g(r.ymin_energy, 7) << "," << format_g(r.alpha_m_energy, 6)
       << "," << format_g(r.ymin_mid, 7) << "," << format_g(r.alpha_m_mid, 6) << "," << format_g(r.ymin_meanK, 7)
       << "," << format_g(r.alpha_m_meanK, 6) << "," << (r.interior ? 1 : 0) << "," << r.max_dofs << ","
       << (flags.empty() ? "none" : flags) << "\n";
  }
  return os.str();
}

YstarTable parse_ystar_table(const std::string& text, const std::string& path,
                             const ValidityRange& range)
{
  YstarTable         t;
  t.range = range;
  std::istringstream is(text);
  std::string        line;
  int                grid_line = 0, ln = 0;
  while (std::getline(is, line))
  {
    ++ln;
    if (line.rfind("# grid:", 0) == 0)
    {
      char a[32], b[32], c[32], d[32], e[32];
      auto& G = t.grid;
      if (std::sscanf(line.c_str(),
                      "# grid: %31s %lf %lf %d; %31s %lf %lf %d; %31s %lf %lf %lf %d; %31s %lf; "
                      "%31s %lf",
                      a, &G.alpha0_min, &G.alpha0_max, &G.n_alpha0, b, &G.alphaB_min,
                      &G.alphaB_max, &G.n_alphaB, c, &G.alpha1_min, &G.alpha1_max,
                      &G.alpha1_step, &G.n_alpha1_min, d, &G.R, e, &G.line_load) != 17)
        throw InputError(path + ":" + std::to_string(ln) + ": cannot read the grid line '" + line +
                         "'");
      grid_line = ln;
    }
    else if (line.rfind("# ", 0) == 0)
      t.comments.push_back(line.substr(2));
  }
  if (!grid_line)
    throw InputError(path + ": no '# grid:' line (not a table written by ccnbd ystar-table)");
  const CsvTable c   = parse_csv_table(text, path);
  const auto     col = [&](const char* n) { return c.column(n); };
  const std::size_t ia0 = col("alpha0"), ia1 = col("alpha1"), iaB = col("alphaB"), it = col("t"),
                    iy = col("Ymin_energy"), im = col("alpha_m_energy"), iym = col("Ymin_mid"),
                    imm = col("alpha_m_mid"), iyk = col("Ymin_meanK"), imk = col("alpha_m_meanK"),
                    iin = col("minimum_interior"), idof = col("max_dofs"), ifl = col("flags");
  const auto a0 = t.grid.alpha0_nodes(), aB = t.grid.alphaB_nodes();
  for (std::size_t i = 0; i < c.rows.size(); ++i)
  {
    TableRow r;
    r.member.alpha0 = c.at(i, ia0);
    r.member.alpha1 = c.at(i, ia1);
    r.member.alphaB = c.at(i, iaB);
    r.member.t      = c.at(i, it);
    r.ymin_energy   = c.at(i, iy);
    r.alpha_m_energy = c.at(i, im);
    r.ymin_mid      = c.at(i, iym);
    r.alpha_m_mid   = c.at(i, imm);
    r.ymin_meanK    = c.at(i, iyk);
    r.alpha_m_meanK = c.at(i, imk);
    r.interior      = c.at(i, iin) != 0;
    r.max_dofs      = std::size_t(c.at(i, idof));
    if (!(r.ymin_energy > 0))
      throw InputError(path + ":" + std::to_string(c.lines[i]) + ": Ymin_energy = " +
                       c.text[i][iy] + " must be > 0");
    const std::string fl = c.text[i][ifl];
    if (fl != "none")
    {
      std::stringstream fs(fl);
      for (std::string f; std::getline(fs, f, '|');)
        r.flags.push_back(f);
    }
    t.rows.push_back(r);
  }
  // the rows must be the grid, in order: recompute the members' indices from the values
  std::size_t k = 0;
  for (int i0 = 0; i0 < t.grid.n_alpha0; ++i0)
    for (int iB = 0; iB < t.grid.n_alphaB; ++iB)
    {
      if (k >= t.rows.size())
        throw InputError(path + ": " + std::to_string(t.rows.size()) +
                         " rows do not fill the grid (line alpha0 = " + format_g(a0[i0]) + ", alphaB = " +
                         format_g(aB[iB]) + " missing)");
      std::size_t n1 = 0;
      while (k + n1 < t.rows.size() && std::abs(t.rows[k + n1].member.alpha0 - a0[i0]) < 1e-6 &&
             std::abs(t.rows[k + n1].member.alphaB - aB[iB]) < 1e-6)
        ++n1;
      if (n1 < 2)
        throw InputError(path + ":" + std::to_string(k < c.lines.size() ? c.lines[k] : 0) +
                         ": expected the line alpha0 = " + format_g(a0[i0]) + ", alphaB = " + format_g(aB[iB]) +
                         " with 2 or more alpha1 nodes, found " + std::to_string(n1));
      const double hi = alpha1_upper(aB[iB], t.grid, range);
      const double lo = alpha1_lower(a0[i0], aB[iB], t.grid);
      if (std::abs(t.rows[k].member.alpha1 - lo) > 1e-6)
        throw InputError(path + ":" + std::to_string(c.lines[k]) + ": the line alpha0 = " +
                         format_g(a0[i0]) + ", alphaB = " + format_g(aB[iB]) + " starts at alpha1 = " +
                         format_g(t.rows[k].member.alpha1) + ", expected " + format_g(lo));
      if (std::abs(t.rows[k + n1 - 1].member.alpha1 - hi) > 1e-6)
        throw InputError(path + ":" + std::to_string(c.lines[k + n1 - 1]) + ": the line alpha0 = " +
                         format_g(a0[i0]) + ", alphaB = " + format_g(aB[iB]) + " ends at alpha1 = " +
                         format_g(t.rows[k + n1 - 1].member.alpha1) + ", the validity range " +
                         range.path + " at " + format_g(hi) + " (a table of another range)");
      for (std::size_t j = 0; j < n1; ++j)
      {
        auto& m = t.rows[k + j].member;
        m.index = int(k + j), m.i0 = i0, m.iB = iB, m.i1 = int(j), m.n1 = int(n1);
      }
      k += n1;
    }
  if (k != t.rows.size())
    throw InputError(path + ": " + std::to_string(t.rows.size() - k) +
                     " rows beyond the grid of its '# grid:' line (line " +
                     std::to_string(grid_line) + ")");
  return t;
}

YstarTable read_ystar_table(const std::string& path, const ValidityRange& range)
{
  std::ifstream in(path);
  if (!in)
    throw InputError("cannot open the Y* table '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_ystar_table(ss.str(), path, range);
}

TableLookup ystar_table_value(const YstarTable& t, double alpha0, double alpha1, double alphaB)
{
  const auto& G = t.grid;
  TableLookup L;
  const auto  a0 = G.alpha0_nodes(), aB = G.alphaB_nodes();
  // the alpha1 ceiling at this alphaB, from the validity range the grid was built on
  const auto hi_at = [&](double b)
  { return alpha1_upper(std::clamp(b, G.alphaB_min, G.alphaB_max), G, t.range); };
  const double n0 = std::clamp(alpha0, G.alpha0_min, G.alpha0_max);
  const double nB = std::clamp(alphaB, G.alphaB_min, G.alphaB_max);
  const double n1 = std::clamp(alpha1, alpha1_lower(n0, nB, G), hi_at(nB));
  std::vector<std::string> why;
  const auto out_of = [&](const char* name, double v, double lo, double hi)
  {
    if (v < lo - 1e-9 || v > hi + 1e-9)
      why.push_back(std::string(name) + " = " + format_g(v, 4) + " outside [" + format_g(lo, 4) + ", " +
                    format_g(hi, 4) + "]");
  };
  out_of("alpha0", alpha0, G.alpha0_min, G.alpha0_max);
  out_of("alphaB", alphaB, G.alphaB_min, G.alphaB_max);
  out_of("alpha1", alpha1, alpha1_lower(n0, nB, G), hi_at(nB));
  const auto value = [&](double q0, double q1, double qB)
  {
    // every nearby line at the query's own alpha1: Y*_min is smooth in (alpha0, alphaB) at fixed
    // alpha1, while the lines' alpha1 ranges have kinks (the saw bound, the 0.8 cap). Inside a
    // line's range 4-point Lagrange on ln Y; beyond it (near the range's edges, where a
    // neighbouring line is shorter) linear extrapolation of ln Y from its last two nodes.
    const double ln = lagrange(a0, q0, 3, [&](int i0) {
      return lagrange(aB, qB, 3, [&](int iB) {
        std::size_t k = 0;
        while (t.rows[k].member.i0 != i0 || t.rows[k].member.iB != iB)
          ++k;
        const int           n1 = t.rows[k].member.n1;
        std::vector<double> x(n1), y(n1);
        for (int j = 0; j < n1; ++j)
        {
          x[j] = t.rows[k + j].member.alpha1;
          y[j] = std::log(t.rows[k + j].ymin_energy);
        }
        if (q1 < x[0])
          return y[0] + (y[1] - y[0]) / (x[1] - x[0]) * (q1 - x[0]);
        if (q1 > x[n1 - 1])
          return y[n1 - 1] + (y[n1 - 1] - y[n1 - 2]) / (x[n1 - 1] - x[n1 - 2]) * (q1 - x[n1 - 1]);
        return lagrange(x, q1, n1 >= 4 ? 4 : 3, [&](int j) { return y[j]; });
      });
    });
    return std::exp(ln);
  };
  L.nearest_alpha0 = n0, L.nearest_alpha1 = n1, L.nearest_alphaB = nB;
  L.nearest_ymin   = value(n0, n1, nB);
  L.inside         = why.empty();
  if (L.inside)
    L.ymin = L.nearest_ymin;
  for (const auto& w : why)
    L.reason += (L.reason.empty() ? "" : "; ") + w;
  return L;
}
} // namespace ccnbd::compare
