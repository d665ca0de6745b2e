// A run that throws while it runs is reported as failed, never as complete, and nothing it
// did not compute is reported as a measurement (README "Reliability"). The failing run is an
// FMU that passes every up-front check (a zip archive with an FMI 3 modelDescription.xml)
// but whose binary is not a shared object: the dynamic loader refuses it only when the run
// builds its estimator. The outside facts checked are the loader's refusal (dlopen's own
// message reaches the JSON) and the process's exit status.
#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "footfall/scenarios/json.hpp"
#include "test_util.hpp"

namespace footfall::scenarios {
namespace {

using test::CliRun;
using test::fresh_dir;
using test::run_cli;
using test::slurp;
namespace fsys = std::filesystem;

// A copy of `fmu` whose every binaries/ entry is replaced by a few bytes of text.
void write_fmu_with_broken_binary(const std::string& fmu, const fsys::path& out) {
  int err = 0;
  zip_t* in = zip_open(fmu.c_str(), ZIP_RDONLY, &err);
  ASSERT_NE(in, nullptr) << fmu;
  zip_t* dst = zip_open(out.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_NE(dst, nullptr) << out;
  static const char kText[] = "not a shared object\n";
  const zip_int64_t n = zip_get_num_entries(in, 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const std::string name = zip_get_name(in, static_cast<zip_uint64_t>(i), 0);
    zip_source_t* src = name.rfind("binaries/", 0) == 0 && name.back() != '/'
                            ? zip_source_buffer(dst, kText, sizeof kText - 1, 0)
                            : zip_source_zip(dst, in, static_cast<zip_uint64_t>(i), 0, 0, -1);
    ASSERT_NE(src, nullptr) << name;
    ASSERT_GE(zip_file_add(dst, name.c_str(), src, ZIP_FL_OVERWRITE), 0) << name;
  }
  ASSERT_EQ(zip_close(dst), 0) << zip_strerror(dst);
  zip_discard(in);
}

TEST(FailedRun, ARunThatThrowsIsFailedNeverComplete) {
  const fsys::path dir = fresh_dir("failed_run");
  write_fmu_with_broken_binary(FOOTFALL_FMU3_PATH, dir / "broken.fmu");
  std::ofstream(dir / "s.yaml") << "name: broken\nduration: 1\nsettle: 0.5\n"
                                   "estimator: {backend: fmi3, fmu: broken.fmu}\n";
  const CliRun r = run_cli({"run", (dir / "s.yaml").string(), "--no-progress", "--out",
                            (dir / "out").string()}, dir, 60);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;  // a failed run, not a usage error
  EXPECT_NE(r.out.find("dlopen failed"), std::string::npos) << r.out;
  const Json run = Json::parse(slurp(dir / "out" / "broken.timed.json"));
  EXPECT_FALSE(run.at("complete").as_bool());
  EXPECT_EQ(run.at("status").as_string(), "failed");
  EXPECT_FALSE(run.at("passed").as_bool());
  EXPECT_EQ(run.at("stop").at("outcome").as_string(), "error");
  EXPECT_NE(run.at("error").as_string().find("file too short"), std::string::npos)
      << run.at("error").as_string();
  EXPECT_TRUE(run.at("metrics").is_null()) << "a run that never ran reported metrics";
  const Json summary = Json::parse(slurp(dir / "out" / "summary.json"));
  bool found = false;
  for (const Json& e : summary.at("runs").items()) {
    found = true;
    EXPECT_FALSE(e.at("complete").as_bool());
    EXPECT_TRUE(e.at("metrics").is_null());
  }
  EXPECT_TRUE(found) << slurp(dir / "out" / "summary.json");
}

}  // namespace
}  // namespace footfall::scenarios
