// The comparison report (issue 9): K_IC of every specimen by every method, against the SCB
// reference of the same rock, with the paper's figures beside ours, the places where a method
// failed or was flagged, and the provenance of every number. docs/report.md.
#pragma once

#include "ccnbd/compare/validity.hpp"

#include "ccnbd/core/reference.hpp"
#include "ccnbd/core/specimen.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ccnbd::compare
{
/// A stability note of one method on one specimen: a short name of the check and the reason.
struct Flag
{
  std::string flag;   ///< e.g. "poor R^2", "validity range", "energy imbalance"
  std::string reason; ///< the details, naming the file they come from
};

/// The result of one method for one specimen. A method that did not run says why.
struct MethodResult
{
  bool              computed = false;
  std::string       reason;       ///< why not computed
  double            ystar = 0;    ///< Y* used or found (0: not applicable)
  double            kic   = 0;    ///< [Pa*m^0.5]
  double            kic_half_width = 0; ///< half-width of the cell's 95 % interval, 0: none [Pa*m^0.5]
  std::vector<Flag> flags;        ///< stability notes (validity range, R^2, ...)
  double            wall_s = 0;   ///< wall time of this stage in this report run
  double            compute_wall_s = 0; ///< wall time of the computation when it ran (cached: then)
  bool              cached = false;     ///< reused from the cache
  long              seed = -1;          ///< random seed of the run, -1: none
  /// Files the run left for figures and provenance, by role. Roles read by the report:
  ///   run_dir, parameters (used parameter file), ystar_json, front_K_csv (K along a front:
  ///   columns alpha, z_m and Ystar_local or K_I_Pa_sqrt_m), energy_csv, ae_events_csv,
  ///   force_displacement_csv, summary_json, gmethod_json, fronts_csv, energy_area_csv,
  ///   critical_front_csv (x_m, z_m polyline: the front this method calls critical).
  std::map<std::string, std::string> artifacts;
  nlohmann::json                     details; ///< method-specific numbers for results.json

  static MethodResult not_computed(const std::string& why)
  {
    MethodResult r;
    r.reason = why;
    return r;
  }
  void flag(const std::string& name, const std::string& why) { flags.push_back({name, why}); }
};

/// What a method may use besides its specimen: where to work and what ran before it.
struct MethodContext
{
  std::string out_dir;   ///< the report folder
  std::string cache_dir; ///< out_dir/cache: runs kept by input hash
  int         threads = 1;
  /// Results of the methods that ran before this one on the same specimen (in --methods order;
  /// e.g. fem_curved reads results_so_far->at("g_method").artifacts["critical_front_csv"]).
  const std::map<std::string, MethodResult>* results_so_far = nullptr;

  /// The result of an earlier method on this specimen, nullptr if it did not run before.
  const MethodResult* earlier(const std::string& key) const;
};

using MethodRun = std::function<MethodResult(const Specimen&, const MethodContext&)>;

/// One method of the report: a name, a label for people, and how it runs on a specimen.
struct Method
{
  std::string key;    ///< e.g. "isrm"
  std::string label;  ///< e.g. "ISRM (Fowell 1995) Y*"
  std::string source; ///< how the number is obtained
  MethodRun   run;
  std::string paper_key; ///< KIC_<paper_key> column holding the paper's value, "" if none
};

/// A method that this build cannot run: every cell says "not computed: <why>".
Method pending_method(const std::string& key, const std::string& label, const std::string& why,
                      const std::string& paper_key = "");

struct MethodSummary2
{
  std::string key;
  int         n = 0;
  double      mean = 0, sd = 0;     ///< [Pa*m^0.5]
  double      vs_reference_percent = 0;
  bool        has_paper = false;
  double      paper_mean = 0;       ///< mean of the paper's values [Pa*m^0.5]
};

/// A figure of the report: the SVG, the CSV behind it, or why it could not be drawn.
struct Figure
{
  std::string id;        ///< file stem: <id>.svg, <id>.csv
  std::string title;     ///< section heading
  std::string caption;
  std::string svg;       ///< empty: not computed
  std::string csv;       ///< the data behind the figure (SI units in the column names)
  std::string reason;    ///< why not computed
  bool        computed() const { return !svg.empty(); }
};

/// Where the report runs: what the provenance section states besides the toolkit version.
struct Machine
{
  std::string host, cpu_model, versions;
  unsigned    cores = 0;
};
Machine this_machine(const std::string& backend_versions = "");

struct Report
{
  SpecimenSet                                             set;
  std::vector<Method>                                     methods;
  std::map<std::string, std::map<std::string, MethodResult>> results; ///< specimen -> method
  std::vector<MethodSummary2>                             summary;
  double                                                  reference_kic = 0; ///< SCB [Pa*m^0.5]
  std::string                                             reference_source;
  std::vector<Figure>                                     figures;
  Machine                                                 machine;
  std::vector<std::pair<std::string, std::string>>        inputs; ///< role, path (input files)
  std::string                                             dir; ///< where it is written (links)
  double                                                  wall_s = 0;
};

/// The methods that use a Y* from the specimen file (Eq. 1): one per Ymin_<method> column.
/// `validity`: by method name, the geometric range of its Y* table; a specimen outside it is
/// computed and flagged "outside the Y* table's range" (stability section).
std::vector<Method> file_ystar_methods(const SpecimenSet&                          set,
                                       const std::map<std::string, ValidityRange>& validity = {});

/// Runs every method on every specimen (a method that throws is recorded as not computed, with
/// the message), then the summary against the reference K_IC. Progress per stage on stderr.
Report build_report(const SpecimenSet& set, std::vector<Method> methods, double reference_kic,
                    const std::string& reference_source, const MethodContext& context = {});

/// The stability table: one row per method and specimen that was not computed or flagged.
struct StabilityRow
{
  std::string method, specimen, flag, reason;
};
std::vector<StabilityRow> stability_rows(const Report& r);

/// The report's answer to the paper's question in sentences, each computed from the cells and
/// the summary (compare/src/findings.cpp): the CCNBD-SCB gap per method, whether the G-method
/// narrows it, what curved fronts do to Y*, what drives the rest, and the choices it rests on.
std::vector<std::string> report_findings(const Report& r);

nlohmann::json to_json(const Report& r);
std::string    to_markdown(const Report& r);
/// Self-contained HTML: the figures' SVGs inline (element ids made unique per figure).
std::string    to_html(const Report& r);

/// Writes report.md, report.html, results.json, kic_by_method.csv/.svg (Fig. 8) and the SVG and
/// CSV of every figure in r.figures into `dir`; every file atomically. With `png` and
/// rsvg-convert on the PATH, also a PNG beside every SVG.
void write_report(Report& r, const std::string& dir, const std::string& command_line,
                  bool png = false);
} // namespace ccnbd::compare
