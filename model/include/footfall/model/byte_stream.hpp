// Byte streams for saved states (plant snapshots, sensor states, FMU states): values are
// written as their in-memory bytes (trivially copyable types, this machine's byte order), so
// a state restores bit for bit on the same build; it is not a portable exchange format.
// ByteReader checks every length against what is left and throws std::invalid_argument
// naming `what` (e.g. "plant state is truncated"); it never reads past the buffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace footfall::model {

struct ByteWriter {
  std::vector<std::uint8_t> out;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
  }
  void put_bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const std::uint8_t*>(p);
    out.insert(out.end(), c, c + n);
  }
  // A length-prefixed block (uint64 byte count, then the bytes).
  void put_block(const std::uint8_t* p, std::size_t n) {
    put<std::uint64_t>(n);
    put_bytes(p, n);
  }
  void put_string(const std::string& s) {
    put_block(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  }
  void put_doubles(const double* x, std::size_t n) {
    put<std::uint64_t>(n);
    put_bytes(x, sizeof(double) * n);
  }
};

struct ByteReader {
  const std::uint8_t* p;
  std::size_t n;
  std::string what;  // the state's name in messages
  std::size_t pos = 0;

  std::size_t left() const { return n - pos; }
  void need(std::size_t k) const {
    if (k > n - pos) throw std::invalid_argument(what + " is truncated");
  }
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, p + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  void get_bytes(void* dst, std::size_t k) {
    need(k);
    if (k == 0) return;  // dst may be null then (an empty vector's data()): memcpy must not see it
    std::memcpy(dst, p + pos, k);
    pos += k;
  }
  // A block written by put_block; at most max_bytes long.
  std::vector<std::uint8_t> get_block(std::size_t max_bytes) {
    const auto len = get<std::uint64_t>();
    if (len > max_bytes) throw std::invalid_argument(what + ": implausible block length");
    need(static_cast<std::size_t>(len));
    std::vector<std::uint8_t> b(p + pos, p + pos + len);
    pos += static_cast<std::size_t>(len);
    return b;
  }
  std::string get_string(std::size_t max_bytes) {
    const std::vector<std::uint8_t> b = get_block(max_bytes);
    return std::string(b.begin(), b.end());
  }
  // n doubles written by put_doubles; the count must be `expected` (or, when expected is
  // npos, at most what is left).
  std::vector<double> get_doubles(std::size_t expected = static_cast<std::size_t>(-1)) {
    const auto len = get<std::uint64_t>();
    if (expected != static_cast<std::size_t>(-1) && len != expected)
      throw std::invalid_argument(what + ": " + std::to_string(len) + " values where " +
                                  std::to_string(expected) + " belong");
    if (len > left() / sizeof(double)) throw std::invalid_argument(what + " is truncated");
    std::vector<double> x(static_cast<std::size_t>(len));
    get_bytes(x.data(), sizeof(double) * x.size());
    return x;
  }
  void expect_end() const {
    if (pos != n)
      throw std::invalid_argument(what + " has " + std::to_string(n - pos) + " trailing bytes");
  }
};

}  // namespace footfall::model
