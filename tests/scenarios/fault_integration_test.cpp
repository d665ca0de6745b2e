// Integrator failure and a NaN torque: the run stops with the time and the reason, keeps what
// it simulated, and every output says it is incomplete (the trace's trailer, the run JSON,
// the suite index); the command line exits non-zero with the time and the reason.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_util.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {
namespace {

namespace fsys = std::filesystem;
using test::fresh_dir;  // tests/scenarios/test_util.hpp
using test::slurp;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

SimulationConfig short_trot() {
  SimulationConfig c;
  c.name = "stiff";
  c.duration = 0.6;
  c.settle = 0.1;
  return c;
}

// Checks the CSV: header, one row per sample, every row numeric with the header's column
// count, and the trailer as the last line. Returns the trailer.
std::string check_trace(const fsys::path& csv, size_t samples) {
  const auto lines = lines_of(slurp(csv));
  EXPECT_EQ(lines.size(), samples + 2);  // header + rows + trailer
  if (lines.size() < 2) return "";
  const size_t cols = std::count(lines[0].begin(), lines[0].end(), ',') + 1;
  for (size_t i = 1; i + 1 < lines.size(); ++i) {
    EXPECT_EQ(static_cast<size_t>(std::count(lines[i].begin(), lines[i].end(), ',')) + 1, cols) << i;
    EXPECT_EQ(lines[i].find_first_not_of("0123456789.,-+eE"), std::string::npos) << i;
  }
  return lines.back();
}

TEST(IntegrationFault, AbsurdlyStiffContactStopsTheRunWithTimeAndReason) {
  SimulationConfig cfg = short_trot();
  // N/m, the range's top, with CVODE allowed only 20 steps per sample: the first contact
  // needs more. (1e15 N/m, used before, is out of the scenario range now, and with the rotor
  // plant's reduced equations CVODE got through it, the robot bouncing off as "fallen".)
  cfg.plant.contact.stiffness = 1e8;
  cfg.plant.integrator.max_steps = 20;
  const SimulationResult r = run_simulation(cfg);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.outcome, RunOutcome::kIntegrationFailed);
  ASSERT_FALSE(r.trace.empty());
  EXPECT_EQ(r.stop_time, r.trace.back().t);
  EXPECT_LT(r.stop_time, cfg.duration);
  EXPECT_GT(r.failure_time, r.stop_time);  // inside the interval after the last sample
  EXPECT_LT(r.failure_time, r.stop_time + cfg.dt);
  EXPECT_NE(r.stop_reason.find("CVODE failed at t = "), std::string::npos) << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("after the sample at t = "), std::string::npos) << r.stop_reason;
  for (const Sample& s : r.trace) ASSERT_TRUE(s.p_WB.allFinite() && std::isfinite(s.t));
  EXPECT_THROW(require_complete(r), std::runtime_error);

  const fsys::path dir = fresh_dir("stiff");
  write_trace_csv(r, (dir / "t.csv").string());
  const std::string trailer = check_trace(dir / "t.csv", r.trace.size());
  EXPECT_EQ(trailer.rfind("# footfall-trace: complete=0 samples=" + std::to_string(r.trace.size()) +
                              " t_end=",
                          0),
            0u)
      << trailer;
  EXPECT_NE(trailer.find("outcome=integration_failed failure_t="), std::string::npos) << trailer;
  EXPECT_NE(trailer.find("reason=\"integration failed"), std::string::npos) << trailer;
  // Only the trace: no temporary left beside it.
  int n = 0;
  for ([[maybe_unused]] const auto& e : fsys::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 1);
  fsys::remove_all(dir);
}

TEST(IntegrationFault, NanTorqueIsRefusedByThePlantAndStopsTheRun) {
  SimulationConfig cfg = short_trot();
  cfg.faults.nan_torque_at_s = 0.3;
  cfg.faults.nan_torque_joint = 5;
  const SimulationResult r = run_simulation(cfg);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.outcome, RunOutcome::kTorqueRefused);
  ASSERT_EQ(r.trace.size(), 301u);  // samples 0 .. 0.3 s
  EXPECT_EQ(r.stop_time, 0.3);
  EXPECT_TRUE(std::isnan(r.failure_time));
  EXPECT_NE(r.stop_reason.find("refused the joint torques after the sample at t = 0.3 s"),
            std::string::npos)
      << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("nan"), std::string::npos) << r.stop_reason;
  // Up to the fault the run is the fault-free one, bit for bit.
  SimulationConfig clean = cfg;
  clean.faults = {};
  clean.duration = 0.3;
  const SimulationResult c = run_simulation(clean);
  ASSERT_TRUE(c.complete);
  std::string where;
  EXPECT_TRUE(traces_identical(r, c, &where)) << where;
  EXPECT_EQ(trace_trailer(c).rfind("# footfall-trace: complete=1 samples=301 ", 0), 0u) << trace_trailer(c);
}

