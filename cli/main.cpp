// ccnbd: fracture toughness of rock from the cracked chevron notched Brazilian disc test.
#include "commands.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/version.hpp"

#include <iostream>

namespace ccnbd::cli
{
std::map<std::string, AddCommand>& registry()
{
  static std::map<std::string, AddCommand> r;
  return r;
}

std::map<std::string, AddCommand>& subregistry(const std::string& parent)
{
  static std::map<std::string, std::map<std::string, AddCommand>> r;
  return r[parent];
}
} // namespace ccnbd::cli

int main(int argc, char** argv)
{
  using namespace ccnbd;
  cli::Common common;
  for (int i = 0; i < argc; ++i)
    common.command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{"ccnbd " + version_string() +
               "\nMode-I fracture toughness K_IC of rock from the ISRM cracked chevron notched "
               "Brazilian disc (CCNBD) test, by several independent methods side by side.\n"
               "Files hold SI units unless a column or option name says otherwise (e.g. R_mm: "
               "millimetres). Run 'ccnbd <command> --help' for each command."};
  app.require_subcommand(1);
  app.fallthrough(); // global options (--quiet) may follow the command
  app.set_version_flag("--version", version_string());
  app.add_flag("-q,--quiet", common.quiet, "no progress or info messages (warnings still shown)");
  app.parse_complete_callback([&] { log::set_quiet(common.quiet); });

  for (auto& [key, add] : cli::registry())
    add(app, common);

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e);
  }
  catch (const cli::ExitStatus& e)
  {
    return e.status;
  }
  catch (const InputError& e)
  {
    std::cerr << "ccnbd: error: " << e.what() << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "ccnbd: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
