// The byte-program reader of the FMU call-sequence fuzzers (tests/fuzz/fmi2_calls_fuzz.cpp and
// tests/fuzz/fmi3_calls_fuzz.cpp): turns fuzz bytes into API arguments. Every read past the
// end yields 0, so any byte string is a program. Arguments are drawn from palettes that mix
// valid values (so that runs reach initialization, stepping and state save/restore) with the
// hostile ones (NaN, inf, huge and negative values, unknown value references, wrong counts).
// The harness owns every buffer it passes and sizes it by the count it passes; NULL is the
// only invalid pointer it passes. The value-reference palettes come from the driven model's
// variable table (VrLists<Table>; fmi_fuzz_model.hpp picks the model).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "footfall/fmu/fmi_table.hpp"

namespace footfall::fmu::fuzz {

class Program {
 public:
  Program(const std::uint8_t* data, std::size_t size) : p_(data), n_(size) {}
  bool done() const { return pos_ >= n_; }

  std::uint8_t u8() { return pos_ < n_ ? p_[pos_++] : 0; }
  // Little endian. (Each byte is read in its own statement: the evaluation order of the
  // operands of | is unspecified.)
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    return lo | (static_cast<std::uint32_t>(u16()) << 16);
  }
  std::uint64_t u64() {
    const std::uint64_t lo = u32();
    return lo | (static_cast<std::uint64_t>(u32()) << 32);
  }
  bool flag() { return (u8() & 1) != 0; }
  double raw_double() {
    const std::uint64_t bits = u64();
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
  }

  // A count in [0, small], now and then up to big.
  std::size_t count(std::size_t small, std::size_t big) {
    const std::uint8_t b = u8();
    if (b < 224) return b % (small + 1);
    return u16() % (big + 1);
  }

  // Hostile or plausible doubles.
  double real() {
    const std::uint8_t b = u8();
    switch (b >> 4) {
      case 0:
      case 1:
      case 2:
      case 3:
      case 4:
      case 5:
        return static_cast<std::int8_t>(u8()) / 32.0;  // plausible magnitudes
      case 6:
        return 0.0;
      case 7:
        return 1.0;
      case 8:
      case 9:
        return raw_double();
      case 10: {
        const double nans[] = {std::numeric_limits<double>::quiet_NaN(),
                               -std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::signaling_NaN()};
        return nans[b % 3];
      }
      case 11:
        return (b & 1) ? std::numeric_limits<double>::infinity()
                       : -std::numeric_limits<double>::infinity();
      case 12: {
        const double huge[] = {1e308,
                               -1e308,
                               std::numeric_limits<double>::max(),
                               -std::numeric_limits<double>::max(),
                               1e20,
                               -1e20,
                               4.5e15,
                               2147483648.0};
        return huge[b % 8];
      }
      case 13: {
        const double tiny[] = {std::numeric_limits<double>::denorm_min(),
                               -std::numeric_limits<double>::denorm_min(),
                               std::numeric_limits<double>::min(),
                               -0.0,
                               1e-300,
                               -1e-300,
                               1e-9,
                               -1.0};
        return tiny[b % 8];
      }
      default:
        return 1e-3 * static_cast<double>(static_cast<std::int8_t>(u8()));
    }
  }

  // A step size: mostly the FMU's sample period (so runs advance), otherwise hostile.
  double step(double sample_period) {
    const std::uint8_t b = u8();
    if (b < 160) return sample_period;
    switch (b % 12) {
      case 0:
        return raw_double();
      case 1:
        return std::numeric_limits<double>::quiet_NaN();
      case 2:
        return std::numeric_limits<double>::infinity();
      case 3:
        return -std::numeric_limits<double>::infinity();
      case 4:
        return -sample_period;
      case 5:
        return 0.0;
      case 6:
        return 1e300;
      case 7:
        return -1e300;
      case 8:
        return std::numeric_limits<double>::denorm_min();
      case 9:
        return sample_period * (1.0 + 1e-10);  // inside the tolerance
      case 10:
        return sample_period * (1.0 + 1e-8);  // outside it
      default:
        return 2.0 * sample_period;
    }
  }

  // A communication point: mostly the FMU's current time, otherwise hostile.
  double time(double now, double sample_period) {
    const std::uint8_t b = u8();
    if (b < 176) return now;
    switch (b % 8) {
      case 0:
        return raw_double();
      case 1:
        return std::numeric_limits<double>::quiet_NaN();
      case 2:
        return std::numeric_limits<double>::infinity();
      case 3:
        return now + sample_period;
      case 4:
        return now - sample_period;
      case 5:
        return 0.0;
      case 6:
        return -1.0;
      default:
        return 1e300;
    }
  }

  std::int32_t integer() {
    const std::uint8_t b = u8();
    switch (b % 8) {
      case 0:
      case 1:
      case 2:
        return static_cast<std::int8_t>(u8());
      case 3:
        return 0;
      case 4:
        return 1;
      case 5:
        return std::numeric_limits<std::int32_t>::max();
      case 6:
        return std::numeric_limits<std::int32_t>::min();
      default:
        return static_cast<std::int32_t>(u32());
    }
  }

