// ccnbd ystar-table as an MPI ensemble (ystar_table_run.hpp).
#include "ccnbd/core/format.hpp"
#include "ccnbd/pipeline/ystar_table_run.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/hash.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <sstream>

namespace ccnbd::pipeline
{
namespace
{
/// Bumped whenever a member's computation changes meaning: older member files are recomputed.
constexpr const char* member_format = "ystar-table-member 1";


// A member: ccnbd ystar on this rank alone (fem/ystar.hpp), reduced to what the table keeps.
// Its flags are those of the crack lengths the fitted minimum uses (the 5 around the smallest
// sample, as fem::fit_minimum), plus minimum_at_range_edge and unconverged.
nlohmann::json compute_member(const Specimen&     s,
                              const ParameterSet& fp,
                              const ParameterSet& mp,
                              const std::string&  work)
{
  const double cpu0 = process_cpu_seconds();
  const auto   t0   = std::chrono::steady_clock::now();
  const auto   r    = fem::compute_ystar(s, fp, mp, work);
  std::filesystem::remove_all(work);
  std::size_t imin = 0;
  for (std::size_t i = 0; i < r.curve.size(); ++i)
    if (r.curve[i].Y_energy < r.curve[imin].Y_energy)
      imin = i;
  std::set<std::string> flags;
  std::size_t           max_dofs = 0;
  nlohmann::json        curve    = nlohmann::json::array();
  for (std::size_t i = 0; i < r.curve.size(); ++i)
  {
    const auto& p = r.curve[i];
    max_dofs      = std::max(max_dofs, p.n_dofs);
    if (!p.converged)
      flags.insert("unconverged");
    if (i + 2 >= imin && i <= imin + 2)
      for (const auto& f : p.flags)
        flags.insert(f.substr(0, f.find(':')));
    curve.push_back({{"alpha", p.alpha}, {"Y_energy", p.Y_energy}, {"Y_mid", p.Y_mid},
                     {"Y_meanK", p.Y_meanK}, {"n_dofs", p.n_dofs}, {"flags", p.flags}});
  }
  if (!r.minima[0].interior)
    flags.insert("minimum_at_range_edge");
  const double cpu = process_cpu_seconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json result = {{"specimen", s.name},
          {"alpha0", s.alpha0},
          {"alpha1", s.alpha1},
          {"alphaB", s.alphaB},
          {"R_m", s.R},
          {"B_m", s.B},
          {"P_N", s.Pmax},
          {"ymin_energy", r.minima[0].ymin},
          {"alpha_m_energy", r.minima[0].alpha_m},
          {"minimum_interior", r.minima[0].interior},
          {"ymin_mid", r.minima[1].ymin},
          {"alpha_m_mid", r.minima[1].alpha_m},
          {"ymin_meanK", r.minima[2].ymin},
          {"alpha_m_meanK", r.minima[2].alpha_m},
          {"flags", std::vector<std::string>(flags.begin(), flags.end())},
          {"max_dofs", max_dofs},
          {"curve", curve}};
  return {{"result", result}, {"cost", {{"cpu_s", cpu}, {"wall_s", wall}}}};
}

compare::TableRow row_from(const compare::TableMember& m, const nlohmann::json& j,
                           const nlohmann::json& cost)
{
  compare::TableRow r;
  r.member         = m;
  r.ymin_energy    = j.at("ymin_energy").get<double>();
  r.alpha_m_energy = j.at("alpha_m_energy").get<double>();
  r.ymin_mid       = j.at("ymin_mid").get<double>();
  r.alpha_m_mid    = j.at("alpha_m_mid").get<double>();
  r.ymin_meanK     = j.at("ymin_meanK").get<double>();
  r.alpha_m_meanK  = j.at("alpha_m_meanK").get<double>();
  r.interior       = j.at("minimum_interior").get<bool>();
  r.flags          = j.at("flags").get<std::vector<std::string>>();
  r.cpu_s          = cost.value("cpu_s", 0.0);
  r.wall_s         = cost.value("wall_s", 0.0);
  r.max_dofs       = j.at("max_dofs").get<std::size_t>();
  return r;
}

/// The values of a parameter set as "name = value" lines (no doc strings: rewording a doc
/// keeps the members; any changed or added value recomputes them).
std::string values_text(const ParameterSet& p)
{
  std::ostringstream os;
  os.precision(17);
  for (const auto& e : p.entries())
  {
    os << e.name << " = ";
    if (e.kind == ParameterSet::Kind::text)
      os << e.text;
    else
      os << e.number;
    os << "\n";
  }
  return os.str();
}

/// The key of a member: its geometry and every parameter value that reaches compute_ystar.
std::string member_key(const Specimen& s, const ParameterSet& fp, const ParameterSet& mp)
{
  std::ostringstream k;
  k.precision(17);
  k << member_format << "; R " << s.R << " B " << s.B << " a0 " << s.alpha0 << " a1 " << s.alpha1
    << " aB " << s.alphaB << " P " << s.Pmax << "; parameters "
    << fnv1a(values_text(fp) + values_text(mp));
  return k.str();
}

/// A uniform number in [0, 1) from 32 bits of mt19937 (the same on every platform, unlike
/// std::uniform_real_distribution).
double uniform(std::mt19937& rng) { return (double(rng()) + 0.5) / 4294967296.0; }
} // namespace

void table_member_defaults(ParameterSet& fp)
{
  // the table's own defaults, where a parameter file did not set the key
  const auto set_default = [&](const char* key, const char* value)
  {
    for (const auto& e : fp.entries())
      if (e.name == key && !e.set_by_file)
        fp.set(key, value, "ystar-table default");
  };
  set_default("ystar.n_alpha", "10");
  set_default("ystar.morph_check", "0");
  set_default("ystar.compliance", "off"); // two more solves per crack length; not tabulated
  fp.set("ystar.mpi_mode", "serial", "ystar-table (each member on one rank)");
}

Specimen table_specimen(const std::string& name, double alpha0, double alpha1, double alphaB,
                        const compare::TableGrid& grid)
{
  Specimen s;
  s.name   = name;
  s.R      = grid.R;
  s.alpha0 = alpha0;
  s.alpha1 = alpha1;
  s.alphaB = alphaB;
  s.B      = alphaB * grid.R;
  s.Pmax   = grid.line_load * s.B;
  return s;
}

TableRunResult run_ystar_table(const TableRunOptions& opt)
{
  TableRunResult res;
  namespace fs = std::filesystem;
  const fs::path out(opt.out);
  // 1. the members: the grid, then the held-out geometries and the reference specimens
  const auto grid = compare::table_members(opt.grid, opt.range);
  std::vector<Specimen>       specimens;
  std::vector<EnsembleMember> members;
  for (const auto& m : grid)
  {
    specimens.push_back(table_specimen(m.id, m.alpha0, m.alpha1, m.alphaB, opt.grid));
    members.push_back({m.id, member_key(specimens.back(), opt.fem_params, opt.mesh_params)});
  }
  std::mt19937 rng(opt.seed);
  const auto&  G = opt.grid;
  std::vector<Specimen> extra;
  for (int k = 0; k < opt.held_out; ++k)
  {
    const double a0 = G.alpha0_min + uniform(rng) * (G.alpha0_max - G.alpha0_min);
    const double aB = G.alphaB_min + uniform(rng) * (G.alphaB_max - G.alphaB_min);
    const double lo = compare::alpha1_lower(a0, aB, G), hi = compare::alpha1_upper(aB, G, opt.range);
    const double a1 = lo + uniform(rng) * (hi - lo);
    char         name[64];
    std::snprintf(name, sizeof name, "held_out_%02d_seed_%u", k + 1, opt.seed);
    extra.push_back(table_specimen(name, a0, a1, aB, G));
  }
  for (const auto& s : opt.references)
    extra.push_back(s);
  std::vector<EnsembleMember> extra_members;
  for (const auto& s : extra)
    extra_members.push_back({s.name, member_key(s, opt.fem_params, opt.mesh_params)});

  // 2. the ensembles (every rank; one file per member)
  const auto compute = [&](const std::vector<Specimen>& ss)
  {
    return [&opt, &out, list = &ss](std::size_t i)
    {
      const Specimen& s = (*list)[i];
      return compute_member(s, opt.fem_params, opt.mesh_params, (out / "work" / s.name).string());
    };
  };
  EnsembleOptions eo;
  eo.folder        = (out / "members").string();
  eo.max_new       = opt.max_new;
  eo.label         = "ystar-table grid";
  res.grid_report  = run_ensemble(members, compute(specimens), eo);
  eo.folder        = (out / "checks").string();
  eo.max_new       = opt.max_new < 0 ? -1 : std::max<long>(0, opt.max_new - long(res.grid_report.n_computed));
  eo.label         = "ystar-table checks";
  res.extra_report = run_ensemble(extra_members, compute(extra), eo);
  res.complete     = res.grid_report.complete && res.extra_report.complete;
  if (!res.complete)
    return res;

  // 3. the table and its closed forms (every rank reads the same files)
  res.table.grid  = opt.grid;
  res.table.range = opt.range;
  for (std::size_t i = 0; i < grid.size(); ++i)
  {
    const auto j = read_member((out / "members").string(), members[i]);
    res.table.rows.push_back(
        row_from(grid[i], *j, read_member_cost((out / "members").string(), members[i])));
    res.cpu_s_total += res.table.rows.back().cpu_s;
    res.cpu_s_max = std::max(res.cpu_s_max, res.table.rows.back().cpu_s);
  }
  std::error_code ec;
  fs::remove_all(out / "work", ec); // the members' meshes are gone already; the empty folders too
  res.uv     = compare::fit_uv(res.table);
  // a small table (a test, a subset) cannot carry the requested degree: the highest it can
  int degree = opt.smooth_degree;
  while (degree > 1 && (degree + 1) * (degree + 2) * (degree + 3) / 6 > int(res.table.rows.size()))
    --degree;
  res.smooth = compare::fit_smooth(res.table, degree);

  // 4. the held-out geometries and the references against the table and the closed forms
  for (std::size_t i = 0; i < extra.size(); ++i)
  {
    const auto j = read_member((out / "checks").string(), extra_members[i]);
    HeldOutRow h;
    h.name   = extra[i].name;
    h.alpha0 = extra[i].alpha0, h.alpha1 = extra[i].alpha1, h.alphaB = extra[i].alphaB;
    h.direct = j->at("ymin_energy").get<double>();
    h.flags  = j->at("flags").get<std::vector<std::string>>();
    const auto L = compare::ystar_table_value(res.table, h.alpha0, h.alpha1, h.alphaB);
    h.table      = L.inside ? L.ymin : 0;
    h.uv         = compare::uv_value(res.uv, res.table, h.alpha0, h.alpha1, h.alphaB);
    h.smooth     = compare::smooth_value(res.smooth, h.alpha0, h.alpha1, h.alphaB);
    (i < std::size_t(opt.held_out) ? res.held_out : res.references).push_back(h);
  }
  return res;
}
} // namespace ccnbd::pipeline
