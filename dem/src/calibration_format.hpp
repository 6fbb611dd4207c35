// Numbers in the calibration's files and messages (9 significant digits: a value read back is the
// value written to 1e-9), shared by calibrate.cpp and calibrated_material.cpp.
#pragma once

#include <cstdio>
#include <string>

namespace ccnbd::dem::detail
{
inline std::string num(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
} // namespace ccnbd::dem::detail
