// The comparison report (issue: compare): K_IC of every specimen by every method, against the
// SCB reference of the same rock, with the paper's figures beside ours, the places where a method
// failed or was flagged, and the provenance of every number.
#pragma once

#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/specimen.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ccnbd::compare
{
/// The result of one method for one specimen. A method that did not run says why.
struct MethodResult
{
  bool                     computed = false;
  std::string              reason;       ///< why not computed
  double                   ystar = 0;    ///< Y* used or found (0: not applicable)
  double                   kic   = 0;    ///< [Pa*m^0.5]
  std::vector<std::string> flags;        ///< stability notes (validity range, R^2, ...)
  double                   wall_s = 0;
  nlohmann::json           details;      ///< method-specific numbers for results.json
};

/// One method of the report: a name, a label for people, and how it runs on a specimen.
struct Method
{
  std::string key;   ///< e.g. "isrm"
  std::string label; ///< e.g. "ISRM (Fowell 1995) Y*"
  std::string source; ///< how the number is obtained
  std::function<MethodResult(const Specimen&)> run;
  std::string paper_key; ///< KIC_<paper_key> column holding the paper's value, "" if none
};

struct MethodSummary2
{
  std::string key;
  int         n = 0;
  double      mean = 0, sd = 0;     ///< [Pa*m^0.5]
  double      vs_reference_percent = 0;
  bool        has_paper = false;
  double      paper_mean = 0;       ///< mean of the paper's values [Pa*m^0.5]
};

struct Report
{
  SpecimenSet                                             set;
  std::vector<Method>                                     methods;
  std::map<std::string, std::map<std::string, MethodResult>> results; ///< specimen -> method
  std::vector<MethodSummary2>                             summary;
  double                                                  reference_kic = 0; ///< SCB [Pa*m^0.5]
  std::string                                             reference_source;
  std::vector<std::pair<std::string, std::string>>        figures; ///< file name, caption
  double                                                  wall_s = 0;
};

/// The methods that use a Y* from the specimen file (Eq. 1): one per Ymin_<method> column.
std::vector<Method> file_ystar_methods(const SpecimenSet& set);

/// Runs every method on every specimen (a method that throws is recorded as not computed, with
/// the message), then the summary against the reference K_IC.
Report build_report(const SpecimenSet& set, std::vector<Method> methods, double reference_kic,
                    const std::string& reference_source);

nlohmann::json to_json(const Report& r);
std::string    to_markdown(const Report& r);
std::string    to_html(const Report& r, const std::map<std::string, std::string>& inline_svgs);

/// Writes report.md, report.html, results.json, kic_by_method.csv and the Fig. 8 chart
/// (kic_by_method.svg) into `dir`; every file atomically.
void write_report(Report& r, const std::string& dir, const std::string& command_line);
} // namespace ccnbd::compare
