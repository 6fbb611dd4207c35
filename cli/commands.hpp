// The `ccnbd` subcommands. Each file adds one subcommand to the application.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace ccnbd::cli
{
/// Options shared by every subcommand.
struct Common
{
  bool        quiet = false;
  std::string command_line;
};

void add_kic(CLI::App& app, Common& common);
void add_geometry(CLI::App& app, Common& common);
void add_dem(CLI::App& app, Common& common);
} // namespace ccnbd::cli
