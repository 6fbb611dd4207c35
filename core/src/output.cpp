#include "ccnbd/core/output.hpp"

#include "ccnbd/core/version.hpp"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace ccnbd
{
// The content goes straight to `path.tmp.<pid>` (a checkpoint of the paper-resolution scene is
// 280 MB; it is not held in memory a second time), then a rename; on any failure, a throwing
// writer included, the temporary is removed and the target untouched.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& writer)
{
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path())
    fs::create_directories(target.parent_path(), ec);
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  try
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot write '" + path + "' (cannot create " + tmp + ")");
    writer(out);
    out.flush();
    if (!out)
      throw std::runtime_error("cannot write '" + path + "' (write to " + tmp + " failed)");
  }
  catch (...)
  {
    std::remove(tmp.c_str());
    throw;
  }
  fs::rename(tmp, target, ec);
  if (ec)
  {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + ec.message());
  }
}

void write_file_atomic(const std::string& path, const std::string& content)
{
  write_file_atomic(path, [&](std::ostream& out) { out << content; });
}

Provenance provenance(const std::string& command_line)
{
  Provenance p;
  p.toolkit_version = version_string();
  p.build_type      = build_type();
  std::time_t now   = std::time(nullptr);
  char        buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  p.time_utc = buf;
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  p.host         = host;
  p.command_line = command_line;
  return p;
}

nlohmann::json to_json(const Provenance& p)
{
  return {{"toolkit", p.toolkit_version},
          {"build_type", p.build_type},
          {"time_utc", p.time_utc},
          {"host", p.host},
          {"command", p.command_line}};
}

void write_json_summary(const std::string& path, nlohmann::json j, const std::string& command_line)
{
  j["provenance"] = to_json(provenance(command_line));
  write_file_atomic(path, j.dump(2) + "\n");
}
} // namespace ccnbd
