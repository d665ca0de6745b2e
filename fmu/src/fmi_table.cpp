// The generic table machinery (fmi_table.hpp).
#include "footfall/fmu/fmi_table.hpp"

#include <cstdio>

namespace footfall::fmu {

std::string scalar_name(const VariableDef& v, int element) {
  std::string s(v.name);
  if (v.dims[0] == 0) return s;
  if (v.dims[1] == 0) return s + "[" + std::to_string(element) + "]";
  return s + "[" + std::to_string(element / v.dims[1]) + "," + std::to_string(element % v.dims[1]) +
         "]";
}

std::string_view causality_name(Causality c) {
  switch (c) {
    case Causality::kIndependent:
      return "independent";
    case Causality::kInput:
      return "input";
    case Causality::kOutput:
      return "output";
    case Causality::kParameter:
      return "parameter";
  }
  return "?";
}

std::string_view variability_name(Variability v) {
  switch (v) {
    case Variability::kContinuous:
      return "continuous";
    case Variability::kDiscrete:
      return "discrete";
    case Variability::kFixed:
      return "fixed";
  }
  return "?";
}

namespace {
struct Fnv {
  std::uint64_t h;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h ^= c[i];
      h *= 1099511628211ull;
    }
  }
  void str(std::string_view s) {
    const std::uint64_t n = s.size();
    bytes(&n, sizeof n);
    bytes(s.data(), s.size());
  }
};
}  // namespace

std::string table_token(std::span<const VariableDef> rows, std::string_view tag) {
  // Two independent FNV-1a streams over every field of every row (and the format tag),
  // printed as a GUID-shaped string.
  Fnv a{14695981039346656037ull}, b{0x84222325cbf29ce4ull};
  for (Fnv* f : {&a, &b}) {
    f->str(tag);
    for (const auto& v : rows) {
      f->str(v.name);
      f->bytes(&v.vr, sizeof v.vr);
      const std::uint8_t meta[3] = {static_cast<std::uint8_t>(v.causality),
                                    static_cast<std::uint8_t>(v.variability),
                                    static_cast<std::uint8_t>(v.type)};
      f->bytes(meta, sizeof meta);
      f->bytes(v.dims.data(), sizeof(int) * 2);
      f->str(v.unit);
      for (int e = 0; v.has_start() && e < v.elements(); ++e) {
        const double s = v.start_of(e);
        f->bytes(&s, sizeof s);
      }
      f->str(v.start_string);
    }
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "{%08x-%04x-%04x-%04x-%012llx}", static_cast<unsigned>(a.h >> 32),
                static_cast<unsigned>((a.h >> 16) & 0xffff), static_cast<unsigned>(a.h & 0xffff),
                static_cast<unsigned>(b.h >> 48),
                static_cast<unsigned long long>(b.h & 0xffffffffffffull));
  return buf;
}

}  // namespace footfall::fmu
