// ccnbd kic: K_IC = P_max/(B sqrt(D)) Y*_min (Eq. 1) for every specimen and Y* column.
#include "commands.hpp"

#include "ccnbd/compare/kic.hpp"
#include "ccnbd/compare/validity.hpp"
#include "ccnbd/compare/ystar_table.hpp"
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
    std::string specimens, json, table, validity = "data/isrm-ccnbd-validity.csv";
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
  cmd->add_option("--ystar-table", opt->table,
                  "also Y*_min from a table of ccnbd ystar-table (the shipped one: "
                  "data/ccnbd-ystar-table.csv): methods 'table' (interpolated) and 'table_uv' "
                  "(u exp(v alpha1)); a specimen outside its range is flagged with the nearest "
                  "valid geometry and gets no table K_IC")
    ->check(CLI::ExistingFile);
  cmd->add_option("--validity", opt->validity,
                  "the validity range the table was built on (relative to the current folder)")
    ->capture_default_str();
  cmd->callback([opt, &common] {
    SpecimenSet set = read_specimens(opt->specimens);
    nlohmann::json table_flags = nlohmann::json::array();
    if (!opt->table.empty())
    {
      const auto t = compare::read_ystar_table(opt->table,
                                               compare::read_validity_range(opt->validity));
      for (const auto& f : compare::add_table_ystar(set, t))
      {
        log::warning(f);
        table_flags.push_back(f);
      }
    }
    const auto table = compare::kic_table(set);
    if (set.ymin_methods.empty())
      log::warning(opt->specimens + ": no Ymin_<method> column, nothing to compute");
    std::cout << compare::to_text(table);
    if (!opt->json.empty())
    {
      auto j = compare::to_json(table, set);
      if (!opt->table.empty())
        j["ystar_table"] = {{"file", opt->table}, {"flags", table_flags}};
      write_json_summary(opt->json, j, common.command_line);
      log::info("wrote " + opt->json);
    }
  });
}
} // namespace

static const Registrar registrar("20-kic", add_kic);
} // namespace ccnbd::cli
