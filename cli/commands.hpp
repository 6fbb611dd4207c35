// The `ccnbd` subcommands. Each cmd_*.cpp file adds one subcommand through a static registrar,
// so a new command is one new file (cli/CMakeLists.txt picks up cmd_*.cpp):
//   static const ccnbd::cli::Registrar reg("20-kic", [](CLI::App& app, Common& c) { ... });
// The key orders the commands in --help.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <string>

namespace ccnbd::cli
{
/// Options shared by every subcommand.
struct Common
{
  bool        quiet = false;
  std::string command_line;
};

/// Thrown by a command that ends on purpose with a status other than 0 (e.g. 3: an ensemble
/// stopped by --max-members before it was complete); main() returns `status`, prints nothing.
struct ExitStatus
{
  int status = 0;
  explicit ExitStatus(int s) : status(s) {}
};

using AddCommand = std::function<void(CLI::App&, Common&)>;

/// All registered commands, ordered by key.
std::map<std::string, AddCommand>& registry();

struct Registrar
{
  Registrar(const std::string& key, AddCommand add) { registry().emplace(key, std::move(add)); }
};

/// Sub-commands of one command (e.g. "dem"), ordered by key; the parent's add function calls
/// add_subcommands(parent_app, "dem", common), so `ccnbd dem calibrate` can live in its own file.
std::map<std::string, AddCommand>& subregistry(const std::string& parent);

struct SubRegistrar
{
  SubRegistrar(const std::string& parent, const std::string& key, AddCommand add)
  {
    subregistry(parent).emplace(key, std::move(add));
  }
};

/// Adds every sub-command registered under `parent` to `app`.
inline void add_subcommands(CLI::App& app, const std::string& parent, Common& common)
{
  for (auto& [key, add] : subregistry(parent))
    add(app, common);
}
} // namespace ccnbd::cli
