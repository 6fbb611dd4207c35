// Binary checkpoint helpers: a tagged, versioned header, then plain-old-data values and vectors
// (length first). Reading checks the tag, the version and every length. HashingWriter and
// HashingReader pass the bytes through and keep their FNV-1a 64 digest, for the checksum that
// closes a run checkpoint (issue 31: a flipped byte is refused on load, not found as NaNs later).
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <array>
#include <stdexcept>
#include <streambuf>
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

/// FNV-1a 64 over a byte range, continued from `h`.
inline std::uint64_t fnv1a64_bytes(const char* p, std::size_t n, std::uint64_t h)
{
  for (std::size_t k = 0; k < n; ++k)
    h = (h ^ static_cast<unsigned char>(p[k])) * 1099511628211ull;
  return h;
}
inline constexpr std::uint64_t fnv1a64_offset = 14695981039346656037ull;

/// An output buffer that forwards to `dst` and hashes every byte written through it.
class HashingWriter : public std::streambuf
{
public:
  explicit HashingWriter(std::streambuf* dst) : dst_(dst) {}
  std::uint64_t digest() const { return h_; }

protected:
  int_type overflow(int_type c) override
  {
    if (traits_type::eq_int_type(c, traits_type::eof()))
      return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    h_            = fnv1a64_bytes(&ch, 1, h_);
    return dst_->sputc(ch);
  }
  std::streamsize xsputn(const char* p, std::streamsize n) override
  {
    h_ = fnv1a64_bytes(p, static_cast<std::size_t>(n), h_);
    return dst_->sputn(p, n);
  }
  int sync() override { return dst_->pubsync(); }

private:
  std::streambuf* dst_;
  std::uint64_t   h_ = fnv1a64_offset;
};

/// An input buffer that reads `src` in chunks and hashes the bytes consumed so far.
class HashingReader : public std::streambuf
{
public:
  explicit HashingReader(std::streambuf* src) : src_(src) { setg(buf_.data(), buf_.data(), buf_.data()); }
  /// The digest of every byte read through this buffer up to now.
  std::uint64_t digest() const
  {
    return fnv1a64_bytes(eback(), static_cast<std::size_t>(gptr() - eback()), h_);
  }

protected:
  int_type underflow() override
  {
    h_ = fnv1a64_bytes(eback(), static_cast<std::size_t>(gptr() - eback()), h_);
    const std::streamsize n = src_->sgetn(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    setg(buf_.data(), buf_.data(), buf_.data() + (n > 0 ? n : 0));
    return n > 0 ? traits_type::to_int_type(buf_[0]) : traits_type::eof();
  }

private:
  std::streambuf*          src_;
  std::array<char, 65536>  buf_{};
  std::uint64_t            h_ = fnv1a64_offset;
};
} // namespace ccnbd::dem::io
