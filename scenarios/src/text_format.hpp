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

}  // namespace footfall::scenarios
