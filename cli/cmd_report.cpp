// ccnbd report: the comparison report for a set of CCNBD specimens (issue 9, docs/report.md).
// The options only: pipeline::run_report (pipeline/src/report.cpp) runs the report.
#include "commands.hpp"

#include "ccnbd/pipeline/report.hpp"

namespace ccnbd::cli
{
namespace
{
void add_report(CLI::App& app, Common& common)
{
  auto  opt = std::make_shared<pipeline::ReportOptions>();
  auto* cmd = app.add_subcommand(
      "report",
      "The comparison report: K_IC of every specimen by every method (ISRM and Wang et al. Y* from "
      "the specimen file, our FEM under STCA and with curved fronts, the DEM G-method, the "
      "cohesive model) against the SCB reference; writes report.html, report.md, results.json, "
      "the figures (SVG, PNG with rsvg-convert) and the CSV behind every figure.");
  cmd->add_option("-s,--specimens", opt->specimens, "specimen CSV file (lengths in mm, load in N)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", opt->out, "output directory")->capture_default_str();
  cmd->add_option("--reference",
                  opt->reference,
                  "reference values (quantity,value,unit,source); default: data/reference-kic.csv "
                  "next to the specimen file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--ystar-table",
                  opt->ystar_table,
                  "the open Y*_min table of `ccnbd ystar-table` for method 'table'; default: "
                  "ccnbd-ystar-table.csv next to the specimen file, if there")
      ->check(CLI::ExistingFile);
  cmd->add_option("--E-GPa", opt->E_GPa,
                  "Young's modulus of the rock [GPa] for the FEM and cohesive stages; default: "
                  "dem_E_ucs of the reference file, else the calibrated DEM material's")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--nu", opt->nu, "Poisson's ratio of the rock (with --E-GPa)")
      ->check(CLI::Range(0.0, 0.49));
  cmd->add_option("--isrm-validity",
                  opt->isrm_validity,
                  "geometric validity range of the ISRM Y* table (docs/report.md); default: "
                  "isrm-ccnbd-validity.csv next to the specimen file, if there")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-scene",
                  opt->dem_scene,
                  "DEM scene for the G-method (the specimen is swapped in per row); default: "
                  "scenes/ccnbd-c8-coarse-jaws.toml next to the specimen file")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-material",
                  opt->dem_material,
                  "calibrated DEM material (`ccnbd dem calibrate --material-out`), refused unless "
                  "it was calibrated on --dem-scene; 'none': the scene's own micro-parameters "
                  "(uncalibrated, flagged); default: "
                  "materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml next to the "
                  "specimen file");
  cmd->add_option("--dem-seeds",
                  opt->dem_seeds,
                  "packing seeds of the G-method per specimen (the scene's seed and the next "
                  "ones): the cell is their mean K_IC with a 95 % interval")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--methods",
                  opt->methods,
                  "methods to run, in this order (a method may use the results of earlier ones): "
                  "the Y* columns of the file (isrm, wang2013, ...), fem_stca, g_method, "
                  "fem_curved, fem_isok, cohesive")
      ->delimiter(',')
      ->capture_default_str()
      ->each([opt](const std::string&) { opt->methods_given = true; });
  cmd->add_option("--dem-run",
                  opt->dem_runs,
                  "SPECIMEN=DIR: use this `ccnbd dem run` output instead of running the scene")
      ->delimiter(',');
  cmd->add_option("--fem-run",
                  opt->fem_runs,
                  "SPECIMEN=DIR: use this `ccnbd ystar` output (ystar.json, front_K.csv) instead "
                  "of computing Y*")
      ->delimiter(',');
  cmd->add_option("--fem-convergence",
                  opt->fem_convergence,
                  "convergence.csv of `ccnbd ystar --convergence` (speed-accuracy chart)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--dem-resolution",
                  opt->dem_resolution,
                  "study_runs.csv (or study_levels.csv) of `ccnbd gmethod study` (DEM "
                  "speed-accuracy chart: K_IC +- SD against wall time per level)")
      ->check(CLI::ExistingFile);
  cmd->add_flag(
      "--no-png", opt->no_png, "no PNG copies of the figures (default: with rsvg-convert)");
  cmd->add_option("--threads", opt->threads, "threads of each DEM run")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  cmd->add_option("--jobs",
                  opt->jobs,
                  "specimens whose stages run at the same time, each in its own process (same "
                  "results whatever the number); under mpirun the ranks share out the specimens "
                  "instead")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  cmd->add_option("--worker", opt->worker, "internal (--jobs): run the stages of this specimen "
                                           "into the cache and write nothing else")
      ->group("");
  cmd->add_option("--curved-set", opt->curved_sets,
                  "fem_curved stage: key=value of `ccnbd front ystar` (front.*, mesh.*)");
  cmd->add_option("--isok-areas", opt->isok.n_areas, "iso-K stage: crack areas of the family")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  cmd->add_option("--isok-spacing",
                  opt->isok.spacing,
                  "iso-K stage: spacing of the areas in alpha of the equal-area straight front, "
                  "centred on the STCA alpha_m")
      ->capture_default_str()
      ->check(CLI::Range(0.005, 0.2));
  cmd->add_option("--isok-set", opt->isok.sets,
                  "iso-K stage: key=value of `ccnbd front isok` (isok.*, front.*, mesh.*)");
  cmd->add_option("--cohesive-sigma-t-MPa",
                  opt->sigma_t_MPa,
                  "cohesive stage: an ASSUMED tensile strength of the rock (flagged; K_IC,CZM "
                  "depends on it). Default: the Brazilian strength of the calibrated DEM material "
                  "at the report's resolution (the DEM scene without its notch); 8 MPa, assumed, "
                  "with --dem-material none (docs/report.md)")
      ->check(CLI::Range(0.1, 100.0));
  cmd->add_option("--cohesive-set", opt->cohesive.sets,
                  "cohesive stage: key=value of `ccnbd cohesive` (cohesive.*, control.*, mesh.*)");
  cmd->callback([opt, &common] { pipeline::run_report(*opt, common.command_line); });
}
} // namespace

static const Registrar registrar("90-report", add_report);
} // namespace ccnbd::cli
