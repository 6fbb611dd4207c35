#include "ccnbd/core/params.hpp"

#include "ccnbd/core/error.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <functional>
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

ParameterSet::Entry& ParameterSet::entry(const std::string& name, const std::string& prefix)
{
  const auto it = index_.find(name);
  if (it == index_.end())
  {
    std::vector<std::string> names;
    for (const auto& e : entries_)
      names.push_back(e.name);
    throw InputError(prefix + "unknown key '" + name + "' in " + title_ + " (valid keys: " +
                     join(names) + ")");
  }
  return entries_[it->second];
}

void ParameterSet::set_text(const std::string& name, const std::string& v, const std::string& where)
{
  const std::string prefix = where.empty() ? "" : where + ": ";
  Entry&            e      = entry(name, prefix);
  if (e.kind != Kind::text)
    throw InputError(prefix + "key '" + name + "': value '" + v +
                     "' is text, a number is expected (valid range " + e.range.str() +
                     (e.unit == "-" ? "" : " " + e.unit) + ")");
  bool ok = e.choices.empty();
  for (const auto& c : e.choices)
    ok = ok || c == v;
  if (!ok)
    throw InputError(prefix + "key '" + name + "': value '" + v + "' is not one of: " +
                     join(e.choices));
  e.text        = v;
  e.set_by_file = true;
}

void ParameterSet::set_number(const std::string& name,
                              double             v,
                              const std::string& shown,
                              const std::string& where)
{
  const std::string prefix = where.empty() ? "" : where + ": ";
  Entry&            e      = entry(name, prefix);
  if (e.kind == Kind::text)
    throw InputError(prefix + "key '" + name + "': value " + shown +
                     " is a number, text is expected (one of: " + join(e.choices) + ")");
  const std::string unit = e.unit == "-" ? "" : " " + e.unit;
  if (!std::isfinite(v))
    throw InputError(prefix + "key '" + name + "': value '" + shown +
                     "' is not a finite number (valid range " + e.range.str() + unit + ")");
  if (e.kind == Kind::integer && v != std::floor(v))
    throw InputError(prefix + "key '" + name + "': value '" + shown +
                     "' is not a whole number (valid range " + e.range.str() + ")");
  if (!e.range.contains(v))
    throw InputError(prefix + "key '" + name + "': value " + shown +
                     " is out of range (valid range " + e.range.str() + unit + ")");
  e.number      = v;
  e.set_by_file = true;
}

void ParameterSet::set(const std::string& name, const std::string& value, const std::string& where)
{
  const std::string prefix = where.empty() ? "" : where + ": ";
  const Entry&      e      = entry(name, prefix);
  if (e.kind == Kind::text)
  {
    std::string v = value;
    if (v.size() >= 2 && v.front() == '"' && v.back() == '"')
      v = v.substr(1, v.size() - 2);
    set_text(name, v, where);
    return;
  }
  const auto v = parse_finite_double(value);
  if (!v)
  {
    const std::string unit = e.unit == "-" ? "" : " " + e.unit;
    throw InputError(prefix + "key '" + name + "': value '" + value +
                     "' is not a finite number (valid range " + e.range.str() + unit + ")");
  }
  set_number(name, *v, value, where);
}

namespace
{
struct FlatLine
{
  std::string key, value, where;
};

/// The flat subset's syntax: `[section]` headers, `key = value` lines, `#` comments outside
/// double quotes. Returns the lines, or the first syntax error's message.
std::vector<FlatLine> read_flat(const std::string& text, const std::string& path, std::string& error)
{
  std::vector<FlatLine> out;
  std::istringstream    in(text);
  std::string           raw, section;
  int                   lineno = 0;
  while (std::getline(in, raw))
  {
    ++lineno;
    const std::string where = path + ":" + std::to_string(lineno);
    std::string       line  = raw;
    bool              in_quote = false;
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
      {
        error = where + ": malformed section header '" + line + "'";
        return {};
      }
      section = trim(line.substr(1, line.size() - 2));
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
    {
      error = where + ": expected 'key = value', found '" + line + "'";
      return {};
    }
    const std::string key = trim(line.substr(0, eq));
    if (key.empty())
    {
      error = where + ": empty key before '='";
      return {};
    }
    out.push_back({section.empty() ? key : section + "." + key, trim(line.substr(eq + 1)), where});
  }
  return out;
}

/// The text of a value in the file (its source region), for the messages: `1_000` stays `1_000`.
std::string source_text(const std::vector<std::string>& lines, const toml::source_region& r)
{
  if (r.begin.line == 0 || r.begin.line != r.end.line || r.begin.line > lines.size())
    return "";
  const std::string& l = lines[r.begin.line - 1];
  const std::size_t  a = r.begin.column - 1, b = r.end.column - 1;
  return a < b && b <= l.size() ? l.substr(a, b - a) : "";
}
} // namespace

