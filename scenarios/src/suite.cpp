// The scenario suite (suite.hpp): listing and loading the scenario files, and run_scenarios
// step by step (validate, plan, prepare the output directory and resume, run on the worker
// threads, the determinism check, the final outputs). The run JSON and the suite index are in
// suite_json.cpp, the hashes and resume keys in suite_ids.cpp, the table in suite_table.cpp,
// the trace comparison in suite_traces.cpp, the output directory's files in suite_outputs.cpp.
#include "footfall/scenarios/suite.hpp"

#include "footfall/scenarios/fmu_signals.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "footfall/scenarios/interrupt.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/junit.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/progress.hpp"
#include "parallel.hpp"
#include "suite_internal.hpp"

namespace footfall::scenarios {

namespace fc = footfall::control;
namespace fsys = std::filesystem;
using suite_detail::output_stem;

std::string_view run_state_name(RunState state) {
  switch (state) {
    case RunState::kNotStarted: return "not_started";
    case RunState::kRunning: return "running";
    case RunState::kDone: return "done";
    case RunState::kFailed: return "failed";
    case RunState::kInterrupted: return "interrupted";
  }
  return "unknown";
}

bool RunReport::passed() const {
  if (state != RunState::kDone || !error.empty()) return false;
  for (const Check& c : checks)
    if (!c.passed) return false;
  return true;
}

std::vector<std::string> list_scenario_files(const std::string& dir) {
  std::error_code ec;
  if (!fsys::is_directory(dir, ec))
    throw std::runtime_error("'" + dir + "' is not a directory of scenario files");
  std::vector<std::string> files;
  // Every *.yaml / *.yml entry but a directory is listed, also a dangling link, a link loop or
  // a FIFO: load_scenario_file then reports each bad one by name and nothing is run.
  fsys::directory_iterator it(dir, ec), end;
  if (ec) throw std::runtime_error("cannot list '" + dir + "': " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw std::runtime_error("cannot list '" + dir + "': " + ec.message());
    const std::string ext = it->path().extension().string();
    std::error_code sec;
    if (ext != ".yaml" && ext != ".yml") continue;
    if (fsys::is_directory(it->path(), sec)) continue;
    files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<ScenarioFile> load_scenario_files(const std::vector<std::string>& files,
                                              std::vector<std::string>& errors,
                                              const ScenarioOverrides& overrides) {
  std::vector<ScenarioFile> out;
  for (const std::string& f : files) {
    try {
      out.push_back(load_scenario_file(f, overrides));
    } catch (const std::exception& e) {
      errors.emplace_back(e.what());
    }
  }
  // Two files may not share a name: their outputs would collide.
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (out[i].name == out[j].name)
        errors.push_back(out[i].path + ": name '" + out[i].name + "' is also used by " +
                         out[j].path);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Running

namespace {

struct Job {
  const ScenarioFile* file = nullptr;
  fc::ControlMode mode = fc::ControlMode::kTimed;
  int slot = -1;          // index into report.runs; -1: the determinism rerun
  bool keep_trace = false;
};

// --fmu-inputs: every run must be one the FMU can compute, and the folder must be usable.
void check_fmu_signals(const std::vector<ScenarioFile>& scenarios, const SuiteOptions& opt,
                       std::vector<std::string>& errors) {
  for (const ScenarioFile& sf : scenarios) {
    const std::string why = fmu_signals_unsupported(sf.config);
    if (!why.empty())
      errors.push_back("--fmu-inputs: " + sf.path + ": scenario '" + sf.name + "': " + why);
  }
  std::error_code ec;
  fsys::create_directories(opt.fmu_inputs_dir, ec);
  if (ec || !fsys::is_directory(opt.fmu_inputs_dir, ec))
    errors.push_back("--fmu-inputs: cannot create the directory '" + opt.fmu_inputs_dir +
                     "': " + (ec ? ec.message() : std::string("not a directory")));
}

// What one simulation of a job gave, before it is published into the report.
struct JobOutcome {
  SimulationResult result;
  std::string error;  // what it threw or why it stopped ("" = it completed)
  bool threw = false;
  RunState state = RunState::kNotStarted;
};

// One call of run_scenarios: its inputs, the report it builds and what its steps share. The
// steps run in the order of run(); from run_pool on, the worker threads publish their runs
// into `rep_` under `mu_`, which the index writer and the progress lines also hold.
class SuiteRun {
 public:
  SuiteRun(const std::vector<std::string>& files, const SuiteOptions& opt)
      : files_(files),
        opt_(opt),
        out_(opt.out ? *opt.out : std::cout),
        err_(opt.err ? *opt.err : std::cerr) {}
  SuiteReport run();

 private:
  SuiteReport finish(int code);
  int stop_requested() const {
    return opt_.stop != nullptr ? opt_.stop->load(std::memory_order_relaxed) : 0;
  }
  double elapsed_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  }
  // Steps before anything runs; false: a usage error, already reported on `err_`.
  bool load_and_validate();
  void plan_jobs();
  bool pick_determinism_run();
  bool check_output_paths();
  bool prepare_out_dir();
  std::vector<std::string> output_targets() const;
  void resume_or_clear();
  void write_index(std::string_view state);
  // The worker pool.
  void run_pool();
  void plan_pool();
  void run_job(size_t k, int slot);  // order_[k] on worker `slot`
  JobOutcome simulate(const SimulationConfig& cfg, int slot);
  void publish_run(const Job& job, const SimulationConfig& cfg, JobOutcome& outcome,
                   std::string& out_error, std::vector<std::string>& written);
  void write_run_outputs(RunReport& r, bool threw, std::string& out_error,
                         std::vector<std::string>& written) const;
  void print_run_end(const Job& job, const std::string& error, RunState state);
  std::string samples_text();
  void draw_progress();
  // Steps after the pool.
  void note_stop_signal();
  void check_determinism();
  void write_final_outputs();

  const std::vector<std::string>& files_;
  const SuiteOptions& opt_;
  std::ostream& out_;
  std::ostream& err_;
  const std::chrono::steady_clock::time_point wall0_ = std::chrono::steady_clock::now();
  SuiteReport rep_;
  std::vector<ScenarioFile> scenarios_;  // not resized once jobs_ point into it
  std::vector<Job> jobs_;
  int pick_ = -1;  // the run the determinism check repeats (index into rep_.runs)
  std::mutex mu_;
  std::string summary_path_;
  // The pool: the jobs to run (longest first), how many ended.
  std::vector<size_t> order_;
  size_t done_ = 0;
  bool tty_ = false;
  int threads_ = 1;
  SimulationResult rerun_;
  std::string rerun_error_;
  RunState rerun_state_ = RunState::kNotStarted;
  // Samples: of all runs to do, of the finished ones, and live per worker (progress only).
  long long samples_total_ = 0;
  std::atomic<long long> samples_finished_{0};
  std::vector<std::atomic<long long>> samples_live_;
};

SuiteReport SuiteRun::finish(int code) {
  rep_.exit_code = code;
  rep_.wall_s = elapsed_s();
  return rep_;
}

SuiteReport SuiteRun::run() {
  // 1. Validate everything before anything runs.
  if (!load_and_validate()) return finish(kExitBadInput);
  // 2. Jobs: scenario x mode, and the determinism rerun.
  plan_jobs();
  if (!pick_determinism_run() || !check_output_paths()) return finish(kExitBadInput);
  // 3. The output directory, resuming.
  if (!prepare_out_dir()) return finish(kExitBadInput);
  write_index("running");
  // 4. Run on a pool.
  run_pool();
  note_stop_signal();
  // 5. Determinism.
  check_determinism();
  bool all_passed = rep_.determinism_ok && rep_.output_error.empty();
  for (const RunReport& r : rep_.runs) all_passed = all_passed && r.passed();
  finish(rep_.stop_signal != 0 ? exit_code_for_signal(rep_.stop_signal)
         : all_passed          ? kExitPass
                               : kExitFail);
  // 6. The index in its final state (whole or not at all) and the table.
  write_final_outputs();
  print_summary(rep_, out_);
  out_.flush();
  return std::move(rep_);
}

bool SuiteRun::load_and_validate() {
  if (files_.empty()) {
    rep_.file_errors.emplace_back("no scenario files given");
    err_ << "footfall: error: no scenario files\n";
    return false;
  }
  scenarios_ = load_scenario_files(files_, rep_.file_errors, opt_.overrides);
  for (const std::string& name : opt_.only)
    if (std::none_of(scenarios_.begin(), scenarios_.end(),
                     [&](const ScenarioFile& s) { return s.name == name; }))
      rep_.file_errors.push_back("--only: no scenario named '" + name + "'");
  if (!opt_.fmu_inputs_dir.empty()) check_fmu_signals(scenarios_, opt_, rep_.file_errors);
  if (!rep_.file_errors.empty()) {
    for (const auto& e : rep_.file_errors) err_ << "footfall: error: " << e << "\n";
    err_ << "footfall: " << rep_.file_errors.size()
         << " problem(s) in the scenario files; nothing was run\n";
    return false;
  }
  return true;
}

void SuiteRun::plan_jobs() {
  for (const ScenarioFile& sf : scenarios_) {
    if (!opt_.only.empty() &&
        std::find(opt_.only.begin(), opt_.only.end(), sf.name) == opt_.only.end())
      continue;
    for (const fc::ControlMode mode : sf.modes) {
      RunReport r;
      r.scenario = sf.name;
      r.file = sf.path;
      r.mode = mode;
      r.run_name = sf.name + "/" + std::string(mode_key(mode));
      r.duration = sf.config.duration;
      r.key = run_resume_key(sf, mode);
      jobs_.push_back({&sf, mode, static_cast<int>(rep_.runs.size()), false});
      rep_.runs.push_back(std::move(r));
    }
  }
}

// The run to repeat (the shortest, or the one named) gets a second job, slot -1.
bool SuiteRun::pick_determinism_run() {
  if (!opt_.determinism_check || jobs_.empty()) return true;
  if (opt_.determinism_run.empty()) {
    pick_ = 0;
    for (size_t i = 1; i < jobs_.size(); ++i)
      if (rep_.runs[i].duration < rep_.runs[pick_].duration) pick_ = static_cast<int>(i);
  } else {
    for (size_t i = 0; i < jobs_.size() && pick_ < 0; ++i)
      if (rep_.runs[i].run_name == opt_.determinism_run ||
          rep_.runs[i].scenario == opt_.determinism_run)
        pick_ = static_cast<int>(i);
    if (pick_ < 0) {
      rep_.file_errors.push_back("determinism check: no run named '" + opt_.determinism_run + "'");
      err_ << "footfall: error: " << rep_.file_errors.back() << "\n";
      return false;
    }
  }
  jobs_[pick_].keep_trace = true;
  Job again = jobs_[pick_];
  again.slot = -1;
  jobs_.push_back(again);
  rep_.determinism_checked = true;
  rep_.determinism_run = rep_.runs[pick_].run_name;
  return true;
}

// Every output path of the run is a new file or a regular file (output.hpp); a FIFO, device,
// link or directory under an output's name is refused before anything runs or is removed.
bool SuiteRun::check_output_paths() {
  if (opt_.out_dir.empty()) return true;
  std::vector<std::string> names = {"summary.json"};
  for (const RunReport& r : rep_.runs)
    for (const char* ext : {".json", ".csv"}) names.push_back(output_stem(r) + ext);
  for (const std::string& n : names) {
    const std::string path = (fsys::path(opt_.out_dir) / n).string();
    const std::string why = output_path_problem(path);
    if (why.empty()) continue;
    std::string e = "--out: refusing to write '";
    e += path;
    e += "': it is ";
    e += why;
    e += " (footfall writes only new files or replaces regular files)";
    rep_.file_errors.push_back(std::move(e));
  }
  if (!rep_.file_errors.empty()) {
    for (const auto& e : rep_.file_errors) err_ << "footfall: error: " << e << "\n";
    return false;
  }
  return true;
}

// The output directory: created, cleaned of stale temporaries; --fresh removes every earlier
// output; otherwise complete results with the same key are resumed and every other run's
// earlier outputs are removed before it runs.
bool SuiteRun::prepare_out_dir() {
  if (opt_.out_dir.empty()) return true;
  std::error_code ec;
  fsys::create_directories(opt_.out_dir, ec);
  if (ec || !fsys::is_directory(opt_.out_dir, ec)) {
    err_ << "footfall: error: cannot create output directory '" << opt_.out_dir
         << "': " << (ec ? ec.message() : std::string("not a directory")) << "\n";
    return false;
  }
  summary_path_ = (fsys::path(opt_.out_dir) / "summary.json").string();
  const std::vector<std::string> targets = output_targets();
  suite_detail::remove_stale_temps(opt_.out_dir, targets);
  if (opt_.fresh) {
    for (const std::string& t : targets)
      suite_detail::remove_file((fsys::path(opt_.out_dir) / t).string());
  }
  resume_or_clear();
  return true;
}

// The file names this suite's outputs may have in the output directory: summary.json, and
// the JSON and trace of every run of this suite and of the earlier summary.json.
std::vector<std::string> SuiteRun::output_targets() const {
  std::vector<std::string> targets = {"summary.json"};
  std::vector<std::string> old_stems;
  {
    bool ok = false;
    const std::string old = read_file_bytes(summary_path_, &ok);
    if (ok) {
      try {
        for (const Json& r : Json::parse(old).at("runs").items())
          old_stems.push_back(r.at("scenario").as_string() + "." + r.at("mode").as_string());
      } catch (const std::exception&) {
        // Not a summary we can read: leave the files it may list alone.
      }
    }
  }
  for (const RunReport& r : rep_.runs) old_stems.push_back(output_stem(r));
  for (const std::string& stem : old_stems) {
    targets.push_back(stem + ".json");
    targets.push_back(stem + ".csv");
  }
  return targets;
}

void SuiteRun::resume_or_clear() {
  for (int i = 0; i < static_cast<int>(rep_.runs.size()); ++i) {
    RunReport& r = rep_.runs[i];
    const std::string stem = (fsys::path(opt_.out_dir) / output_stem(r)).string();
    std::string why;
    if (!opt_.fresh && opt_.fmu_inputs_dir.empty() && i != pick_ &&
        suite_detail::try_resume(r, stem, opt_.write_traces, why)) {
      r.state = RunState::kDone;
      r.resumed = true;
      for (const Job& j : jobs_)
        if (j.slot == i) r.checks = check_expectations(j.file->expectations_for(r.mode), r.result);
    } else {
      suite_detail::remove_file(stem + ".json");  // stale results of this run never outlive it
      suite_detail::remove_file(stem + ".csv");
    }
  }
}

// The caller holds `mu_` (or is alone).
void SuiteRun::write_index(std::string_view state) {
  if (summary_path_.empty()) return;
  try {
    suite_detail::write_text(summary_path_, suite_detail::summary_json(rep_, files_, state));
  } catch (const std::exception& e) {
    if (rep_.output_error.empty()) rep_.output_error = e.what();
  }
}

void SuiteRun::run_pool() {
  plan_pool();
  {
    // Between run ends, the bar's sample count is redrawn (terminal: every 0.25 s after 1 s;
    // otherwise every 5 s). It only reads counters: no result depends on it.
    std::optional<detail::Ticker> ticker;
    if (opt_.progress) {
      const ProgressTiming timing = progress_timing(tty_);  // progress.hpp
      ticker.emplace(timing.first, timing.period, [this] { draw_progress(); });
    }
    detail::parallel_for(order_.size(), threads_, [this](size_t k, int slot) { run_job(k, slot); });
  }
  if (opt_.progress && tty_) err_ << "\n";
}

// Longest jobs first for a balanced finish; resumed runs are not run.
void SuiteRun::plan_pool() {
  for (size_t i = 0; i < jobs_.size(); ++i)
    if (jobs_[i].slot < 0 || !rep_.runs[jobs_[i].slot].resumed) order_.push_back(i);
  std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) {
    return jobs_[a].file->config.duration > jobs_[b].file->config.duration;
  });
  tty_ = ::isatty(STDERR_FILENO) && opt_.err == nullptr;
  threads_ = opt_.jobs > 0 ? opt_.jobs : static_cast<int>(std::thread::hardware_concurrency());
  threads_ = std::clamp<int>(threads_, 1, static_cast<int>(std::max<size_t>(1, order_.size())));
  if (opt_.progress) {
    err_ << "footfall: " << order_.size() << " runs on " << threads_ << " thread(s)";
    if (order_.size() < jobs_.size()) err_ << " (" << jobs_.size() - order_.size() << " resumed)";
    err_ << (tty_ ? "" : "\n");
    err_.flush();
  }
  for (const size_t i : order_)
    samples_total_ += run_sample_count(jobs_[i].file->config.duration, jobs_[i].file->config.dt);
  samples_live_ = std::vector<std::atomic<long long>>(static_cast<size_t>(threads_));
}

void SuiteRun::run_job(size_t k, int slot) {
  if (stop_requested() != 0) return;  // start nothing new
  const Job& job = jobs_[order_[k]];
  SimulationConfig cfg = job.file->config_for(job.mode);
  cfg.record_trace = job.keep_trace || job.slot < 0 || opt_.write_traces;
  cfg.record_estimator_inputs = !opt_.fmu_inputs_dir.empty() && job.slot >= 0;
  if (job.slot >= 0) {
    std::lock_guard<std::mutex> lock(mu_);
    rep_.runs[job.slot].state = RunState::kRunning;
  }
  JobOutcome outcome = simulate(cfg, slot);
  std::string out_error;
  std::vector<std::string> written;
  if (job.slot >= 0) {
    publish_run(job, cfg, outcome, out_error, written);
  } else {
    rerun_ = std::move(outcome.result);
    rerun_error_ = outcome.error;
    rerun_state_ = outcome.state;
  }
  samples_finished_ += samples_live_[static_cast<size_t>(slot)].exchange(0) + 1;
  std::lock_guard<std::mutex> lock(mu_);
  for (auto& w : written) rep_.written.push_back(std::move(w));
  if (!out_error.empty() && rep_.output_error.empty()) rep_.output_error = out_error;
  ++done_;
  write_index("running");
  if (opt_.progress) print_run_end(job, outcome.error, outcome.state);
}

JobOutcome SuiteRun::simulate(const SimulationConfig& cfg, int slot) {
  JobOutcome o;
  try {
    o.result = run_simulation(cfg, opt_.stop, &samples_live_[static_cast<size_t>(slot)]);
  } catch (const std::exception& e) {
    o.error = e.what();
    o.threw = true;
    o.result = SimulationResult{};
    o.result.outcome = RunOutcome::kError;
    o.result.stop_reason = o.error;
  }
  o.state = o.threw                                        ? RunState::kFailed
            : o.result.complete                            ? RunState::kDone
            : o.result.outcome == RunOutcome::kInterrupted ? RunState::kInterrupted
                                                           : RunState::kFailed;
  if (!o.threw && !o.result.complete) o.error = o.result.stop_reason;
  return o;
}

// The run's report is built here, published under the lock when complete (the index writer
// of another thread reads the runs).
void SuiteRun::publish_run(const Job& job, const SimulationConfig& cfg, JobOutcome& outcome,
                           std::string& out_error, std::vector<std::string>& written) {
  RunReport r;
  {
    std::lock_guard<std::mutex> lock(mu_);
    r = rep_.runs[job.slot];  // its result is still empty: a cheap copy
  }
  r.result = std::move(outcome.result);
  r.error = outcome.error;
  r.state = outcome.state;
  if (r.state == RunState::kDone)
    r.checks = check_expectations(job.file->expectations_for(job.mode), r.result);
  if (cfg.record_estimator_inputs && !outcome.threw) {
    try {
      for (auto& w : write_fmu_signals(cfg, r.result, opt_.fmu_inputs_dir, output_stem(r)))
        written.push_back(std::move(w));
    } catch (const std::exception& e) {
      out_error = e.what();
    }
    r.result.estimator_inputs = {};
    r.result.true_contact = {};
  }
  if (!opt_.out_dir.empty()) write_run_outputs(r, outcome.threw, out_error, written);
  if (!job.keep_trace) {
    r.result.trace.clear();
    r.result.trace.shrink_to_fit();
  }
  std::lock_guard<std::mutex> lock(mu_);
  rep_.runs[job.slot] = std::move(r);
}

// Each file is whole or absent (AtomicFile). The trace first, so that the JSON (which
// resuming trusts) can say whether its trace could be written.
void SuiteRun::write_run_outputs(RunReport& r, bool threw, std::string& out_error,
                                 std::vector<std::string>& written) const {
  const std::string stem = (fsys::path(opt_.out_dir) / output_stem(r)).string();
  if (opt_.write_traces && !threw) {
    try {
      write_trace_csv(r.result, stem + ".csv", r.key);
      written.push_back(stem + ".csv");
    } catch (const std::exception& e) {
      out_error = e.what();
    }
  }
  r.output_error = out_error;
  try {
    suite_detail::write_text(stem + ".json", run_json(r));
    written.push_back(stem + ".json");
  } catch (const std::exception& e) {
    if (out_error.empty()) out_error = e.what();
  }
  r.output_error = out_error;
}

// The progress line of a run that ended; the caller holds `mu_`.
void SuiteRun::print_run_end(const Job& job, const std::string& error, RunState state) {
  const std::string name = job.slot >= 0 ? rep_.runs[job.slot].run_name : "determinism rerun";
  const bool ok = job.slot >= 0 ? rep_.runs[job.slot].passed() : error.empty();
  const double el = elapsed_s();
  constexpr int kBar = 24;
  const int filled = static_cast<int>(kBar * done_ / std::max<size_t>(1, order_.size()));
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s[%s%s] %zu/%zu %5.1f s  %-28s %s", tty_ ? "\r" : "",
                std::string(filled, '#').c_str(), std::string(kBar - filled, '.').c_str(), done_,
                order_.size(), el, name.c_str(),
                state == RunState::kInterrupted ? "interrupted"
                : ok                            ? "ok"
                                                : "FAIL");
  err_ << buf << samples_text() << (tty_ ? "\033[K" : "\n");
  err_.flush();
}

std::string SuiteRun::samples_text() {
  long long s_done = samples_finished_.load();
  for (auto& a : samples_live_) s_done += a.load(std::memory_order_relaxed);
  const double el = elapsed_s();
  char buf[128];
  std::snprintf(buf, sizeof buf, "  %lld/%lld samples", s_done, samples_total_);
  std::string t = buf;
  if (s_done > 0 && el > 0) {
    std::snprintf(buf, sizeof buf, ", ~%.0f s left",
                  el * static_cast<double>(samples_total_ - s_done) / static_cast<double>(s_done));
    t += buf;
  }
  return t;
}

// The progress ticker's tick (run_pool): redraws the bar.
void SuiteRun::draw_progress() {
  std::lock_guard<std::mutex> lock(mu_);
  constexpr int kBar = 24;
  const int filled = static_cast<int>(kBar * done_ / std::max<size_t>(1, order_.size()));
  const double el = elapsed_s();
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s[%s%s] %zu/%zu %5.1f s ", tty_ ? "\r" : "",
                std::string(filled, '#').c_str(), std::string(kBar - filled, '.').c_str(), done_,
                order_.size(), el);
  err_ << buf << samples_text() << (tty_ ? "\033[K" : "\n");
  err_.flush();
}

