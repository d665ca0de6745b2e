// printf-style text for the scenarios library's reports, tables and files (one definition
// instead of one per file).
#pragma once

#include <cstdio>
#include <string>

namespace footfall::scenarios {

// snprintf(f, a...) as a string; output past 1023 characters is cut.
template <class... A>
std::string fmt(const char* f, A... a) {
  char buf[1024];
  std::snprintf(buf, sizeof buf, f, a...);
  return buf;
}

// v with 17 significant digits ("%.17g"): text that strtod reads back bit for bit.
inline std::string num17(double v) { return fmt("%.17g", v); }
// A time (or any number) in messages: 6 significant digits ("%.6g").
inline std::string fmt_time(double t) { return fmt("%.6g", t); }

}  // namespace footfall::scenarios
