// The FMU binaries are self-contained: on the unzipped binary, ldd (LD_LIBRARY_PATH unset)
// resolves every dependency either inside the FMU's binaries/<platform>/ or to the base
// system (libc, libm, libstdc++, libgcc_s, ld-linux); only FMI functions are exported. The
// estimator needs no Simbody / SUNDIALS library; the plant needs Simbody's (bundled, with
// BLAS / LAPACK) and no SUNDIALS library (CVODE is linked statically, its symbols local).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "fmu_test_util.hpp"

namespace footfall::fmu {
namespace {

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  pclose(p);
  return out;
}

struct Case {
  int version;
  const char* path;
  bool simbody;  // the plant
  const char* name;
};
const Case kCases[] = {{2, FOOTFALL_FMU2_PATH, false, "estimator_fmi2"},
                       {3, FOOTFALL_FMU3_PATH, false, "estimator_fmi3"},
                       {2, FOOTFALL_PLANT_FMU2_PATH, true, "plant_fmi2"},
                       {3, FOOTFALL_PLANT_FMU3_PATH, true, "plant_fmi3"}};

class SelfContained : public ::testing::TestWithParam<Case> {};

TEST_P(SelfContained, LddFindsOnlyBundledAndBaseLibraries) {
  const Fmu fmu(GetParam().path);
  const std::string bin = fmu.binary_path();
  const std::string dir = std::filesystem::path(bin).parent_path().string();
  const std::string out = run("env -u LD_LIBRARY_PATH ldd '" + bin + "' 2>&1");
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.find("not found"), std::string::npos) << out;
  // Base system libraries, by file-name prefix.
  const auto is_base = [](const std::string& name) {
    for (const char* b : {"linux-vdso.so", "ld-linux-x86-64.so", "libc.so", "libm.so",
                          "libstdc++.so", "libgcc_s.so"}) {
      if (name.rfind(b, 0) == 0) return true;
    }
    return false;
  };
  // Every system library it loads is named in documentation/externalDependencies.txt (FMI 2.0.x
  // section 2.3: "should be present to document these dependencies"; FMI 3.0: must).
  std::ifstream deps_file(std::filesystem::path(fmu.unpacked_dir()) / "documentation" /
                          "externalDependencies.txt");
  const std::string deps((std::istreambuf_iterator<char>(deps_file)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(deps.empty());
  std::istringstream is(out);
  std::string line;
  int bundled = 0;
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    std::string name, arrow, path;
    ls >> name >> arrow >> path;
    if (name.rfind("/lib64/ld-linux", 0) == 0) name = "ld-linux-x86-64.so.2";  // the loader line
    if (is_base(name) && name.rfind("linux-vdso", 0) != 0) {
      EXPECT_NE(deps.find(name), std::string::npos) << name << " is not in externalDependencies.txt";
    }
    if (arrow != "=>") continue;  // vdso and the loader line
    if (is_base(name)) continue;
    EXPECT_EQ(path.rfind(dir + "/", 0), 0u) << name << " resolves outside the FMU: " << path;
    ++bundled;
  }
  EXPECT_GE(bundled, GetParam().simbody ? 3 : 1) << out;  // urdfdom (and Simbody) from inside
  if (GetParam().simbody) {
    for (const char* lib : {"libSimTKsimbody.so", "libSimTKmath.so", "libSimTKcommon.so"})
      EXPECT_NE(out.find(dir + "/" + lib), std::string::npos) << lib << " not bundled:\n" << out;
  }
}

TEST_P(SelfContained, NeedsOnlyItsOwnLibrariesAndExportsOnlyFmi) {
  const Case& c = GetParam();
  const Fmu fmu(c.path);
  const std::string needed = run("readelf -d '" + fmu.binary_path() + "' 2>&1");
  EXPECT_NE(needed.find("NEEDED"), std::string::npos) << needed;
  EXPECT_EQ(needed.find("sundials"), std::string::npos) << needed;
  for (const char* simbody : {"SimTK"})
    EXPECT_EQ(needed.find(simbody) != std::string::npos, c.simbody) << needed;
  EXPECT_NE(needed.find("$ORIGIN"), std::string::npos) << needed;
  const std::string syms = run("nm -D --defined-only '" + fmu.binary_path() + "' 2>&1");
  std::istringstream is(syms);
  std::string addr, type, name;
  int n = 0;
  const std::string prefix = c.version == 2 ? "fmi2" : "fmi3";
  while (is >> addr >> type >> name) {
    EXPECT_EQ(name.rfind(prefix, 0), 0u) << "exported non-FMI symbol " << name;
    ++n;
  }
  EXPECT_EQ(n, c.version == 2 ? 34 : 75);  // the standard's function lists
  // CVODE's functions are not even imported: they are resolved inside the binary.
  const std::string undefined = run("nm -D --undefined-only '" + fmu.binary_path() + "' 2>&1");
  EXPECT_EQ(undefined.find("CVode"), std::string::npos) << undefined;
  EXPECT_EQ(undefined.find("N_V"), std::string::npos) << undefined;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_P(SelfContained, LicensesCoverEverythingItContains) {
  // FMI 3.0 section 2.5.1.1, "Directory licenses": if present it must hold the entry point
  // license.spdx, license.txt or license.html, and the standard strongly recommends bundling
  // every license of the FMU's code and binaries. Both versions use that layout. Checked: the
  // entry point exists; footfall's text is the repository's LICENSE; every library in the
  // binaries folder has a line naming it and its license file, which exists and is not
  // empty; the code compiled in is named (Eigen in both, SUNDIALS' CVODE in the plant).
  const Fmu fmu(GetParam().path);
  const std::filesystem::path lic = std::filesystem::path(fmu.unpacked_dir()) / "documentation" / "licenses";
  const std::string index = read_file(lic / "license.txt");
  ASSERT_FALSE(index.empty()) << "no documentation/licenses/license.txt";
  EXPECT_EQ(read_file(lic / "footfall.txt"), read_file(FOOTFALL_LICENSE_FILE));
  const std::filesystem::path bin = fmu.binary_path();
  int libraries = 0;
  for (const auto& e : std::filesystem::directory_iterator(bin.parent_path())) {
    const std::string name = e.path().filename().string();
    if (name == bin.filename().string()) continue;
    ++libraries;
    // Its own line: "  <library>, <package>: <package>.txt".
    const std::size_t at = index.find("\n  " + name + ", ");
    ASSERT_NE(at, std::string::npos) << name << " is not in license.txt:\n" << index;
    const std::size_t end = index.find('\n', at + 1);
    const std::string line = index.substr(at + 1, end - at - 1);
    const std::size_t colon = line.find(": ");
    ASSERT_NE(colon, std::string::npos) << line;
    const std::string file = line.substr(colon + 2);
    EXPECT_GT(read_file(lic / file).size(), 100u) << name << ": " << file;
  }
  EXPECT_EQ(index.find("no Debian package owns"), std::string::npos) << index;
  // urdfdom, console_bridge, tinyxml; the plant also Simbody's three, BLAS, LAPACK, gfortran,
  // quadmath (Debian 12).
  EXPECT_GE(libraries, GetParam().simbody ? 10 : 3);
  EXPECT_NE(index.find("  libeigen3-dev: libeigen3-dev.txt"), std::string::npos) << index;
  EXPECT_EQ(index.find("  libsundials-dev: libsundials-dev.txt") != std::string::npos, GetParam().simbody)
      << index;
  for (const char* f : {"libeigen3-dev.txt", "libsundials-dev.txt"}) {
    if (index.find(f) != std::string::npos) {
      EXPECT_GT(read_file(lic / f).size(), 100u) << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fmi, SelfContained, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace footfall::fmu
