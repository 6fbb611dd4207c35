// Writing results: atomically (temporary file in the same folder, then rename), so that a failed
// run never leaves a half-written file behind.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <ostream>
#include <string>

namespace ccnbd
{
/// Writes `content` to `path` through `path.tmp.<pid>` and a rename. Creates missing parent
/// folders. Throws std::runtime_error (naming the path) on failure; the target is untouched then.
void write_file_atomic(const std::string& path, const std::string& content);

/// The same, with the content produced by `writer` into a stream. If `writer` throws, nothing is
/// written and the exception propagates.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& writer);

/// Provenance that goes into every JSON summary: toolkit version, build type, time (UTC), host.
struct Provenance
{
  std::string toolkit_version;
  std::string build_type;
  std::string time_utc;
  std::string host;
  std::string command_line;
};
Provenance provenance(const std::string& command_line = "");
nlohmann::json to_json(const Provenance& p);

/// A JSON summary: `j` with a "provenance" member added, written atomically (2-space indent).
void write_json_summary(const std::string& path, nlohmann::json j, const std::string& command_line);
} // namespace ccnbd
