// ccnbd ystar-table: the Y*_min table over the validity range as an MPI ensemble (issue 27).
//
// run_ystar_table():
//   1. the grid's members (compare::table_members) and the reference specimens (Dazhou);
//   2. every member through fem::compute_ystar on its own rank (ystar.mpi_mode = serial), one
//      result file per member (ensemble.hpp): a killed run resumes;
//   3. the table, its two closed forms (ISRM u exp(v alpha1), one smooth fit) and their errors;
//   4. the held-out geometries (random, off the grid) computed directly and compared with the
//      interpolated table and both closed forms;
//   5. the outputs: ystar_table.csv, uv_table.csv, held_out.csv, ystar_table.json, charts.
#pragma once

#include "ccnbd/compare/ystar_table.hpp"
#include "ccnbd/core/params.hpp"
#include "ccnbd/core/specimen.hpp"
#include "ccnbd/pipeline/ensemble.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ccnbd::pipeline
{
/// The FEM settings of the table's members: ccnbd ystar's defaults with n_alpha = 10 (Y*_min of
/// C-8 within 0.03 % of n_alpha = 14), no morph check, no VTU, mpi_mode = serial.
void table_member_defaults(ParameterSet& fem_params);

struct TableRunOptions
{
  std::string            out;
  ParameterSet           fem_params{"fem"}, mesh_params{"mesh"};
  compare::TableGrid     grid;
  compare::ValidityRange range;
  long                   max_new  = -1; ///< compute at most this many new members, then stop
  int                    held_out = 0;  ///< random off-grid geometries to check against
  unsigned               seed     = 1;  ///< of the held-out geometries
  int                    smooth_degree = 4;
  std::vector<Specimen>  references;    ///< computed directly too and marked on the charts
  std::string            command_line;
};

struct HeldOutRow
{
  std::string name;
  double      alpha0 = 0, alpha1 = 0, alphaB = 0;
  double      direct = 0, table = 0, uv = 0, smooth = 0; ///< Y*_min (energy)
  std::vector<std::string> flags;
};

struct TableRunResult
{
  EnsembleReport          grid_report, extra_report;
  bool                    complete = false; ///< every member finished (the table was written)
  compare::YstarTable     table;
  compare::UVFit          uv;
  compare::SmoothFit      smooth;
  std::vector<HeldOutRow> held_out, references;
  double                  cpu_s_total = 0, cpu_s_max = 0;
};

/// Runs the whole study (collective over MPI_COMM_WORLD); rank 0 writes the outputs.
TableRunResult run_ystar_table(const TableRunOptions& opt);

/// One member: the geometry as a specimen (R, B = alphaB R, P = line_load B).
Specimen table_specimen(const std::string& name, double alpha0, double alpha1, double alphaB,
                        const compare::TableGrid& grid);
} // namespace ccnbd::pipeline
