// `footfall compare-observers`: the job list has the rotor, friction, trunk-state and
// swing-speed axes and each row's
// config carries its axis' change (rotor model, friction compensation and its mismatch
// factor, trunk-state source, swing speed, the realistic configuration); the command line
// runs a selection of axes, writes the Markdown table to --out (header, one row per job in
// order, the ratio column = settled continuous / discrete of the row), shows progress on
// stderr only when asked (stderr is a file here, not a terminal) and refuses an unknown axis
// with exit 2 naming the known ones. The outside fact of the CLI case is the file the process
// wrote and its exit status; of the physics bound, the paper's claim (Fig. 3) that the
// discrete observer beats the continuous one when nothing but the discretization separates
// them (ideal sensors, no friction, the estimator's rotors exact: 1.85 measured on a 3 s row,
// see observer_gap_test.cpp for the 6 s runs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/scenarios/compare_observers.hpp"
#include "test_util.hpp"

namespace footfall::scenarios {
namespace {

SimulationConfig base() { return observer_comparison_base(); }

const ObserverComparisonJob* find(const std::vector<ObserverComparisonJob>& jobs,
                                  const std::string& sweep, const std::string& value_part) {
  for (const auto& j : jobs)
    if (j.sweep == sweep && j.value.find(value_part) != std::string::npos) return &j;
  return nullptr;
}

TEST(CompareObservers, JobsCarryTheirAxisChange) {
  const SimulationConfig b = base();
  const auto jobs = observer_comparison_jobs(b, false, 2.5);
  const auto axes = observer_comparison_axes(jobs);
  for (const char* a : {"baseline", "cutoff", "encoder", "ideal", "rotors", "friction compensation",
                        "trunk state", "swing speed", "realistic"})
    EXPECT_NE(std::find(axes.begin(), axes.end(), a), axes.end()) << a;
  // The baseline is the paper scenario unchanged (its full duration).
  ASSERT_EQ(jobs[0].sweep, "baseline");
  EXPECT_EQ(jobs[0].config.duration, b.duration);
  EXPECT_EQ(jobs[0].config.estimator_rotors, b.estimator_rotors);

  const auto* exact = find(jobs, "rotors", "estimator exact (spinning");
  ASSERT_NE(exact, nullptr);
  EXPECT_EQ(exact->config.estimator_rotors, model::RotorModel::kExact);
  EXPECT_EQ(exact->config.duration, 2.5);              // a new axis: the short duration
  EXPECT_EQ(find(jobs, "rotors", "lumped"), nullptr);  // a --full row

  const auto* fc = find(jobs, "friction compensation", "s = 0.5");
  ASSERT_NE(fc, nullptr);
  EXPECT_TRUE(fc->config.estimator.friction_compensation.enabled);
  EXPECT_EQ(fc->config.estimator.friction_compensation.scale, 0.5);
  EXPECT_FALSE(b.estimator.friction_compensation.enabled);  // off by default

  const auto* ts = find(jobs, "trunk state", "0.02");
  ASSERT_NE(ts, nullptr);
  EXPECT_EQ(ts->config.trunk_state, TrunkStateSource::kTruthNoise);
  EXPECT_EQ(b.trunk_state, TrunkStateSource::kKalman);

  const auto* sw = find(jobs, "swing speed", "period 0.40 s, apex 0.16 m");
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(sw->config.controller.gait.period_s, 0.4);
  EXPECT_EQ(sw->config.controller.swing.apex_height, 0.16);
  EXPECT_EQ(b.controller.gait.period_s, 0.8);  // the paper scenario's slow trot

  const auto* re = find(jobs, "realistic", "period 0.40 s");
  ASSERT_NE(re, nullptr);
  EXPECT_EQ(re->config.estimator_rotors, model::RotorModel::kExact);
  EXPECT_TRUE(re->config.estimator.friction_compensation.enabled);
  EXPECT_EQ(re->config.estimator.friction_compensation.scale, 1.0);
  EXPECT_EQ(re->config.plant.sensors.encoder_counts_per_motor_rev, 16384);
  EXPECT_TRUE(re->config.plant.joint_friction);  // the plant keeps every effect
  EXPECT_TRUE(re->config.plant.actuator);
  EXPECT_EQ(re->config.plant.sensors.tau_noise_std, b.plant.sensors.tau_noise_std);
  EXPECT_EQ(re->config.controller.swing.apex_height, 0.16);
  EXPECT_EQ(re->config.duration, b.duration);  // the target row runs the full scenario

  // --full adds the long sweeps at the base duration.
  const auto full = observer_comparison_jobs(b, true, 2.5);
  EXPECT_GT(full.size(), jobs.size() + 20);
  const auto* grid = find(full, "realistic grid", "period 0.50 s, apex 0.12 m");
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(grid->config.duration, b.duration);
  const auto* arm = find(full, "realistic decomposition", "armature");
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->config.estimator_rotors, model::RotorModel::kArmature);
  EXPECT_TRUE(arm->config.estimator.friction_compensation.enabled);
  EXPECT_EQ(arm->config.controller.gait.period_s, 0.4);
  const auto* seed = find(full, "realistic seeds", "seed 3");
  ASSERT_NE(seed, nullptr);
  EXPECT_EQ(seed->config.plant.sensors.seed, 3u);
  const auto* lumped = find(full, "rotors", "lumped");
  ASSERT_NE(lumped, nullptr);
  EXPECT_EQ(lumped->config.estimator_rotors, model::RotorModel::kLumped);

