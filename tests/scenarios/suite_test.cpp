// The suite runner: a short scenario run twice is bit-identical; the exit code turns non-zero
// when a metric leaves its tolerance; outputs are written; the determinism check passes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {
namespace {

namespace fsys = std::filesystem;
const std::string kData = std::string(FOOTFALL_SOURCE_DIR) + "/tests/scenarios/data/";

fsys::path fresh_dir(const std::string& tag) {
  const fsys::path p = fsys::temp_directory_path() /
                       ("footfall_suite_test_" + tag + "_" +
                        std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fsys::remove_all(p);
  return p;
}

SuiteOptions quiet(std::ostringstream& table, std::ostringstream& err) {
  SuiteOptions opt;
  opt.out = &table;
  opt.err = &err;
  opt.progress = false;
  opt.jobs = 2;
  return opt;
}

TEST(Suite, ShortScenarioRunTwiceIsBitIdentical) {
  const ScenarioFile sf = load_scenario_file(kData + "tiny_pass.yaml");
  SimulationConfig cfg = sf.config_for(control::ControlMode::kEventBased);
  cfg.duration = 0.6;
  const SimulationResult a = run_simulation(cfg);
  const SimulationResult b = run_simulation(cfg);
  ASSERT_EQ(a.trace.size(), 601u);
  std::string where;
  EXPECT_TRUE(traces_identical(a, b, &where)) << where;
  // The per-run JSON summaries agree too, except for the wall time (the last field).
  auto json = [&](const SimulationResult& r) {
    RunReport rep;
    rep.scenario = "tiny";
    rep.run_name = "tiny/event";
    rep.result = r;
    const std::string j = run_json(rep);
    return j.substr(0, j.rfind("\"wall_s\""));
  };
  EXPECT_EQ(json(a), json(b));

  // The comparison does see a difference: another sensor-noise seed.
  SimulationConfig other = cfg;
  other.plant.sensors.seed += 1;
  const SimulationResult c = run_simulation(other);
  EXPECT_FALSE(traces_identical(a, c, &where));
  EXPECT_NE(where.find("differs"), std::string::npos) << where;
}

TEST(Suite, ExitCodeTurnsNonZeroWhenAMetricLeavesItsTolerance) {
  const fsys::path dir = fresh_dir("in");
  const fsys::path out = fresh_dir("out");
  fsys::create_directories(dir);
  fsys::copy_file(kData + "tiny_pass.yaml", dir / "a_pass.yaml");

  std::ostringstream table, err;
  SuiteOptions opt = quiet(table, err);
  opt.out_dir = out.string();
  const SuiteReport ok = run_suite(dir.string(), opt);
  EXPECT_EQ(ok.exit_code, kExitPass) << table.str() << err.str();
  ASSERT_EQ(ok.runs.size(), 1u);
  EXPECT_TRUE(ok.runs[0].passed());
  EXPECT_TRUE(fsys::exists(out / "summary.json"));
  EXPECT_TRUE(fsys::exists(out / "tiny_pass.timed.json"));
  EXPECT_NE(table.str().find("tiny_pass"), std::string::npos);

  // The same suite plus a scenario that expects perfect detection: it fails, the suite fails.
  fsys::copy_file(kData + "tiny_impossible.yaml", dir / "b_impossible.yaml");
  std::ostringstream table2, err2;
  SuiteOptions opt2 = quiet(table2, err2);
  opt2.out_dir = out.string();
  const SuiteReport bad = run_suite(dir.string(), opt2);
  EXPECT_EQ(bad.exit_code, kExitFail);
  ASSERT_EQ(bad.runs.size(), 2u);
  EXPECT_TRUE(bad.runs[0].passed());
  EXPECT_FALSE(bad.runs[1].passed());
  EXPECT_NE(table2.str().find("FAIL  tiny_impossible/timed: accuracy = "), std::string::npos)
      << table2.str();
  EXPECT_NE(table2.str().find("< min 1"), std::string::npos) << table2.str();
  std::ifstream summary(out / "summary.json");
  std::stringstream text;
  text << summary.rdbuf();
  EXPECT_NE(text.str().find("\"runs_failed\": 1"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("\"exit_code\": 1"), std::string::npos);
  // No temporary files are left behind.
  for (const auto& e : fsys::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  fsys::remove_all(dir);
  fsys::remove_all(out);
}

TEST(Suite, DeterminismCheckRepeatsARunInParallel) {
  std::ostringstream table, err;
  SuiteOptions opt = quiet(table, err);
  opt.determinism_check = true;
  const SuiteReport rep = run_scenarios({kData + "tiny_pass.yaml"}, opt);
  EXPECT_TRUE(rep.determinism_checked);
  EXPECT_TRUE(rep.determinism_ok) << rep.determinism_detail;
  EXPECT_EQ(rep.determinism_run, "tiny_pass/timed");
  EXPECT_EQ(rep.exit_code, kExitPass) << table.str();
  EXPECT_NE(table.str().find("determinism (tiny_pass/timed): ok, bit-identical (1001 samples)"),
            std::string::npos)
      << table.str();
}

TEST(Suite, EmptyOrMissingDirectoryIsBadInput) {
  std::ostringstream table, err;
  const SuiteOptions opt = quiet(table, err);
  EXPECT_EQ(run_suite("/nonexistent/footfall/suite", opt).exit_code, kExitBadInput);
  const fsys::path dir = fresh_dir("empty");
  fsys::create_directories(dir);
  EXPECT_EQ(run_suite(dir.string(), opt).exit_code, kExitBadInput);
  EXPECT_EQ(suite_command(dir.string(), opt), kExitBadInput);
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace footfall::scenarios
