// Binary checkpoint helpers: a tagged, versioned header, then plain-old-data values and vectors
// (length first). Reading checks the tag, the version and every length.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ccnbd::dem::io
{
template <class T> void put_pod(std::ostream& os, const T& v)
{
  static_assert(std::is_trivially_copyable_v<T>);
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}

template <class T> void get_pod(std::istream& is, T& v)
{
  static_assert(std::is_trivially_copyable_v<T>);
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!is)
    throw std::runtime_error("checkpoint: file ends early (truncated or not a checkpoint)");
}

template <class T> void put_vec(std::ostream& os, const std::vector<T>& v)
{
  put_pod(os, static_cast<std::uint64_t>(v.size()));
  if (!v.empty())
    os.write(reinterpret_cast<const char*>(v.data()),
             static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T> void get_vec(std::istream& is, std::vector<T>& v)
{
  std::uint64_t n = 0;
  get_pod(is, n);
  if (n > (std::uint64_t(1) << 34) / sizeof(T))
    throw std::runtime_error("checkpoint: implausible array length " + std::to_string(n));
  v.resize(n);
  if (n)
    is.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!is)
    throw std::runtime_error("checkpoint: file ends early (truncated or not a checkpoint)");
}

template <class... V> void put(std::ostream& os, const V&... v)
{
  (put_vec(os, v), ...);
}

template <class... V> void get(std::istream& is, V&... v)
{
  (get_vec(is, v), ...);
}

inline void put_string(std::ostream& os, const std::string& s)
{
  put_vec(os, std::vector<char>(s.begin(), s.end()));
}

inline std::string get_string(std::istream& is)
{
  std::vector<char> v;
  get_vec(is, v);
  return std::string(v.begin(), v.end());
}

inline void put_header(std::ostream& os, const std::string& tag, std::uint32_t version)
{
  put_string(os, tag);
  put_pod(os, version);
}

inline void get_header(std::istream& is, const std::string& tag, std::uint32_t version)
{
  std::uint64_t n = 0;
  get_pod(is, n);
  if (n != tag.size())
    throw std::runtime_error("checkpoint: not a " + tag + " file");
  std::string s(n, '\0');
  is.read(s.data(), static_cast<std::streamsize>(n));
  std::uint32_t v = 0;
  get_pod(is, v);
  if (!is || s != tag || v != version)
    throw std::runtime_error("checkpoint: not a " + tag + " version " + std::to_string(version) +
                             " file");
}
} // namespace ccnbd::dem::io
