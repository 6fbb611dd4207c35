#include "ccnbd/meshes/mesh_info.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/output.hpp"

#include <fstream>

namespace ccnbd::meshes
{
std::string to_string(Model model)
{
  switch (model)
  {
  case Model::full:
    return "full";
  case Model::half:
    return "half";
  case Model::quarter:
    return "quarter";
  case Model::eighth:
    return "eighth";
  }
  return "?";
}

Model model_from_string(const std::string& name)
{
  for (const Model m : {Model::full, Model::half, Model::quarter, Model::eighth})
    if (to_string(m) == name)
      return m;
  throw InputError("model: value '" + name +
                   "' is not one of the valid choices (full, half, quarter, eighth)");
}

std::string sidecar_path(const std::string& msh_path)
{
  const auto dot   = msh_path.rfind('.');
  const auto slash = msh_path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return msh_path + ".json";
  return msh_path.substr(0, dot) + ".json";
}

nlohmann::json to_json(const MeshInfo& m)
{
  nlohmann::json fronts = nlohmann::json::array();
  for (const auto& f : m.fronts)
  {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : f)
      pts.push_back({p[0], p[1], p[2]});
    fronts.push_back(pts);
  }
  return {{"msh_path", m.msh_path},
          {"model", to_string(m.model)},
          {"units", "SI (m, m^2, s)"},
          {"geometry",
           {{"R", m.R}, {"B", m.B}, {"a0", m.a0}, {"a1", m.a1}, {"Rs", m.Rs}, {"zc", m.zc}}},
          {"crack_kind", m.crack_kind},
          {"crack_length", m.crack_length},
          {"kerf_width", m.kerf_width},
          {"load_half_width", m.load_half_width},
          {"fronts", fronts},
          {"h_front", m.h_front},
          {"h_global", m.h_global},
          {"refine_radius", m.refine_radius},
          {"grading_distance", m.grading_distance},
          {"tags",
           {{"material", material_tag},
            {"outer_surface", outer_surface},
            {"load_patch", load_patch},
            {"crack_face", crack_face},
            {"ligament", ligament},
            {"symmetry_z", symmetry_z},
            {"symmetry_x", symmetry_x},
            {"kerf_wall", kerf_wall},
            {"front_curve", front_curve_tag},
            {"notch_edge_curve", notch_edge_curve_tag}}},
          {"n_tets", m.n_tets},
          {"n_nodes", m.n_nodes},
          {"n_crack_triangles", m.n_crack_triangles},
          {"n_front_segments", m.n_front_segments},
          {"crack_area", m.crack_area},
          {"crack_area_exact", m.crack_area_exact},
          {"front_length", m.front_length},
          {"front_length_exact", m.front_length_exact},
          {"quality_mean_ratio_min", m.quality_min},
          {"quality_mean_ratio_max", m.quality_max},
          {"generation_time_s", m.generation_time_s}};
}

MeshInfo mesh_info_from_json(const nlohmann::json& j, const std::string& where)
{
  const auto num = [&](const nlohmann::json& o, const char* key)
  {
    if (!o.contains(key) || !o.at(key).is_number())
      throw InputError(where + ": member '" + key + "' is missing or not a number");
    return o.at(key).get<double>();
  };
  MeshInfo m;
  try
  {
    m.msh_path    = j.at("msh_path").get<std::string>();
    m.model       = model_from_string(j.at("model").get<std::string>());
    const auto& g = j.at("geometry");
    m.R = num(g, "R"), m.B = num(g, "B"), m.a0 = num(g, "a0"), m.a1 = num(g, "a1");
    m.Rs = num(g, "Rs"), m.zc = num(g, "zc");
    m.crack_kind         = j.at("crack_kind").get<std::string>();
    m.crack_length       = num(j, "crack_length");
    m.kerf_width         = num(j, "kerf_width");
    m.load_half_width    = num(j, "load_half_width");
    m.h_front            = num(j, "h_front");
    m.h_global           = num(j, "h_global");
    m.refine_radius      = num(j, "refine_radius");
    m.grading_distance   = num(j, "grading_distance");
    m.n_tets             = j.at("n_tets").get<std::size_t>();
    m.n_nodes            = j.at("n_nodes").get<std::size_t>();
    m.n_crack_triangles  = j.at("n_crack_triangles").get<std::size_t>();
    m.n_front_segments   = j.at("n_front_segments").get<std::size_t>();
    m.crack_area         = num(j, "crack_area");
    m.crack_area_exact   = num(j, "crack_area_exact");
    m.front_length       = num(j, "front_length");
    m.front_length_exact = num(j, "front_length_exact");
    m.quality_min        = num(j, "quality_mean_ratio_min");
    m.quality_max        = num(j, "quality_mean_ratio_max");
    m.generation_time_s  = num(j, "generation_time_s");
    for (const auto& f : j.at("fronts"))
    {
      m.fronts.emplace_back();
      for (const auto& p : f)
        m.fronts.back().push_back(
            {p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
    }
  }
  catch (const nlohmann::json::exception& e)
  {
    throw InputError(where + ": not a mesh sidecar: " + e.what());
  }
  return m;
}

MeshInfo read_mesh_info(const std::string& json_path)
{
  std::ifstream in(json_path);
  if (!in)
    throw InputError(json_path + ": cannot open the mesh sidecar");
  nlohmann::json j;
  try
  {
    in >> j;
  }
  catch (const nlohmann::json::exception& e)
  {
    throw InputError(json_path + ": not valid JSON: " + e.what());
  }
  if (!j.contains("mesh"))
    throw InputError(json_path + ": member 'mesh' is missing (not a mesh sidecar)");
  return mesh_info_from_json(j.at("mesh"), json_path);
}

void write_mesh_info(const std::string& json_path,
                     const MeshInfo&    info,
                     const std::string& command_line)
{
  write_json_summary(json_path, {{"mesh", to_json(info)}}, command_line);
}
} // namespace ccnbd::meshes
