// Interrupting `footfall suite` (SIGINT / SIGTERM) end to end, with the built binary: the
// signal is sent once the first result exists; finished runs keep their results, the others
// are listed as interrupted / not started in summary.json, the exit code is 128 + signal; a
// re-run resumes (reads back the complete results with the same key, runs the rest), a changed
// scenario file or a result from another binary is re-run, and --fresh starts clean.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_util.hpp"
#include "footfall/scenarios/interrupt.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/suite.hpp"

extern char** environ;

namespace footfall::scenarios {
namespace {

namespace fsys = std::filesystem;
using test::fresh_dir;  // tests/scenarios/test_util.hpp
using test::slurp;

void write_scenario(const fsys::path& dir, int i, int seed) {
  std::ofstream(dir / ("s" + std::to_string(i) + ".yaml"))
      << "name: s" << i << "\nduration: 0.7\nsettle: 0.2\nseed: " << seed
      << "\ngait: {type: trot, t0: 0.1}\n";
}

constexpr int kRuns = 4;

// Spawns footfall with `args`; stdout/stderr into files in `log`. Returns the pid.
pid_t spawn(const std::vector<std::string>& args, const fsys::path& log) {
  std::vector<std::string> argv_s = {FOOTFALL_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, (log / "out.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, (log / "err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  EXPECT_EQ(rc, 0) << "posix_spawn " << argv[0];
  return pid;
}

int wait_exit(pid_t pid) {
  int st = 0;
  if (::waitpid(pid, &st, 0) != pid) return -1;
  return WIFEXITED(st) ? WEXITSTATUS(st) : 1000 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
}

int run_to_end(const std::vector<std::string>& args, const fsys::path& log) {
  return wait_exit(spawn(args, log));
}

// Waits until a run's JSON exists in `out` (not the index), then sends `sig`.
bool signal_after_first_result(pid_t pid, const fsys::path& out, int sig) {
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
    std::error_code ec;
    for (const auto& e : fsys::directory_iterator(out, ec)) {
      const std::string n = e.path().filename().string();
      if (n.size() > 11 && n.compare(n.size() - 11, 11, ".timed.json") == 0) {
        ::kill(pid, sig);
        return true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

Json index_of(const fsys::path& out) { return Json::parse(slurp(out / "summary.json")); }

std::map<std::string, const Json*> runs_by_name(const Json& index) {
  std::map<std::string, const Json*> m;
  for (const Json& r : index.at("runs").items()) m[r.at("scenario").as_string()] = &r;
  return m;
}

void expect_no_temporaries(const fsys::path& dir) {
  for (const auto& e : fsys::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

// After an interruption: every run is done / interrupted / not_started; done runs have a
// complete JSON, interrupted ones (if written) an incomplete one, not-started ones none.
// Returns the done runs' JSON text by scenario.
std::map<std::string, std::string> check_interrupted(const fsys::path& out, int sig) {
  const Json index = index_of(out);
  EXPECT_EQ(index.at("state").as_string(), "interrupted");
  EXPECT_FALSE(index.at("complete").as_bool());
  EXPECT_EQ(index.at("signal").as_number(), sig);
  EXPECT_EQ(index.at("exit_code").as_number(), 128 + sig);
  std::map<std::string, std::string> done;
  int n_done = 0, n_other = 0;
  for (const auto& [name, r] : runs_by_name(index)) {
    const std::string status = r->at("status").as_string();
    const fsys::path json = out / (name + ".timed.json");
    if (status == "done") {
      ++n_done;
      const Json j = Json::parse(slurp(json));
      EXPECT_TRUE(j.at("complete").as_bool()) << name;
      EXPECT_EQ(j.at("status").as_string(), "done");
      done[name] = slurp(json);
    } else if (status == "interrupted") {
      ++n_other;
      if (fsys::exists(json)) {
        const Json j = Json::parse(slurp(json));
        EXPECT_FALSE(j.at("complete").as_bool()) << name;
        EXPECT_EQ(j.at("stop").at("outcome").as_string(), "interrupted");
      }
    } else {
      EXPECT_EQ(status, "not_started") << name;
      EXPECT_FALSE(fsys::exists(json)) << name;
      ++n_other;
    }
  }
  EXPECT_GE(n_done, 1);
  EXPECT_GE(n_other, 1) << "the suite finished before the signal: make the runs longer";
  expect_no_temporaries(out);
  return done;
}

TEST(SuiteInterrupt, SigintKeepsFinishedResultsAndAReRunResumesWithoutMixing) {
  const fsys::path in = fresh_dir("in"), out = fresh_dir("out"), log = fresh_dir("log");
  for (int i = 1; i <= kRuns; ++i) write_scenario(in, i, 10 + i);
  const std::vector<std::string> args = {"suite", in.string(), "--out", out.string(), "-j", "1",
                                         "--no-progress"};
  const pid_t pid = spawn(args, log);
  ASSERT_TRUE(signal_after_first_result(pid, out, SIGINT));
  EXPECT_EQ(wait_exit(pid), 130) << slurp(log / "err.txt");
  EXPECT_NE(slurp(log / "out.txt").find("INTERRUPTED by signal 2"), std::string::npos)
      << slurp(log / "out.txt");
  const auto done = check_interrupted(out, SIGINT);
  std::vector<std::string> args2 = args;  // the re-runs on both cores
  args2[5] = "2";

  // Re-run: the finished results are read back (files untouched), the rest is run.
  EXPECT_EQ(run_to_end(args2, log), 0) << slurp(log / "out.txt") << slurp(log / "err.txt");
  Json index = index_of(out);
  EXPECT_EQ(index.at("state").as_string(), "complete");
  EXPECT_TRUE(index.at("complete").as_bool());
  EXPECT_EQ(index.at("counts").at("done").as_number(), kRuns);
  EXPECT_EQ(index.at("counts").at("resumed").as_number(), static_cast<double>(done.size()));
  for (const auto& [name, r] : runs_by_name(index)) {
    EXPECT_EQ(r->at("status").as_string(), "done") << name;
    EXPECT_EQ(r->at("resumed").as_bool(), done.count(name) == 1) << name;
    if (done.count(name)) {
      EXPECT_EQ(slurp(out / (name + ".timed.json")), done.at(name)) << name;
    }
    EXPECT_TRUE(Json::parse(slurp(out / (name + ".timed.json"))).at("complete").as_bool());
  }
  EXPECT_NE(slurp(log / "out.txt").find("resumed (earlier complete results, not re-run): s1/timed"),
            std::string::npos)
      << slurp(log / "out.txt");

  // A changed scenario file is re-run; a result claiming another binary is re-run; the rest
  // is resumed.
  const std::string key3 = Json::parse(slurp(out / "s3.timed.json")).at("resume").at("key").as_string();
  write_scenario(in, 3, 99);
  {
    std::string s1 = slurp(out / "s1.timed.json");
    const std::string k1 = Json::parse(s1).at("resume").at("key").as_string();
    s1.replace(s1.find(k1), k1.size(), std::string(k1.size(), '0'));
    std::ofstream(out / "s1.timed.json", std::ios::binary) << s1;
  }
  const std::string s2_before = slurp(out / "s2.timed.json");
  EXPECT_EQ(run_to_end(args2, log), 0) << slurp(log / "err.txt");
  index = index_of(out);
  auto runs = runs_by_name(index);
  EXPECT_FALSE(runs["s1"]->at("resumed").as_bool());
  EXPECT_TRUE(runs["s2"]->at("resumed").as_bool());
  EXPECT_FALSE(runs["s3"]->at("resumed").as_bool());
  EXPECT_TRUE(runs["s4"]->at("resumed").as_bool());
  EXPECT_EQ(slurp(out / "s2.timed.json"), s2_before);
  const Json s3 = Json::parse(slurp(out / "s3.timed.json"));
  EXPECT_NE(s3.at("resume").at("key").as_string(), key3);
  EXPECT_EQ(s3.at("resume").at("key").as_string(), runs["s3"]->at("key").as_string());
  EXPECT_NE(Json::parse(slurp(out / "s1.timed.json")).at("resume").at("key").as_string(),
            std::string(16, '0'));

  // --fresh: nothing is resumed.
  std::vector<std::string> fresh = args2;
  fresh.push_back("--fresh");
  EXPECT_EQ(run_to_end(fresh, log), 0);
  index = index_of(out);
  EXPECT_EQ(index.at("counts").at("resumed").as_number(), 0);
  EXPECT_EQ(index.at("counts").at("done").as_number(), kRuns);
  expect_no_temporaries(out);
  fsys::remove_all(in);
  fsys::remove_all(out);
  fsys::remove_all(log);
}

// SIGTERM with two workers and traces: both in-flight runs stop at their next sample; an
// interrupted run's trace says so in its trailer; exit 143.
TEST(SuiteInterrupt, SigtermStopsRunsInAllWorkersAtTheNextSample) {
  const fsys::path in = fresh_dir("in2"), out = fresh_dir("out2"), log = fresh_dir("log2");
  for (int i = 1; i <= kRuns; ++i) write_scenario(in, i, 20 + i);
  const pid_t pid = spawn({"suite", in.string(), "--out", out.string(), "-j", "2", "--traces",
                           "--no-progress"},
                          log);
  ASSERT_TRUE(signal_after_first_result(pid, out, SIGTERM));
  EXPECT_EQ(wait_exit(pid), 143) << slurp(log / "err.txt");
  check_interrupted(out, SIGTERM);
  const Json index = index_of(out);  // (the runs point into it)
  for (const auto& [name, r] : runs_by_name(index)) {
    const fsys::path csv = out / (name + ".timed.csv");
    if (r->at("status").as_string() == "interrupted" && fsys::exists(csv)) {
      const std::string text = slurp(csv);
      const std::string last = text.substr(text.rfind('\n', text.size() - 2) + 1);
      EXPECT_EQ(last.rfind("# footfall-trace: complete=0 ", 0), 0u) << last;
      EXPECT_NE(last.find("outcome=interrupted"), std::string::npos) << last;
    }
    if (r->at("status").as_string() == "not_started") {
      EXPECT_FALSE(fsys::exists(csv));
    }
  }
  fsys::remove_all(in);
  fsys::remove_all(out);
  fsys::remove_all(log);
}

// run_simulation polls the flag before every sample: raised from another thread mid-run,
// the run ends at the next sample with everything before it; raised before, after sample 0.
TEST(SuiteInterrupt, RunSimulationStopsAtTheNextSample) {
  SimulationConfig cfg;
  cfg.duration = 5.0;
  cfg.settle = 0.0;
  std::atomic<int> stop{SIGTERM};
  SimulationResult r = run_simulation(cfg, &stop);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.outcome, RunOutcome::kInterrupted);
  ASSERT_EQ(r.trace.size(), 1u);
  EXPECT_EQ(r.stop_reason, "interrupted (signal 15) before the sample at t = 0.001 s");
  stop = 0;
  std::thread raiser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    stop = SIGINT;
  });
  r = run_simulation(cfg, &stop);
  raiser.join();
  EXPECT_EQ(r.outcome, RunOutcome::kInterrupted);
  EXPECT_GT(r.trace.size(), 1u);
  EXPECT_LT(r.stop_time, cfg.duration);
  EXPECT_EQ(r.trace.back().t, r.stop_time);
  // What it simulated is the uninterrupted run's beginning, bit for bit.
  SimulationConfig shorter = cfg;
  shorter.duration = r.stop_time;
  const SimulationResult c = run_simulation(shorter);
  std::string where;
  EXPECT_TRUE(traces_identical(r, c, &where)) << where;
}

// In process: a stop flag raised before the suite starts runs nothing and says so.
TEST(SuiteInterrupt, StopFlagBeforeStartRunsNothing) {
  const fsys::path in = fresh_dir("in3"), out = fresh_dir("out3");
  write_scenario(in, 1, 1);
  write_scenario(in, 2, 2);
  std::atomic<int> stop{SIGINT};
  std::ostringstream table, err;
  SuiteOptions opt;
  opt.out = &table;
  opt.err = &err;
  opt.progress = false;
  opt.out_dir = out.string();
  opt.stop = &stop;
  const SuiteReport rep = run_suite(in.string(), opt);
  EXPECT_EQ(rep.exit_code, 130);
  EXPECT_EQ(rep.stop_signal, SIGINT);
  for (const RunReport& r : rep.runs) EXPECT_EQ(r.state, RunState::kNotStarted);
  const Json index = index_of(out);
  EXPECT_EQ(index.at("state").as_string(), "interrupted");
  EXPECT_EQ(index.at("counts").at("not_started").as_number(), 2);
  EXPECT_NE(table.str().find("not started: s1/timed, s2/timed"), std::string::npos) << table.str();
  EXPECT_EQ(exit_code_for_signal(SIGTERM), 143);
  fsys::remove_all(in);
  fsys::remove_all(out);
}

// A command that does not poll the stop flag (stand writes its trace while it runs) dies by the
// signal, and its handler removes the trace's temporary first: nothing is left behind, and a
// file that was at the output path before is untouched (SIGINT and SIGTERM; for SIGINT the
// process's status is the signal's, as a shell expects).
TEST(SignalCleanup, AStandKilledWhileWritingLeavesNoTemporaryAndKeepsTheOldFile) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fsys::path dir = fresh_dir("signal_cleanup_" + std::to_string(sig));
    const fsys::path trace = dir / "stand.csv";
    std::ofstream(trace) << "earlier\n";
    const pid_t pid = spawn({"stand", "--duration", "60", "--no-progress", "--out", trace.string()},
                            dir);
    // Wait until the temporary exists (the stand is writing), then signal.
    bool writing = false;
    const auto t0 = std::chrono::steady_clock::now();
    while (!writing && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30)) {
      for (const auto& e : fsys::directory_iterator(dir))
        writing |= e.path().filename().string().find(".tmp.") != std::string::npos;
      if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ASSERT_TRUE(writing) << "the stand never started its trace";
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(pid, sig);
    EXPECT_EQ(wait_exit(pid), 1000 + sig) << "signal " << sig;
    expect_no_temporaries(dir);
    EXPECT_EQ(slurp(trace), "earlier\n");
    fsys::remove_all(dir);
  }
}

}  // namespace
}  // namespace footfall::scenarios
