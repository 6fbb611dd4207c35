#include "ccnbd/core/specimen.hpp"

#include "ccnbd/core/error.hpp"
#include "ccnbd/core/numbers.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace ccnbd
{
namespace
{
bool starts_with(const std::string& s, const std::string& prefix)
{
  return s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what)
{
  throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

struct Column
{
  const char* name;
  const char* unit;
  Range       range;
};

// The fixed columns, their units and valid ranges (before conversion to SI).
const Column fixed_columns[] = {
  {"R_mm", "mm", Range::positive()},
  {"B_mm", "mm", Range::positive()},
  {"alpha0", "-", Range::open(0.0, 1.0)},
  {"alpha1", "-", Range::open(0.0, 1.0)},
  {"alphaB", "-", Range::positive()},
  {"Pmax_N", "N", Range::positive()},
};
const Range ymin_range = Range::open(0.0, 10.0);
const Range kic_range  = Range::open(0.0, 100.0); // MPa*m^0.5

double number(const std::string& path,
              int                line,
              const std::string& field,
              const std::string& text,
              const Range&       range,
              const std::string& unit)
{
  const auto v = parse_finite_double(text);
  if (!v)
    fail(path,
         line,
         "field '" + field + "': value '" + text + "' is not a finite number (valid range " +
           range.str() + " " + unit + ")");
  if (!range.contains(*v))
    fail(path,
         line,
         "field '" + field + "': value " + text + " is out of range (valid range " + range.str() +
           " " + unit + ")");
  return *v;
}
} // namespace

SpecimenSet parse_specimens(const std::string& text, const std::string& path)
{
  SpecimenSet set;
  set.path = path;
  std::istringstream       in(text);
  std::string              raw;
  int                      lineno = 0;
  std::vector<std::string> header;
  int                      header_line = 0;
  std::set<std::string>    names;

  while (std::getline(in, raw))
  {
    ++lineno;
    const std::string line = trim(raw);
    if (line.empty())
      continue;
    if (line[0] == '#')
    {
      set.comments.push_back(trim(line.substr(1)));
      continue;
    }
    if (header.empty())
    {
      header      = split_csv_line(line);
      header_line = lineno;
      std::set<std::string> seen;
      for (const auto& h : header)
      {
        if (!seen.insert(h).second)
          fail(path, lineno, "column '" + h + "' appears twice in the header");
        bool known = h == "specimen" || starts_with(h, "Ymin_") || starts_with(h, "KIC_");
        for (const auto& c : fixed_columns)
          known = known || h == c.name;
        if (!known)
          fail(path,
               lineno,
               "unknown column '" + h +
                 "' (valid: specimen, R_mm, B_mm, alpha0, alpha1, alphaB, Pmax_N, Ymin_<method>, "
                 "KIC_<method>)");
        if (starts_with(h, "Ymin_"))
          set.ymin_methods.push_back(h.substr(5));
        if (starts_with(h, "KIC_"))
          set.kic_methods.push_back(h.substr(4));
      }
      if (!seen.count("specimen"))
        fail(path, lineno, "missing column 'specimen' in the header");
      for (const auto& c : fixed_columns)
        if (!seen.count(c.name))
          fail(path, lineno, std::string("missing column '") + c.name + "' in the header");
      continue;
    }

    const auto cells = split_csv_line(line);
    if (cells.size() != header.size())
      fail(path,
           lineno,
           "row has " + std::to_string(cells.size()) + " fields but the header (line " +
             std::to_string(header_line) + ") has " + std::to_string(header.size()));
    Specimen s;
    s.source_file = path;
    s.source_line = lineno;
    std::map<std::string, double> v;
    for (std::size_t k = 0; k < header.size(); ++k)
    {
      const auto& h = header[k];
      if (h == "specimen")
      {
        if (cells[k].empty())
          fail(path, lineno, "field 'specimen': the name is empty");
        if (!names.insert(cells[k]).second)
          fail(path, lineno, "field 'specimen': value '" + cells[k] + "' appears twice");
        s.name = cells[k];
      }
      else if (starts_with(h, "Ymin_"))
        s.ymin[h.substr(5)] = number(path, lineno, h, cells[k], ymin_range, "-");
      else if (starts_with(h, "KIC_"))
        s.kic_published[h.substr(4)] =
          1e6 * number(path, lineno, h, cells[k], kic_range, "MPa*m^0.5");
      else
        for (const auto& c : fixed_columns)
          if (h == c.name)
            v[h] = number(path, lineno, h, cells[k], c.range, c.unit);
    }
    s.R      = 1e-3 * v["R_mm"];
    s.B      = 1e-3 * v["B_mm"];
    s.alpha0 = v["alpha0"];
    s.alpha1 = v["alpha1"];
    s.alphaB = v["alphaB"];
    s.Pmax   = v["Pmax_N"];

    // Cross-field checks.
    if (s.alpha0 >= s.alpha1)
    {
      std::ostringstream os;
      os << "field 'alpha0': value " << s.alpha0 << " must be smaller than alpha1 = " << s.alpha1
         << " (valid range (0, alpha1))";
      fail(path, lineno, os.str());
    }
    const double ratio = s.B / s.R;
    if (std::abs(ratio - s.alphaB) > 0.005)
    {
      std::ostringstream os;
      os << "field 'alphaB': value " << s.alphaB << " disagrees with B_mm/R_mm = " << ratio
         << " (valid range [" << ratio - 0.005 << ", " << ratio + 0.005 << "])";
      fail(path, lineno, os.str());
    }
    set.specimens.push_back(std::move(s));
  }
  if (header.empty())
    throw InputError(path + ": no header line (expected 'specimen,R_mm,B_mm,...')");
  if (set.specimens.empty())
    throw InputError(path + ": no specimen rows after the header");
  return set;
}

const Specimen& SpecimenSet::find(const std::string& name, const std::string& where) const
{
  std::string names;
  for (const auto& s : specimens)
  {
    if (s.name == name)
      return s;
    names += (names.empty() ? "" : ", ") + s.name;
  }
  throw InputError(where + ": value '" + name + "' is not in " + path + " (valid: " + names + ")");
}

SpecimenSet read_specimens(const std::string& path)
{
  return parse_specimens(read_text_file(path, "specimen file"), path);
}
} // namespace ccnbd
