// Reference values (published figures the toolkit is checked against), one per row of a CSV file
// with the columns quantity,value,unit,source. Tests and the report read them from data/, so no
// published number is pasted into code.
#pragma once

#include <map>
#include <string>

namespace ccnbd
{
struct ReferenceValue
{
  double      value = 0;
  std::string unit;
  std::string source;
};

/// Throws InputError (file, line, field, value) on a malformed row or a duplicated quantity.
std::map<std::string, ReferenceValue> read_reference_values(const std::string& path);
} // namespace ccnbd
