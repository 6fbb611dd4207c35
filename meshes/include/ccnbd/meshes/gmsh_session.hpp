// gmsh for the whole process: gmsh is neither re-entrant nor thread-safe and must be initialized
// once, so every mesh generator holds a GmshModel while it talks to gmsh. The library never
// prints: General.Terminal is 0, messages go to ccnbd::log (debug) through the gmsh logger.
#pragma once

#include <mutex>
#include <string>

namespace ccnbd::meshes
{
class GmshModel
{
public:
  /// Waits for the process-wide gmsh lock, initializes gmsh on first use (no configuration
  /// files, General.Terminal 0, General.NumThreads 1 so that a mesh does not depend on the
  /// machine) and adds a fresh current model `name`.
  explicit GmshModel(const std::string& name);
  /// Removes the model and releases the lock.
  ~GmshModel();
  GmshModel(const GmshModel&)            = delete;
  GmshModel& operator=(const GmshModel&) = delete;

  /// gmsh's last error message ("" when none), for exceptions thrown by the caller.
  static std::string last_error();

private:
  std::unique_lock<std::mutex> lock_;
};
} // namespace ccnbd::meshes
