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
  std::vector<std::vector<double>> rows;  ///< NaN where a cell is not a number
  std::vector<std::vector<std::string>> text; ///< the cells as written
  std::vector<int>                 lines; ///< source line of each row

  /// The number in row i, column c; throws InputError naming file, line, column and value if
  /// that cell is not a finite number.
  double at(std::size_t i, std::size_t c) const;
  /// Index of a column; throws InputError naming the file and the columns it has.
  std::size_t column(const std::string& name) const;
  /// The first of `names` that exists, or -1.
  int find_column(const std::vector<std::string>& names) const;
  std::vector<double> values(const std::string& name) const;
};

/// Reads a CSV table. Cells may hold text (e.g. a mode column); reading a number from a cell
/// that is not one (at(), values()) throws InputError naming the file, line, column and value.
CsvTable read_csv_table(const std::string& path);
CsvTable parse_csv_table(const std::string& text, const std::string& path);
} // namespace ccnbd
