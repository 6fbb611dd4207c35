#include "ccnbd/core/params.hpp"

#include "ccnbd/core/error.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace ccnbd
{
namespace
{
std::string format_number(double v)
{
  std::ostringstream os;
  os << std::setprecision(12) << v;
  return os.str();
}

std::string join(const std::vector<std::string>& v)
{
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + v[i];
  return s;
}
} // namespace

void ParameterSet::declare_real(const std::string& name,
                                double             default_value,
                                Range              range,
                                const std::string& unit,
                                const std::string& doc)
{
  Entry e;
  e.name   = name;
  e.kind   = Kind::real;
  e.number = default_value;
  e.range  = range;
  e.unit   = unit;
  e.doc    = doc;
  index_[name] = entries_.size();
  entries_.push_back(e);
}

void ParameterSet::declare_integer(const std::string& name,
                                   long               default_value,
                                   Range              range,
                                   const std::string& doc)
{
  declare_real(name, static_cast<double>(default_value), range, "-", doc);
  entries_.back().kind = Kind::integer;
}

void ParameterSet::declare_text(const std::string&              name,
                                const std::string&              default_value,
                                const std::vector<std::string>& choices,
                                const std::string&              doc)
{
  Entry e;
  e.name    = name;
  e.kind    = Kind::text;
  e.text    = default_value;
  e.choices = choices;
  e.doc     = doc;
  index_[name] = entries_.size();
  entries_.push_back(e);
}

void ParameterSet::set(const std::string& name, const std::string& value, const std::string& where)
{
  const std::string prefix = where.empty() ? "" : where + ": ";
  const auto        it     = index_.find(name);
  if (it == index_.end())
  {
    std::vector<std::string> names;
    for (const auto& e : entries_)
      names.push_back(e.name);
    throw InputError(prefix + "unknown key '" + name + "' in " + title_ + " (valid keys: " +
                     join(names) + ")");
  }
  Entry& e = entries_[it->second];
  if (e.kind == Kind::text)
  {
    std::string v = value;
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"')
      v = v.substr(1, v.size() - 2);
    bool ok = e.choices.empty();
    for (const auto& c : e.choices)
      ok = ok || c == v;
    if (!ok)
      throw InputError(prefix + "key '" + name + "': value '" + v + "' is not one of: " +
                       join(e.choices));
    e.text = v;
  }
  else
  {
    const auto v = parse_finite_double(value);
    const std::string unit = e.unit == "-" ? "" : " " + e.unit;
    if (!v)
      throw InputError(prefix + "key '" + name + "': value '" + value +
                       "' is not a finite number (valid range " + e.range.str() + unit + ")");
    if (e.kind == Kind::integer && *v != std::floor(*v))
      throw InputError(prefix + "key '" + name + "': value '" + value +
                       "' is not a whole number (valid range " + e.range.str() + ")");
    if (!e.range.contains(*v))
      throw InputError(prefix + "key '" + name + "': value " + value +
                       " is out of range (valid range " + e.range.str() + unit + ")");
    e.number = *v;
  }
  e.set_by_file = true;
}

void ParameterSet::parse_text(const std::string& text, const std::string& path)
{
  std::istringstream in(text);
  std::string        raw, section;
  int                lineno = 0;
  while (std::getline(in, raw))
  {
    ++lineno;
    const std::string where = path + ":" + std::to_string(lineno);
    std::string       line  = raw;
    // Strip a comment that is not inside a quoted string.
    bool in_quote = false;
    for (std::size_t i = 0; i < line.size(); ++i)
    {
      if (line[i] == '"')
        in_quote = !in_quote;
      if (line[i] == '#' && !in_quote)
      {
        line.resize(i);
        break;
      }
    }
    line = trim(line);
    if (line.empty())
      continue;
    if (line.front() == '[')
    {
      if (line.back() != ']' || line.size() < 3)
        throw InputError(where + ": malformed section header '" + line + "'");
      section = trim(line.substr(1, line.size() - 2));
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw InputError(where + ": expected 'key = value', found '" + line + "'");
    const std::string key = trim(line.substr(0, eq));
    const std::string val = trim(line.substr(eq + 1));
    if (key.empty())
      throw InputError(where + ": empty key before '='");
    set(section.empty() ? key : section + "." + key, val, where);
  }
}

void ParameterSet::parse_file(const std::string& path)
{
  parse_text(read_text_file(path, "parameter file"), path);
}

const ParameterSet::Entry& ParameterSet::find(const std::string& name, Kind kind) const
{
  const auto it = index_.find(name);
  if (it == index_.end() || entries_[it->second].kind != kind)
    throw std::logic_error("parameter '" + name + "' was not declared with this type");
  return entries_[it->second];
}

double ParameterSet::real(const std::string& name) const { return find(name, Kind::real).number; }
long   ParameterSet::integer(const std::string& name) const
{
  return static_cast<long>(find(name, Kind::integer).number);
}
std::string ParameterSet::text(const std::string& name) const
{
  return find(name, Kind::text).text;
}

std::string ParameterSet::to_string() const
{
  std::ostringstream os;
  os << "# " << title_ << "\n# Every parameter with its unit, valid range and meaning.\n";
  std::string section = "\x01";
  for (const auto& e : entries_)
  {
    const auto        dot = e.name.rfind('.');
    const std::string sec = dot == std::string::npos ? "" : e.name.substr(0, dot);
    const std::string key = dot == std::string::npos ? e.name : e.name.substr(dot + 1);
    if (sec != section)
    {
      os << "\n[" << sec << "]\n";
      section = sec;
    }
    os << "# " << e.doc;
    if (e.kind == Kind::text)
      os << (e.choices.empty() ? "" : " (one of: " + join(e.choices) + ")");
    else
      os << " [" << e.unit << "] range " << e.range.str();
    os << (e.set_by_file ? "" : " (default)") << "\n";
    os << key << " = " << (e.kind == Kind::text ? "\"" + e.text + "\"" : format_number(e.number))
       << "\n";
  }
  return os.str();
}
} // namespace ccnbd
