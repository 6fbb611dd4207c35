// Number formatting for messages and files: the one helper instead of a copy per file.
#pragma once

#include <cstdio>
#include <string>

namespace ccnbd
{
/// printf's %.*g: `digits` significant digits, no trailing zeros ("0.35", "1.2e-05").
inline std::string format_g(double v, int digits = 6)
{
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}
} // namespace ccnbd
