// MPI gather of the Y* curve of an alpha-parallel run (ystar_internal.hpp): every rank's solved
// crack lengths are packed as JSON (doubles round-trip exactly through nlohmann's dump), gathered
// on every rank and sorted by alpha.
#include "ystar_internal.hpp"

#include <mpi.h>

#include <algorithm>

namespace ccnbd::fem
{
namespace
{
// One solved crack length as JSON (doubles round-trip exactly through nlohmann's dump), to
// gather the curve of an alpha-parallel run.
nlohmann::json point_to_json(const AlphaPoint& p)
{
  nlohmann::json j = {{"n", {p.alpha, p.a, p.b, p.Y_energy, p.Y_mid, p.Y_meanK, p.Y_compliance,
                             p.G_avg, p.U_model, p.int_J, p.ring_spread, p.t_mesh, p.t_read,
                             p.t_setup, p.t_assemble, p.t_precondition, p.t_solve, p.t_integrals,
                             p.t_total, p.G_morph, p.Y_morph, p.t_morph, p.G_morph_ref, p.G_compliance}},
                      {"i", {p.n_dofs, p.n_cells, std::size_t(p.iterations), std::size_t(p.converged),
                             std::size_t(p.amg_nodal)}},
                      {"flags", p.flags}};
  for (const auto& f : p.front)
    j["front"].push_back({{"x", f.x},
                          {"n", {f.s, f.weight, f.J_avg, f.K_I_avg, f.K_J, f.ring_spread}},
                          {"J", f.J},
                          {"K", f.K_I},
                          {"b",
                           {f.end_point, f.on_free_surface, f.rings_disagree, f.reaches_load_patch,
                            f.reaches_kerf}}});
  return j;
}

AlphaPoint point_from_json(const nlohmann::json& j)
{
  AlphaPoint  p;
  const auto& n = j.at("n");
  double* d[] = {&p.alpha, &p.a, &p.b, &p.Y_energy, &p.Y_mid, &p.Y_meanK, &p.Y_compliance,
                 &p.G_avg, &p.U_model, &p.int_J, &p.ring_spread, &p.t_mesh, &p.t_read,
                 &p.t_setup, &p.t_assemble, &p.t_precondition, &p.t_solve, &p.t_integrals,
                 &p.t_total, &p.G_morph, &p.Y_morph, &p.t_morph, &p.G_morph_ref, &p.G_compliance};
  for (std::size_t k = 0; k < std::size(d); ++k)
    *d[k] = n.at(k).get<double>();
  const auto& i = j.at("i");
  p.n_dofs      = i.at(0).get<std::size_t>();
  p.n_cells     = i.at(1).get<std::size_t>();
  p.iterations  = int(i.at(2).get<std::size_t>());
  p.converged   = i.at(3).get<std::size_t>() != 0;
  p.amg_nodal   = i.at(4).get<std::size_t>() != 0;
  p.flags       = j.at("flags").get<std::vector<std::string>>();
  if (j.contains("front"))
    for (const auto& f : j.at("front"))
    {
      FrontPointResult r;
      r.x                  = f.at("x").get<Vec3>();
      const auto& v        = f.at("n");
      r.s                  = v.at(0).get<double>();
      r.weight             = v.at(1).get<double>();
      r.J_avg              = v.at(2).get<double>();
      r.K_I_avg            = v.at(3).get<double>();
      r.K_J                = v.at(4).get<double>();
      r.ring_spread        = v.at(5).get<double>();
      r.J                  = f.at("J").get<std::vector<double>>();
      r.K_I                = f.at("K").get<std::vector<double>>();
      const auto& b        = f.at("b");
      r.end_point          = b.at(0).get<bool>();
      r.on_free_surface    = b.at(1).get<bool>();
      r.rings_disagree     = b.at(2).get<bool>();
      r.reaches_load_patch = b.at(3).get<bool>();
      r.reaches_kerf       = b.at(4).get<bool>();
      p.front.push_back(r);
    }
  return p;
}
} // namespace

std::vector<AlphaPoint> allgather_curve(const std::vector<AlphaPoint>& mine)
{
  std::vector<std::string> packed_points;
  for (const auto& p : mine)
    packed_points.push_back(point_to_json(p).dump());
  std::vector<AlphaPoint> curve;
  for (const auto& part : mpi_allgather(nlohmann::json(packed_points).dump()))
    for (const auto& sp : nlohmann::json::parse(part))
      curve.push_back(point_from_json(nlohmann::json::parse(sp.get<std::string>())));
  std::sort(curve.begin(),
            curve.end(),
            [](const AlphaPoint& a, const AlphaPoint& b) { return a.alpha < b.alpha; });
  return curve;
}
} // namespace ccnbd::fem
