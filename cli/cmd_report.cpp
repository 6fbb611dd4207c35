// ccnbd report: the comparison report for a set of CCNBD specimens.
#include "commands.hpp"

#include "ccnbd/compare/report.hpp"
#include "ccnbd/core/error.hpp"
#include "ccnbd/core/log.hpp"
#include "ccnbd/core/reference.hpp"

#include <filesystem>

namespace ccnbd::cli
{
namespace
{
// A method of the comparison that this build cannot run yet: its cells say so, with the reason.
compare::Method pending(const std::string& key, const std::string& label, const std::string& why,
                        const std::string& paper_key = "")
{
  compare::Method m;
  m.key       = key;
  m.label     = label;
  m.source    = why;
  m.paper_key = paper_key;
  m.run       = [why](const Specimen&) {
    compare::MethodResult r;
    r.reason = why;
    return r;
  };
  return m;
}

void add_report(CLI::App& app, Common& common)
{
  struct Options
  {
    std::string specimens, out = "out/report", reference;
  };
  auto  opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
    "report",
    "The comparison report: K_IC of every specimen by every method (ISRM and Wang et al. Y* from "
    "the specimen file, our FEM under STCA and with curved fronts, the DEM G-method, the "
    "cohesive model) against the SCB reference; writes report.html, report.md, results.json, "
    "the CSVs behind every figure and the figures.");
  cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file (lengths in mm, load in N)")
    ->required()
    ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "output directory")->capture_default_str();
  cmd->add_option("--reference", opt->reference,
                  "reference values (quantity,value,unit,source); default: data/reference-kic.csv "
                  "next to the specimen file")
    ->check(CLI::ExistingFile);
  cmd->callback([opt, &common] {
    const auto set = read_specimens(opt->specimens);
    const auto ref_path =
      opt->reference.empty()
        ? (std::filesystem::path(opt->specimens).parent_path() / "reference-kic.csv").string()
        : opt->reference;
    const auto  refs = read_reference_values(ref_path);
    const auto  it   = refs.find("kic_scb_dazhou_mean");
    if (it == refs.end())
      throw InputError(ref_path + ": no quantity 'kic_scb_dazhou_mean' (the SCB reference K_IC)");
    auto methods = compare::file_ystar_methods(set);
    methods.push_back(pending("fem_stca", "our FEM, STCA Y*_min",
                              "not available in this build yet (issue 10: ccnbd ystar)"));
    methods.push_back(pending("fem_curved", "our FEM, DEM critical front",
                              "not available in this build yet (issue 7: curved-front Y*)"));
    methods.push_back(pending("fem_isok", "our FEM, iso-K front",
                              "not available in this build yet (issue 7: iso-K front)"));
    methods.push_back(pending("g_method", "DEM G-method",
                              "not available in this build yet (issues 4 and 6: ccnbd dem run, "
                              "ccnbd gmethod)",
                              "g_method"));
    methods.push_back(pending("cohesive", "cohesive-crack model",
                              "not available in this build yet (issue 8: ccnbd cohesive)"));
    auto report = compare::build_report(set, methods, it->second.value, it->second.source);
    compare::write_report(report, opt->out, common.command_line);
    log::info("wrote " + opt->out + "/report.html, report.md, results.json");
  });
}
} // namespace

static const Registrar registrar("90-report", add_report);
} // namespace ccnbd::cli
