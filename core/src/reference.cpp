#include "ccnbd/core/reference.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/numbers.hpp"

#include <fstream>
#include <vector>

namespace ccnbd
{
namespace
{
// Splits a CSV line; a field in double quotes may hold commas.
std::vector<std::string> split_quoted(const std::string& line)
{
  std::vector<std::string> out(1);
  bool                     quoted = false;
  for (char c : line)
  {
    if (c == '"')
      quoted = !quoted;
    else if (c == ',' && !quoted)
      out.emplace_back();
    else
      out.back() += c;
  }
  for (auto& s : out)
    s = trim(s);
  return out;
}
} // namespace

std::map<std::string, ReferenceValue> read_reference_values(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open the reference file");
  std::map<std::string, ReferenceValue> out;
  std::string                           raw;
  int                                   lineno = 0;
  bool                                  header = true;
  while (std::getline(in, raw))
  {
    ++lineno;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#')
      continue;
    const auto f = split_quoted(line);
    const auto where = path + ":" + std::to_string(lineno) + ": ";
    if (header)
    {
      if (f.size() != 4 || f[0] != "quantity" || f[1] != "value" || f[2] != "unit" ||
          f[3] != "source")
        throw InputError(where + "expected the header 'quantity,value,unit,source'");
      header = false;
      continue;
    }
    if (f.size() != 4)
      throw InputError(where + "row has " + std::to_string(f.size()) + " fields, expected 4");
    const auto v = parse_finite_double(f[1]);
    if (!v)
      throw InputError(where + "field 'value': value '" + f[1] + "' is not a finite number");
    if (!out.emplace(f[0], ReferenceValue{*v, f[2], f[3]}).second)
      throw InputError(where + "field 'quantity': value '" + f[0] + "' appears twice");
  }
  return out;
}
} // namespace ccnbd
