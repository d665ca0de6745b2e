// The FMU binaries are self-contained: on the unzipped binary, ldd (LD_LIBRARY_PATH unset)
// resolves every dependency either inside the FMU's binaries/x86_64-linux/ or to the base
// system (libc, libm, libstdc++, libgcc_s, ld-linux); no Simbody / SUNDIALS library is
// needed; only FMI functions are exported.
#include <gtest/gtest.h>

#include <cstdio>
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

class SelfContained : public ::testing::TestWithParam<int> {};

TEST_P(SelfContained, LddFindsOnlyBundledAndBaseLibraries) {
  const Fmu fmu(test::fmu_path(GetParam()));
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
  std::istringstream is(out);
  std::string line;
  int bundled = 0;
  while (std::getline(is, line)) {
    std::istringstream ls(line);
    std::string name, arrow, path;
    ls >> name >> arrow >> path;
    if (arrow != "=>") continue;  // vdso and the loader line
    if (is_base(name)) continue;
    EXPECT_EQ(path.rfind(dir + "/", 0), 0u) << name << " resolves outside the FMU: " << path;
    ++bundled;
  }
  EXPECT_GE(bundled, 1) << out;  // urdfdom & co. come from inside the FMU
}

TEST_P(SelfContained, NeedsNoSimbodyOrSundials) {
  const Fmu fmu(test::fmu_path(GetParam()));
  const std::string needed = run("readelf -d '" + fmu.binary_path() + "' 2>&1");
  EXPECT_NE(needed.find("NEEDED"), std::string::npos) << needed;
  for (const char* bad : {"SimTK", "sundials", "simbody"}) {
    EXPECT_EQ(needed.find(bad), std::string::npos) << bad << "\n" << needed;
  }
  EXPECT_NE(needed.find("$ORIGIN"), std::string::npos) << needed;
  const std::string syms = run("nm -D --defined-only '" + fmu.binary_path() + "' 2>&1");
  std::istringstream is(syms);
  std::string addr, type, name;
  int n = 0;
  const std::string prefix = GetParam() == 2 ? "fmi2" : "fmi3";
  while (is >> addr >> type >> name) {
    EXPECT_EQ(name.rfind(prefix, 0), 0u) << "exported non-FMI symbol " << name;
    ++n;
  }
  EXPECT_EQ(n, GetParam() == 2 ? 34 : 75);
}

INSTANTIATE_TEST_SUITE_P(Fmi, SelfContained, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace footfall::fmu
