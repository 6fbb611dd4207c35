// Outputs of the Y* sweep (ystar.hpp): ystar.json content and front_K.csv.
#include "ccnbd/fem/elasticity.hpp"
#include "ccnbd/fem/ystar.hpp"

#include <cmath>
#include <sstream>

namespace ccnbd::fem
{
nlohmann::json to_json(const YstarResult& r)
{
  nlohmann::json j;
  j["specimen"]    = r.specimen.name;
  j["assumption"]  = "straight-through crack (STCA), 1/8 model, plane-strain E' along the front";
  j["P_N"]         = r.P;
  j["E_prime_Pa"]  = r.E_prime;
  j["load_model"]  = {{"type", "Hertz line contact pressure p0 sqrt(1 - (y/b)^2)"},
                      {"hertz_half_width_m", r.contact.half_width},
                      {"half_width_used_m", r.patch_half_width},
                      {"half_angle_deg", r.contact.half_angle_rad * 180 / M_PI},
                      {"peak_pressure_Pa", r.contact.peak_pressure_Pa}};
  j["definitions"] = {
      {"energy", "Y* = B sqrt(D)/P sqrt(E' G_avg), G_avg = int J ds / L (STCA calibrations)"},
      {"mid", "Y* = B sqrt(D)/P K(z = 0) from J (mid-thickness)"},
      {"meanK", "Y* = B sqrt(D)/P mean over the front of K_I (interaction integral)"},
      {"compliance",
       r.compliance_mode == "polyfit"
           ? "Y* = B sqrt(D)/P sqrt(E' G), G = 2 dU_model/dA_model (polynomial fit of U(A) across "
             "the meshes of the crack lengths)"
           : "Y* = B sqrt(D)/P sqrt(E' G), G = (P^2/2) dC/dA = -dPi/dA on the mesh of each crack "
             "length morphed by +-delta along the crack (whole front, ends along the saw-cut "
             "edge; ystar.compliance = morph)"},
      {"morph",
       "Y* = B sqrt(D)/P sqrt(E' G), G = 2 (U(+delta) - U(-delta))/(2 delta L): vertices near "
       "the front moved by delta q along the crack (same mesh; ystar.morph_check = 1; L = int q ds, "
       "end points excluded unless ystar.morph_ends = 1)"}};
  for (const auto& m : r.minima)
    j["minima"][m.definition] = {{"ymin", m.ymin}, {"alpha_m", m.alpha_m}, {"fitted", m.interior}};
  j["ymin"]       = r.minima.at(0).ymin;
  j["alpha_m"]    = r.minima.at(0).alpha_m;
  j["definition"] = "energy";
  if (r.specimen.ymin.count("wang2013"))
  {
    const double w = r.specimen.ymin.at("wang2013");
    j["wang2013"]  = {{"ymin", w}, {"difference_percent", 100 * (r.minima.at(0).ymin / w - 1)}};
  }
  for (const auto& p : r.curve)
  {
    nlohmann::json c = {
        {"alpha", p.alpha},
        {"a_m", p.a},
        {"b_m", p.b},
        {"Y_energy", p.Y_energy},
        {"Y_mid", p.Y_mid},
        {"Y_meanK", p.Y_meanK},
        {"Y_compliance", p.Y_compliance > 0 ? nlohmann::json(p.Y_compliance) : nlohmann::json()},
        {"Y_morph", p.G_morph > 0 ? nlohmann::json(p.Y_morph) : nlohmann::json()},
        {"G_avg_J_per_m2", p.G_avg},
        {"G_morph_J_per_m2", p.G_morph > 0 ? nlohmann::json(p.G_morph) : nlohmann::json()},
        {"G_morph_ref_J_per_m2",
         p.G_morph > 0 ? nlohmann::json(p.G_morph_ref) : nlohmann::json()},
        {"U_model_J", p.U_model},
        {"int_J_J_per_m", p.int_J},
        {"ring_spread", p.ring_spread},
        {"dofs", p.n_dofs},
        {"cells", p.n_cells},
        {"iterations", p.iterations},
        {"converged", p.converged},
        {"flags", p.flags}};
    c["timing"] = {{"mesh_s", p.t_mesh},
                   {"read_s", p.t_read},
                   {"dof_setup_s", p.t_setup},
                   {"assembly_s", p.t_assemble},
                   {"amg_setup_s", p.t_precondition},
                   {"cg_solve_s", p.t_solve},
                   {"integrals_s", p.t_integrals},
                   {"total_s", p.t_total}};
    c["amg_nodal"] = p.amg_nodal;
    j["curve"].push_back(c);
  }
  // time split summed over the solves of the curve (the extra solve at alpha_m for the VTU
  // is counted separately); wall_s is the whole call
  const char*    keys[] = {"mesh_s",
                           "read_s",
                           "dof_setup_s",
                           "assembly_s",
                           "amg_setup_s",
                           "cg_solve_s",
                           "integrals_s",
                           "curve_solves_s"};
  double         sum[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (const auto& p : r.curve)
  {
    const double v[] = {p.t_mesh,
                        p.t_read,
                        p.t_setup,
                        p.t_assemble,
                        p.t_precondition,
                        p.t_solve,
                        p.t_integrals,
                        p.t_total};
    for (int k = 0; k < 8; ++k)
      sum[k] += v[k];
  }
  nlohmann::json tot;
  for (int k = 0; k < 8; ++k)
    tot[keys[k]] = sum[k];
  tot["n_solves"]           = r.curve.size();
  tot["vtu_solve_s"]        = r.t_vtu;
  double t_morph = 0, worst_morph = 0;
  for (const auto& p : r.curve)
    if (p.G_morph > 0)
    {
      t_morph += p.t_morph;
      if (std::abs(p.G_morph / p.G_morph_ref - 1) > std::abs(worst_morph))
        worst_morph = p.G_morph / p.G_morph_ref - 1;
    }
  tot["morph_check_s"] = t_morph;
  if (t_morph > 0)
    j["morph_check"] = {{"worst_relative_difference", worst_morph},
                        {"definition",
                         "G_morph/G_morph_ref - 1 over the curve, largest in magnitude (G_morph_ref: "
                         "the domain integral with the morph's q)"}};
  tot["wall_s"]             = r.wall_s;
  j["timing"]               = tot;
  j["wall_s"]    = r.wall_s;
  j["mpi_ranks"] = model_size();
  j["mpi_mode"]  = r.alpha_parallel ? "alphas" : "solve";
  j["nu"]        = r.E_prime > 0 ? r.nu : 0.0;
  if (!r.vtu_path.empty())
    j["vtu"] = r.vtu_path;
  return j;
}

std::string front_csv(const YstarResult& r)
{
  std::ostringstream os;
  os.precision(10);
  os << "alpha,point,x_m,z_m,s_m,J_J_per_m2,K_J_Pa_sqrt_m,K_I_Pa_sqrt_m,Ystar_local,"
        "ring_spread,end_point,on_free_surface,rings_disagree\n";
  const double scale = r.specimen.B * std::sqrt(r.specimen.D()) / r.P;
  for (const auto& p : r.curve)
    for (std::size_t i = 0; i < p.front.size(); ++i)
    {
      const auto& f = p.front[i];
      os << p.alpha << "," << i << "," << f.x[0] << "," << f.x[2] << "," << f.s << "," << f.J_avg
         << "," << f.K_J << "," << f.K_I_avg << "," << scale * f.K_J << "," << f.ring_spread << ","
         << f.end_point << "," << f.on_free_surface << "," << f.rings_disagree << "\n";
    }
  return os.str();
}
} // namespace ccnbd::fem

