// The outputs of ccnbd ystar-table (rank 0): ystar_table.csv (the table, `header` as its '#'
// lines), uv_table.csv (the ISRM-form closed form), held_out.csv and references.csv (direct
// against table, u-v form and smooth fit), one chart per alphaB node, the cost chart and
// ystar_table.json. Returns the JSON summary.
#pragma once

#include "ccnbd/pipeline/ystar_table_run.hpp"

namespace ccnbd::pipeline
{
nlohmann::json write_ystar_table_outputs(const TableRunResult&           r,
                                         const TableRunOptions&          opt,
                                         const std::vector<std::string>& header);
} // namespace ccnbd::pipeline