// In the suite: the failed run is reported (ERROR, exit 1), its JSON says complete: false
// with the time and reason, its trace is there with the incomplete trailer, and the other
// run is unaffected; the index lists both.
TEST(IntegrationFault, SuiteMarksTheFailedRunIncompleteAndKeepsTheOthers) {
  const fsys::path in = fresh_dir("suite_in"), out = fresh_dir("suite_out");
  std::ofstream(in / "a_ok.yaml") << "name: a_ok\nduration: 0.5\nsettle: 0.1\nseed: 3\n"
                                     "gait: {type: trot, period: 0.5, t0: 0.2}\n";
  std::ofstream(in / "b_stiff.yaml")
      << "name: b_stiff\nduration: 0.5\nsettle: 0.1\nintegrator: {max_steps: 1}\n";
  std::ostringstream table, err;
  SuiteOptions opt;
  opt.out = &table;
  opt.err = &err;
  opt.progress = false;
  opt.jobs = 2;
  opt.out_dir = out.string();
  opt.write_traces = true;
  const SuiteReport rep = run_suite(in.string(), opt);
  EXPECT_EQ(rep.exit_code, kExitFail) << table.str() << err.str();
  ASSERT_EQ(rep.runs.size(), 2u);
  EXPECT_EQ(rep.runs[0].state, RunState::kDone);
  EXPECT_TRUE(rep.runs[0].passed());
  EXPECT_EQ(rep.runs[1].state, RunState::kFailed);
  EXPECT_NE(table.str().find("ERROR b_stiff/timed: integration failed after the sample at t = "),
            std::string::npos)
      << table.str();

  const Json bad = Json::parse(slurp(out / "b_stiff.timed.json"));
  EXPECT_FALSE(bad.at("complete").as_bool());
  EXPECT_EQ(bad.at("status").as_string(), "failed");
  EXPECT_EQ(bad.at("stop").at("outcome").as_string(), "integration_failed");
  EXPECT_GE(bad.at("stop").at("time_s").as_number(), 0.0);
  EXPECT_NE(bad.at("stop").at("reason").as_string().find("CV_TOO_MUCH_WORK"), std::string::npos);
  const std::string tail = lines_of(slurp(out / "b_stiff.timed.csv")).back();
  EXPECT_EQ(tail.rfind("# footfall-trace: complete=0 ", 0), 0u) << tail;
  EXPECT_NE(tail.find(" key=" + rep.runs[1].key), std::string::npos) << tail;

  const Json good = Json::parse(slurp(out / "a_ok.timed.json"));
  EXPECT_TRUE(good.at("complete").as_bool());
  EXPECT_EQ(good.at("status").as_string(), "done");
  EXPECT_EQ(lines_of(slurp(out / "a_ok.timed.csv")).back().rfind("# footfall-trace: complete=1 ", 0), 0u);

  const Json index = Json::parse(slurp(out / "summary.json"));
  EXPECT_TRUE(index.at("complete").as_bool());  // the suite itself ran to its end
  EXPECT_EQ(index.at("counts").at("done").as_number(), 1);
  EXPECT_EQ(index.at("counts").at("failed").as_number(), 1);
  EXPECT_EQ(index.at("runs").items()[1].at("status").as_string(), "failed");
  fsys::remove_all(in);
  fsys::remove_all(out);
}

// The command line: non-zero exit, the time and the reason on stderr, the trace written with
// the incomplete trailer. (The stiffest contact the command line accepts, 1e8 N/m, with at most
// 20 CVODE steps per sample: the 1e15 N/m used before is now refused as out of range, exit 2.)
TEST(IntegrationFault, CommandLineExitsNonZeroWithTimeAndReason) {
  const fsys::path dir = fresh_dir("cli");
  const std::string csv = (dir / "trace.csv").string();
  const std::string cmd = std::string(FOOTFALL_CLI) + " trot --duration 0.5 --settle 0.1 --contact-stiffness 1e8 --max-steps 20 --out " +
                          csv + " > " + (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string();
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(dir / "err.txt");
  EXPECT_NE(err.find("footfall: error: trot stopped at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("CVODE failed at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("marked complete=0"), std::string::npos) << err;
  EXPECT_EQ(lines_of(slurp(csv)).back().rfind("# footfall-trace: complete=0 ", 0), 0u);

  const std::string cmd2 = std::string(FOOTFALL_CLI) + " trot --duration 0.5 --settle 0.1 --nan-torque-at 0.2 2> " +
                           (dir / "err2.txt").string() + " > /dev/null";
  const int status2 = std::system(cmd2.c_str());
  ASSERT_TRUE(WIFEXITED(status2));
  EXPECT_EQ(WEXITSTATUS(status2), 1);
  EXPECT_NE(slurp(dir / "err2.txt").find("stopped at t = 0.2 s: the plant refused the joint torques"),
            std::string::npos)
      << slurp(dir / "err2.txt");
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace footfall::scenarios
