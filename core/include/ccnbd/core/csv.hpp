// Numeric CSV tables with a header (units in the column names, e.g. force_N), as every ccnbd
// command writes them; '#' lines are comments.
#pragma once

#include <string>
#include <vector>

namespace ccnbd
{
struct CsvTable
{
  std::string                      path;
  std::vector<std::string>         columns;
  std::vector<std::vector<double>> rows;
  std::vector<int>                 lines; ///< source line of each row

  /// Index of a column; throws InputError naming the file and the columns it has.
  std::size_t column(const std::string& name) const;
  /// The first of `names` that exists, or -1.
  int find_column(const std::vector<std::string>& names) const;
  std::vector<double> values(const std::string& name) const;
};

/// Reads a CSV table whose cells are all finite numbers. Throws InputError naming the file,
/// line, column and value of any defect.
CsvTable read_csv_table(const std::string& path);
CsvTable parse_csv_table(const std::string& text, const std::string& path);
} // namespace ccnbd