  // Selection keeps the order; an unknown axis names the known ones.
  const auto sel = select_axes(jobs, "rotors,baseline");
  ASSERT_EQ(sel.size(), 3u);
  EXPECT_EQ(sel[0].sweep, "baseline");
  EXPECT_EQ(sel[1].sweep, "rotors");
  try {
    select_axes(jobs, "rotors,nope");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'friction compensation'"), std::string::npos) << e.what();
  }
}

// The table's rows: "| sweep | value | ... | ratio | stance | run |"; cells split on '|'.
std::vector<std::vector<std::string>> table_rows(const std::string& md) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::istringstream ls(line.substr(1));
    for (std::string c; std::getline(ls, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    rows.push_back(cells);
  }
  return rows;
}

TEST(CompareObservers, CommandLineWritesTheTableOfTheSelectedAxes) {
  const auto dir = test::fresh_dir("compare_observers");
  const auto out = dir / "table.md";
  // 6 s rows (the scenario's whole length, the cap of --short-duration): the progress line is
  // drawn after 1 s of wall time, and two 2.5 s rows ended in under a second once the plant got
  // faster.
  const test::CliRun r = test::run_cli({"compare-observers", "--axes", "rotors", "--short-duration",
                                        "6", "--progress", "--out", out.string()},
                                       dir, 300);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = test::slurp(out);
  EXPECT_EQ(md, r.out) << "--out holds the table printed on stdout";
  const auto rows = table_rows(md);
  ASSERT_EQ(rows.size(), 3u) << md;  // header + the two rotor rows
  EXPECT_EQ(rows[0][0], "sweep");
  EXPECT_NE(rows[0][4].find("settled ratio"), std::string::npos);
  for (size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 7u) << md;
    EXPECT_EQ(rows[i][0], "rotors");
    EXPECT_EQ(rows[i][6], "6.0") << "the row's simulated time [s]";
    // ratio = settled continuous / discrete of the row (to the table's 2 decimals).
    double c = 0, d = 0, integral = 0;
    ASSERT_EQ(std::sscanf(rows[i][3].c_str(), "%lf / %lf / %lf", &c, &d, &integral), 3);
    EXPECT_NEAR(std::atof(rows[i][4].c_str()), c / d, 0.006 + 0.01 * c / d) << rows[i][1];
  }
  EXPECT_NE(rows[1][1].find("exact (spinning"), std::string::npos);
  ASSERT_NE(rows[2][1].find("ideal sensors"), std::string::npos);
  // Ideal sensors, no friction, exact estimator rotors: discrete clearly below continuous
  // (measured 1.84 on 2.5 s, 1.85 on 3 s, 1.84 on 6 s; bound 1.6).
  EXPECT_GT(std::atof(rows[2][4].c_str()), 1.6) << md;
  // Progress went to stderr (asked for: stderr is a file here), never into the table.
  EXPECT_NE(r.err.find("compare-observers: "), std::string::npos) << r.err;
  EXPECT_EQ(md.find("samples/s"), std::string::npos);

  // Without --progress and with stderr not a terminal: nothing on stderr.
  const auto out2 = dir / "table2.md";
  const test::CliRun q = test::run_cli(
      {"compare-observers", "--axes", "baseline", "--duration", "1.2", "--out", out2.string()}, dir,
      120);
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.err, "");
  EXPECT_EQ(table_rows(test::slurp(out2)).size(), 2u);

  const test::CliRun bad = test::run_cli({"compare-observers", "--axes", "rotor"}, dir, 30);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown axis 'rotor'"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace footfall::scenarios