// Interrupted only if the signal cost something (a run stopped or never started); one that
// arrives after the last run finished changes nothing.
void SuiteRun::note_stop_signal() {
  const int sig = stop_requested();
  if (sig == 0) return;
  const bool lost = std::any_of(rep_.runs.begin(), rep_.runs.end(), [](const RunReport& r) {
    return r.state != RunState::kDone && r.state != RunState::kFailed;
  });
  const bool rerun_lost = rep_.determinism_checked && rerun_state_ != RunState::kDone &&
                          rerun_state_ != RunState::kFailed;
  if (lost || rerun_lost) rep_.stop_signal = sig;
}

// The determinism check (not when interrupted: a run is missing).
void SuiteRun::check_determinism() {
  if (!rep_.determinism_checked) return;
  RunReport& first = rep_.runs[pick_];
  std::string where;
  if (rep_.stop_signal != 0) {
    rep_.determinism_ok = false;
    rep_.determinism_detail = "not checked: the suite was interrupted";
  } else if (!first.error.empty() || !rerun_error_.empty()) {
    rep_.determinism_ok = false;
    rep_.determinism_detail = "a run failed: " + (first.error.empty() ? rerun_error_ : first.error);
  } else if (traces_identical(first.result, rerun_, &where)) {
    rep_.determinism_detail = "bit-identical (" + std::to_string(rerun_.trace.size()) + " samples)";
  } else {
    rep_.determinism_ok = false;
    rep_.determinism_detail = where;
  }
  first.result.trace.clear();
  first.result.trace.shrink_to_fit();
}

