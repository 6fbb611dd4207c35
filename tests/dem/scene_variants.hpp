// Scene files for the DEM tests: the tiny Brazilian scene (data/scenes/brazilian-tiny.toml)
// with its [platen] and [run] sections replaced, written to a fresh folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace ccnbd::dem::test_scenes
{
inline const std::string tiny_scene = CCNBD_SOURCE_DIR "/data/scenes/brazilian-tiny.toml";

/// The tiny scene without its own [platen] and [run] sections, plus `extra` (which gives them),
/// as <tmp>/ccnbd_test_dem_<name>/scene.toml; returns that path.
inline std::string tiny_variant(const std::string& name, const std::string& extra)
{
  namespace fs   = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("ccnbd_test_dem_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  std::ifstream in(tiny_scene);
  std::string   out, line, section;
  while (std::getline(in, line))
  {
    if (!line.empty() && line[0] == '[')
      section = line;
    if (section != "[platen]" && section != "[run]")
      out += line + "\n";
  }
  out += "\n" + extra + "\n";
  std::ofstream((d / "scene.toml").string()) << out;
  return (d / "scene.toml").string();
}
} // namespace ccnbd::dem::test_scenes
