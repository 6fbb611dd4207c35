// FNV-1a of a text: cache keys and member keys (the same inputs give the same name).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace ccnbd
{
inline std::uint64_t fnv1a64(const std::string& text)
{
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text)
    h = (h ^ c) * 1099511628211ull;
  return h;
}

/// The hash as 16 hex digits.
inline std::string fnv1a(const std::string& text)
{
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  return b;
}
} // namespace ccnbd
