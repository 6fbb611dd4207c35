// The tiny synthetic scenes and scratch folders of the calibration tests (test_calibrate.cpp,
// test_calibrated_material.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <unistd.h>

namespace ccnbd::test
{
inline const std::string strength_scene = CCNBD_SOURCE_DIR "/data/scenes/brazilian-synthetic.toml";
inline const std::string modulus_scene  = CCNBD_SOURCE_DIR "/data/scenes/ucs-synthetic.toml";

/// An empty folder of this test process under the temporary directory: <tmp>/ccnbd-test-<what>-<pid>-<name>.
inline std::string scratch(const std::string& what, const std::string& name, bool create)
{
  namespace fs     = std::filesystem;
  const fs::path d = fs::temp_directory_path() /
                     ("ccnbd-test-" + what + "-" + std::to_string(getpid()) + "-" + name);
  fs::remove_all(d);
  if (create)
    fs::create_directories(d);
  return d.string();
}
} // namespace ccnbd::test
