// Helpers shared by the scenarios tests that work on files and spawn the built `footfall`
// command line (FOOTFALL_CLI, set by tests/scenarios/CMakeLists.txt).
#pragma once

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "footfall/scenarios/simulation.hpp"

extern char** environ;

namespace footfall::scenarios::test {

namespace fsys = std::filesystem;

// A new, empty directory of this process under the system's temporary directory.
inline fsys::path fresh_dir(const std::string& tag) {
  fsys::path p =
      fsys::temp_directory_path() / ("footfall_" + tag + "_" + std::to_string(::getpid()));
  fsys::remove_all(p);
  fsys::create_directories(p);
  return p;
}

// The whole file ("" when it cannot be read).
inline std::string slurp(const fsys::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A run's CSV trace as write_trace_csv writes it (through a file in a fresh directory).
inline std::string trace_text(const SimulationResult& r, const std::string& tag) {
  const fsys::path dir = fresh_dir("trace_" + tag);
  write_trace_csv(r, (dir / "trace.csv").string());
  std::string text = slurp(dir / "trace.csv");
  fsys::remove_all(dir);
  return text;
}

// A short trot at 0.5 m/s on the embedded Cheetah 3 (gait from 0.1 s, metrics after 0.2 s),
// recording the estimator's inputs: the run the loop-equivalence tests compare.
inline SimulationConfig short_trot(double duration) {
  SimulationConfig cfg;
  cfg.duration = duration;
  cfg.settle = 0.2;
  cfg.controller.gait.t0_s = 0.1;
  cfg.command.v_forward = 0.5;
  cfg.record_estimator_inputs = true;
  return cfg;
}

// The trace's rows: its text without the trailer line (it names the build and the backends).
inline std::string trace_rows(const std::string& trace) {
  std::istringstream in(trace);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("# footfall-trace:", 0) != 0) out += line + "\n";
  return out;
}

// A CSV trace parsed: its header's column names and its rows as numbers ('#' lines skipped).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  // The index of the column `name` (a test failure and 0 when there is none).
  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

inline Csv parse_csv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (csv.header.empty()) {
      csv.header = cells;
      continue;
    }
    std::vector<double> row;
    row.reserve(cells.size());
    for (const std::string& c : cells) row.push_back(std::strtod(c.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

#ifdef FOOTFALL_CLI
struct CliRun {
  int exit_code = -1;  // 1000 + N: killed by signal N; -1: could not start
  std::string out, err;
};

// Runs `footfall args...` with stdout/stderr into files in `log_dir`; kills it after
// `timeout_s` (then exit_code = 1000 + SIGKILL).
inline CliRun run_cli(const std::vector<std::string>& args, const fsys::path& log_dir,
                      double timeout_s = 60) {
  std::vector<std::string> argv_s = {FOOTFALL_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const fsys::path out = log_dir / "cli_out.txt", err = log_dir / "cli_err.txt";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  CliRun r;
  if (rc != 0) return r;
  const auto t0 = std::chrono::steady_clock::now();
  int st = 0;
  for (;;) {
    const pid_t w = ::waitpid(pid, &st, WNOHANG);
    if (w == pid) break;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &st, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  r.exit_code = WIFEXITED(st) ? WEXITSTATUS(st) : 1000 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
  r.out = slurp(out);
  r.err = slurp(err);
  fsys::remove(out);
  fsys::remove(err);
  return r;
}
#endif

}  // namespace footfall::scenarios::test
