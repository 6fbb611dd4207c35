#include "ccnbd/core/numbers.hpp"

#include "ccnbd/core/error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ccnbd
{
std::string trim(std::string_view text)
{
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos)
    return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(first, last - first + 1));
}

std::vector<std::string> split_csv_line(const std::string& line)
{
  std::vector<std::string> out;
  std::string              cell;
  std::istringstream       is(line);
  while (std::getline(is, cell, ','))
    out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',')
    out.emplace_back();
  return out;
}

std::string read_text_file(const std::string& path, const std::string& what)
{
  std::ifstream in(path);
  if (!in)
    throw InputError(path + ": cannot open the " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::optional<double> parse_finite_double(std::string_view text)
{
  const std::string s = trim(text);
  if (s.empty())
    return std::nullopt;
  char* end = nullptr;
  errno     = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
    return std::nullopt;
  return v;
}

bool Range::contains(double x) const
{
  const bool above = lo_inclusive ? x >= lo : x > lo;
  const bool below = hi_inclusive ? x <= hi : x < hi;
  return above && below;
}

namespace
{
std::string bound(double v)
{
  if (v >= 1e308)
    return "inf";
  if (v <= -1e308)
    return "-inf";
  std::ostringstream os;
  os << v;
  return os.str();
}
} // namespace

std::string Range::str() const
{
  const bool lo_closed = lo_inclusive && lo > -1e308;
  const bool hi_closed = hi_inclusive && hi < 1e308;
  return std::string(lo_closed ? "[" : "(") + bound(lo) + ", " + bound(hi) + (hi_closed ? "]" : ")");
}
} // namespace ccnbd