// The index in its final state and the JUnit report; a failed write fails the suite (unless
// it was interrupted: its exit code stays 128 + signal).
void SuiteRun::write_final_outputs() {
  if (!summary_path_.empty()) {
    const std::string before = rep_.output_error;
    write_index(rep_.stop_signal != 0 ? "interrupted" : "complete");
    if (rep_.output_error == before) {
      rep_.written.push_back(summary_path_);
    } else if (rep_.stop_signal == 0) {
      rep_.exit_code = kExitFail;
    }
  }
  if (!opt_.junit_path.empty()) {
    try {
      suite_detail::write_text(opt_.junit_path, junit_xml(rep_, "footfall suite"));
      rep_.written.push_back(opt_.junit_path);
    } catch (const std::exception& e) {
      if (rep_.output_error.empty()) rep_.output_error = e.what();
      if (rep_.stop_signal == 0) rep_.exit_code = kExitFail;
    }
  }
  if (!rep_.output_error.empty()) err_ << "footfall: error: " << rep_.output_error << "\n";
}

}  // namespace

SuiteReport run_scenarios(const std::vector<std::string>& files, const SuiteOptions& opt) {
  return SuiteRun(files, opt).run();
}

SuiteReport run_suite(const std::string& dir, const SuiteOptions& options) {
  std::vector<std::string> files;
  try {
    files = list_scenario_files(dir);
  } catch (const std::exception& e) {
    SuiteReport rep;
    rep.file_errors.emplace_back(e.what());
    (options.err ? *options.err : std::cerr) << "footfall: error: " << e.what() << "\n";
    rep.exit_code = kExitBadInput;
    return rep;
  }
  if (files.empty()) {
    SuiteReport rep;
    rep.file_errors.push_back("no *.yaml files in '" + dir + "'");
    (options.err ? *options.err : std::cerr) << "footfall: error: " << rep.file_errors.back() << "\n";
    rep.exit_code = kExitBadInput;
    return rep;
  }
  return run_scenarios(files, options);
}

}  // namespace footfall::scenarios