  // Owned string storage: the pointers stay valid until the next strings() call.
  const char* string_value() {
    static const char* const kPalette[] = {"cheetah3.urdf",
                                           "",
                                           ".",
                                           "..",
                                           "../cheetah3.urdf",
                                           "/etc/passwd",
                                           "missing.urdf",
                                           "./cheetah3.urdf",
                                           "cheetah3.urdf/",
                                           "a%s%n%x",
                                           "sub/../../x",
                                           "%",
                                           "\xff\xfe"};
    const std::uint8_t b = u8();
    if (b == 255) return nullptr;
    if (b < 200) return kPalette[b % (sizeof kPalette / sizeof kPalette[0])];
    std::string s;
    const std::size_t len = b == 254 ? 300 : u8() % 24;
    for (std::size_t i = 0; i < len; ++i) {
      char c = static_cast<char>(u8());
      s += c == '\0' ? 'x' : c;
    }
    strings_.push_back(std::move(s));
    return strings_.back().c_str();
  }
  void clear_strings() { strings_.clear(); }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
  std::deque<std::string> strings_;  // stable addresses
};

// A buffer of n values owned by the harness (std::vector<bool> has no data()). A zero-size
// buffer is a valid, non-NULL pointer to no values.
template <class T>
class Buffer {
 public:
  explicit Buffer(std::size_t n) : p_(new T[n]()), n_(n) {}
  T* data() { return p_.get(); }
  const T* data() const { return p_.get(); }
  std::size_t size() const { return n_; }
  T* begin() { return p_.get(); }
  T* end() { return p_.get() + n_; }
  const T* begin() const { return p_.get(); }
  const T* end() const { return p_.get() + n_; }

 private:
  std::unique_ptr<T[]> p_;
  std::size_t n_;
};

// Value references of a variable table (Tab = Table<rows>), per FMI version: all, and per type.
template <class Tab>
struct VrLists {
  std::vector<std::uint32_t> all;
  std::vector<std::uint32_t> of_type[kNumVarTypes];
  std::vector<std::uint32_t> inputs_of_type[kNumVarTypes];   // inputs + parameters
  std::vector<std::uint32_t> outputs_of_type[kNumVarTypes];  // outputs + time

  explicit VrLists(int version) {
    for (const VariableDef& v : Tab::rows) {
      const int t = static_cast<int>(v.type);
      const int n = version == 2 ? v.elements() : 1;
      for (int e = 0; e < n; ++e) {
        const std::uint32_t vr = v.vr + static_cast<std::uint32_t>(e);
        all.push_back(vr);
        of_type[t].push_back(vr);
        if (v.causality == Causality::kInput || v.causality == Causality::kParameter) {
          inputs_of_type[t].push_back(vr);
        } else {
          outputs_of_type[t].push_back(vr);
        }
      }
    }
  }

  // One value reference for a call of type t: mostly a valid one of that type.
  std::uint32_t pick(Program& in, VarType t) const {
    const std::uint8_t b = in.u8();
    const auto& same = of_type[static_cast<int>(t)];
    if (b < 128) return same[in.u8() % same.size()];
    if (b < 176) return all[in.u8() % all.size()];
    if (b < 208) {  // a neighbour of a valid one
      const std::uint32_t base = same[in.u8() % same.size()];
      return base + static_cast<std::uint32_t>(static_cast<std::int8_t>(in.u8()) % 5);
    }
    if (b < 240) return in.u32();
    const std::uint32_t special[] = {0u,
                                     Tab::layout.max_vr,
                                     Tab::layout.max_vr + 1,
                                     0xffffffffu,
                                     0x7fffffffu,
                                     0x80000000u,
                                     99u,
                                     1000u};
    return special[b % 8];
  }

  // A value-reference list for a get (outputs) or set (inputs) of type t.
  std::vector<std::uint32_t> pick_list(Program& in, VarType t, bool for_set) const {
    const std::uint8_t mode = in.u8();
    const int ti = static_cast<int>(t);
    if (mode < 64) return for_set ? inputs_of_type[ti] : outputs_of_type[ti];
    if (mode < 80) return of_type[ti];
    std::vector<std::uint32_t> vrs(in.count(12, 700));
    for (auto& vr : vrs) vr = pick(in, t);
    return vrs;
  }
};

// FMI 3: the number of values a list of value references addresses (unknown ones count 1),
// mostly used as nValues so that valid calls pass; otherwise a wrong count.
template <class Tab>
std::size_t fmi3_values(Program& in, const std::vector<std::uint32_t>& vrs) {
  std::size_t n = 0;
  for (const std::uint32_t vr : vrs) {
    const bool known =
        vr <= Tab::layout.max_vr && Tab::vr_index[vr].row >= 0 && Tab::vr_index[vr].element == 0;
    n += known ? static_cast<std::size_t>(Tab::rows[Tab::vr_index[vr].row].elements()) : 1u;
  }
  const std::uint8_t b = in.u8();
  if (b < 208) return n;
  if (b < 240) {  // off by -3 .. +3 (not below 0)
    const int d = static_cast<std::int8_t>(in.u8()) % 4;
    return d < 0 && n < static_cast<std::size_t>(-d) ? 0 : n + static_cast<std::size_t>(d + 3) - 3;
  }
  return in.u16() % 1024;
}

}  // namespace footfall::fmu::fuzz
