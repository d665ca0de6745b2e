// What built this footfall: the project version (CMake's project(VERSION)), the git revision
// of the source tree at build time (12 hex digits, "-dirty" with uncommitted changes, "unknown"
// outside a git checkout; cmake/build_info.cmake) and the hash of the running executable.
// `footfall --version` prints them; every run JSON, suite summary and trace trailer records
// them; the suite's and the sweep's resume keys use build_id(), so a result is resumed only by
// the very binary that wrote it.
#pragma once

#include <string>

namespace footfall {
const char* build_version();   // e.g. "0.1.0"
const char* build_revision();  // e.g. "6374f01a2b3c" or "6374f01a2b3c-dirty"
}  // namespace footfall

namespace footfall::scenarios {
// "<version>+<revision>.<binary hash>", e.g. "0.1.0+6374f01a2b3c.38609d6eb35b5073".
const std::string& build_id();
}  // namespace footfall::scenarios