void ParameterSet::parse_flat(const std::string& text, const std::string& path)
{
  std::string error;
  const auto  lines = read_flat(text, path, error);
  if (!error.empty())
    throw InputError(error);
  for (const auto& l : lines)
    set(l.key, l.value, l.where);
}

void ParameterSet::parse_toml(const std::string& text, const std::string& path)
{
  std::string syntax_error;
  if (!apply_toml(text, path, syntax_error))
    throw InputError(syntax_error);
}

// Applies a TOML file; returns false, with the message in `syntax_error`, where it is not TOML
// (semantic errors throw as set() does).
bool ParameterSet::apply_toml(const std::string& text, const std::string& path, std::string& syntax_error)
{
  toml::table table;
  try
  {
    table = toml::parse(text, path);
  }
  catch (const toml::parse_error& e)
  {
    syntax_error = path + ":" + std::to_string(e.source().begin.line) + ":" +
                   std::to_string(e.source().begin.column) + ": not TOML: " +
                   std::string(e.description());
    return false;
  }
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
  }
  // Tables (sections, dotted keys, inline tables) give the dotted names; leaves the values.
  std::function<void(const toml::table&, const std::string&)> walk =
      [&](const toml::table& t, const std::string& prefix)
  {
    for (const auto& [k, node] : t)
    {
      const std::string name  = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      const std::string where = path + ":" + std::to_string(node.source().begin.line);
      std::string       shown = source_text(lines, node.source());
      if (const auto* sub = node.as_table())
        walk(*sub, name);
      else if (const auto* s = node.as_string())
        set_text(name, s->get(), where);
      else if (const auto* b = node.as_boolean())
      {
        // yes/no keys take true/false; others take the word.
        const Entry& e   = entry(name, where + ": ");
        const bool   yes = std::find(e.choices.begin(), e.choices.end(), "yes") != e.choices.end();
        set_text(name, b->get() ? (yes ? "yes" : "true") : (yes ? "no" : "false"), where);
      }
      else if (const auto* i = node.as_integer())
        set_number(name, static_cast<double>(i->get()), shown.empty() ? std::to_string(i->get()) : shown, where);
      else if (const auto* f = node.as_floating_point())
        set_number(name, f->get(), shown.empty() ? format_number(f->get()) : shown, where);
      else
      {
        entry(name, where + ": "); // an unknown key is named first
        throw InputError(where + ": key '" + name + "': value " + (shown.empty() ? "" : shown + " ") +
                         "is " + (node.is_array() ? "an array" : "a date or time") +
                         "; each key holds one number or text");
      }
    }
  };
  walk(table, "");
  return true;
}

// TOML first; a file that is not TOML but is the flat subset (bare words as text) reads as the
// subset, as before; a file that is neither gets both parsers' first complaint. Each syntax is
// read once.
void ParameterSet::parse_text(const std::string& text, const std::string& path)
{
  std::string toml_error;
  if (apply_toml(text, path, toml_error))
    return;
  std::string flat_error;
  const auto  lines = read_flat(text, path, flat_error);
  if (!flat_error.empty())
    throw InputError(flat_error + " (as TOML: " + toml_error + ")");
  for (const auto& l : lines)
    set(l.key, l.value, l.where);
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

std::vector<std::string> apply_key_values(const std::vector<std::string>& sets,
                                          ParameterSet&                   main,
                                          ParameterSet&                   mesh,
                                          const std::string&              option,
                                          const std::string&              example)
{
  std::vector<std::string> keys;
  for (const auto& kv : sets)
  {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(option + " '" + kv + "': expected key=value" +
                       (example.empty() ? "" : " (e.g. " + example + ")"));
    const std::string key = kv.substr(0, eq);
    (key.rfind("mesh.", 0) == 0 ? mesh : main).set(key, kv.substr(eq + 1), option);
    keys.push_back(key);
  }
  return keys;
}
} // namespace ccnbd
