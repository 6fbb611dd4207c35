// Strict parsing of numbers from text: the whole field must be a finite number.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ccnbd
{
/// The value of `text` as a finite double, or nothing if the text is empty, has trailing
/// characters, or is NaN or infinite.
std::optional<double> parse_finite_double(std::string_view text);

/// `text` without leading and trailing white space.
std::string trim(std::string_view text);

/// The fields of one CSV line, each trimmed (no quoting; a trailing comma gives an empty field).
std::vector<std::string> split_csv_line(const std::string& line);

/// The whole content of a text file; InputError "<path>: cannot open the <what>" if it cannot.
std::string read_text_file(const std::string& path, const std::string& what);

/// A closed, open or half-open interval of valid values, printable in error messages.
struct Range
{
  double lo           = -1e308;
  double hi           = 1e308;
  bool   lo_inclusive = true;
  bool   hi_inclusive = true;

  static Range positive() { return {0.0, 1e308, false, true}; }
  static Range open(double lo, double hi) { return {lo, hi, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, true, true}; }

  bool        contains(double x) const;
  std::string str() const; ///< e.g. "(0, 1)" or "(0, inf)"
};
} // namespace ccnbd
