#include "ccnbd/core/csv.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/numbers.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace ccnbd
{

std::size_t CsvTable::column(const std::string& name) const
{
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name)
      return i;
  std::string have;
  for (const auto& c : columns)
    have += (have.empty() ? "" : ", ") + c;
  throw InputError(path + ": no column '" + name + "' (columns: " + have + ")");
}

int CsvTable::find_column(const std::vector<std::string>& names) const
{
  for (const auto& n : names)
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == n)
        return static_cast<int>(i);
  return -1;
}

double CsvTable::at(std::size_t i, std::size_t c) const
{
  const double v = rows.at(i).at(c);
  if (std::isnan(v))
    throw InputError(path + ":" + std::to_string(lines[i]) + ": field '" + columns[c] +
                     "': value '" + text[i][c] + "' is not a finite number");
  return v;
}

std::vector<double> CsvTable::values(const std::string& name) const
{
  const auto          c = column(name);
  std::vector<double> v;
  v.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    v.push_back(at(i, c));
  return v;
}

CsvTable parse_csv_table(const std::string& text, const std::string& path)
{
  CsvTable t;
  t.path = path;
  std::istringstream in(text);
  std::string        raw;
  int                lineno = 0;
  while (std::getline(in, raw))
  {
    ++lineno;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#')
      continue;
    auto cells = split_csv_line(line);
    if (t.columns.empty())
    {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(path + ":" + std::to_string(lineno) + ": row has " +
                       std::to_string(cells.size()) + " fields, the header has " +
                       std::to_string(t.columns.size()));
    std::vector<double> row;
    for (std::size_t i = 0; i < cells.size(); ++i)
      row.push_back(parse_finite_double(cells[i]).value_or(std::nan("")));
    t.rows.push_back(std::move(row));
    t.text.push_back(std::move(cells));
    t.lines.push_back(lineno);
  }
  if (t.columns.empty())
    throw InputError(path + ": empty table (no header line)");
  return t;
}

CsvTable read_csv_table(const std::string& path)
{
  return parse_csv_table(read_text_file(path, "table"), path);
}
} // namespace ccnbd
