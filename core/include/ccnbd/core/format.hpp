// Number and time formatting for messages and files: the one helper of each kind instead of a
// copy per file (issue 30).
#pragma once

#include <chrono>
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

/// printf's %.*f: `digits` digits after the point ("3.14").
inline std::string format_fixed(double v, int digits)
{
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

/// One number through a printf conversion of the caller's ("%+.2f", "%.3g").
inline std::string format_printf(const char* conversion, double v)
{
  char b[64];
  std::snprintf(b, sizeof b, conversion, v);
  return b;
}

/// Wall seconds since `t0` (steady clock).
inline double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace ccnbd
