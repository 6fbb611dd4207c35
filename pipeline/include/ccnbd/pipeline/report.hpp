// The comparison report (issue 9, docs/report.md) as a library: the options of `ccnbd report`,
// and run_report(), whose phases read and check the inputs, choose the methods, build their
// stages, run the stages (in this process, in --jobs worker processes, or shared out over MPI
// ranks) and assemble the report from the cache. cli/cmd_report.cpp only parses the options.
#pragma once

#include "ccnbd/compare/report.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/pipeline/report_stages.hpp"

#include <map>
#include <string>
#include <vector>

namespace ccnbd::pipeline
{
/// The options of `ccnbd report` (its --help documents each; empty paths: the default file next
/// to the specimen file).
struct ReportOptions
{
  std::string              specimens, out = "out/report", reference, isrm_validity;
  std::string              dem_scene, dem_material; ///< "": next to the specimen file
  int                      dem_seeds = 5;
  std::vector<std::string> methods   = {"isrm",     "wang2013",   "table",    "fem_stca",
                                        "g_method", "fem_curved", "fem_isok", "cohesive"};
  bool                     methods_given = false; ///< false: the methods the inputs support
  std::string              ystar_table; ///< "": ccnbd-ystar-table.csv next to the specimens
  double                   E_GPa = 0, nu = -1; ///< from the command line (0, -1: not given)
  std::vector<std::string> dem_runs, fem_runs; ///< SPECIMEN=DIR
  std::string              fem_convergence, dem_resolution;
  int                      threads = 1, jobs = 2;
  bool                     no_png  = false;
  std::string              worker; ///< --jobs worker: this specimen's stages into the cache
  std::vector<std::string>    curved_sets;
  report_stage::IsoKLevel     isok;
  report_stage::CohesiveLevel cohesive;
  double                      sigma_t_MPa = 0; ///< 0: the DEM material's Brazilian strength
};

/// Runs the report into opt.out (or, as a worker, one specimen's stages into the cache).
/// `command_line` is recorded in the report. Every input error is an InputError thrown before
/// anything is written.
void run_report(ReportOptions opt, const std::string& command_line);

/// NAME=DIR pairs of --dem-run / --fem-run: every NAME a specimen of `set`, every DIR a folder
/// holding `needed_file`; InputError naming the option otherwise.
std::map<std::string, std::string> runs_by_specimen(const std::vector<std::string>& pairs,
                                                    const SpecimenSet&              set,
                                                    const std::string&              opt,
                                                    const std::string&              needed_file);

/// The STCA result of a `ccnbd ystar` output folder (ystar.json, front_K.csv): Y*_min of the
/// energy definition, Eq. 1, and the flags of the crack lengths near alpha_m.
compare::MethodResult stca_from_dir(const Specimen& s, const std::string& dir);

/// Our FEM under the straight-through crack assumption (method fem_stca), cached by its
/// parameters, the specimen row and the toolkit version; `given_runs` SPECIMEN -> ystar folder.
compare::Method fem_stca(std::map<std::string, std::string> given_runs);
} // namespace ccnbd::pipeline
