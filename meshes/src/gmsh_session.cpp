#include "ccnbd/meshes/gmsh_session.hpp"

#include "ccnbd/core/log.hpp"

#include <gmsh.h>

namespace ccnbd::meshes
{
namespace
{
std::mutex& gmsh_mutex()
{
  static std::mutex m;
  return m;
}
} // namespace

GmshModel::GmshModel(const std::string& name) : lock_(gmsh_mutex())
{
  static bool initialized = false;
  if (!initialized)
  {
    gmsh::initialize(0, nullptr, false);
    initialized = true;
  }
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::logger::start();
  gmsh::model::add(name);
}

GmshModel::~GmshModel()
{
  try
  {
    std::vector<std::string> messages;
    gmsh::logger::get(messages);
    gmsh::logger::stop();
    for (const auto& m : messages)
      if (m.rfind("Warning", 0) == 0 || m.rfind("Error", 0) == 0)
        log::debug("gmsh: " + m);
    gmsh::model::remove();
  }
  catch (...) // a destructor must not throw; the model is dropped with the next one otherwise
  {
  }
}

std::string GmshModel::last_error()
{
  std::string e;
  try
  {
    gmsh::logger::getLastError(e);
  }
  catch (...)
  {
  }
  return e;
}
} // namespace ccnbd::meshes
