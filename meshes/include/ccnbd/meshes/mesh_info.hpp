// The JSON sidecar of a mesh (MeshInfo of mesh_contract.hpp): written by meshes/, read by fem/.
#pragma once

#include "ccnbd/meshes/mesh_contract.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ccnbd::meshes
{
std::string to_string(Model model); ///< "full", "half", "quarter", "eighth"
/// The inverse; throws InputError naming the value and the valid choices.
Model model_from_string(const std::string& name);

/// The sidecar path of a mesh: "<dir>/<name>.msh" -> "<dir>/<name>.json".
std::string sidecar_path(const std::string& msh_path);

nlohmann::json to_json(const MeshInfo& info);
/// Throws InputError naming `where` and the missing or bad member.
MeshInfo mesh_info_from_json(const nlohmann::json& j, const std::string& where = "sidecar");
/// Reads a sidecar written by write_mesh_info (the "mesh" member of the file).
MeshInfo read_mesh_info(const std::string& json_path);
/// Writes the sidecar atomically, with provenance.
void write_mesh_info(const std::string& json_path,
                     const MeshInfo&    info,
                     const std::string& command_line = "");
} // namespace ccnbd::meshes
