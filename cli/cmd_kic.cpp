// ccnbd kic: K_IC = P_max/(B sqrt(D)) Y*_min (Eq. 1) for every specimen and Y* column.
#include "commands.hpp"

#include "ccnbd/compare/kic.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/output.hpp"
#include "ccnbd/core/specimen.hpp"

#include <iostream>

namespace ccnbd::cli
{
namespace
{
void add_kic(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string specimens, json;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
    "kic",
    "K_IC = P_max/(B*sqrt(D))*Y*_min (Eq. 1, ISRM 1995) for every specimen and every Y*_min "
    "column (Ymin_<method>) of a specimen file; prints a table, compares with published K_IC "
    "columns (KIC_<method>) and writes a JSON summary.");
  cmd->add_option("-s,--specimens", opt->specimens,
                  "specimen CSV file (format: docs/specimen-format.md; lengths in mm, load in N)")
    ->required()
    ->check(CLI::ExistingFile);
  cmd->add_option("--json", opt->json, "write the JSON summary here (SI units: Pa*m^0.5)");
  cmd->callback([opt, &common] {
    const SpecimenSet set   = read_specimens(opt->specimens);
    const auto        table = compare::kic_table(set);
    if (set.ymin_methods.empty())
      log::warning(opt->specimens + ": no Ymin_<method> column, nothing to compute");
    std::cout << compare::to_text(table);
    if (!opt->json.empty())
    {
      write_json_summary(opt->json, compare::to_json(table, set), common.command_line);
      log::info("wrote " + opt->json);
    }
  });
}
} // namespace

static const Registrar registrar("20-kic", add_kic);
} // namespace ccnbd::cli
