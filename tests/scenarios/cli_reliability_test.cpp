// The command line refuses bad input before it runs anything (README "Reliability"):
//   - an output path that is not a new file or a regular file (device, FIFO, symlink,
//     directory) is refused with the path and what it is, exit 2, and left unchanged;
//   - every option value goes through the scenario parser's checks (or its own explicit
//     check) and a bad one exits 2 naming the option;
//   - scenario names, odd input files (FIFO, link loops, dangling links, a second YAML
//     document, an FMU of the wrong version or not a zip) are refused up front;
//   - usage errors exit 2 (CLI11's own codes would be 104-109);
//   - progress goes to stderr only and changes no output byte.
// Each case spawns the built CLI (FOOTFALL_CLI) in a private temporary directory; the
// outside fact checked is the file system's own view (lstat type, device number, contents)
// before and after, and the process's exit status.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "footfall/scenarios/cli_options.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/progress.hpp"
#include "test_util.hpp"

namespace footfall::scenarios {
namespace {

using test::CliRun;
using test::fresh_dir;
using test::run_cli;
using test::slurp;
namespace fsys = std::filesystem;

// What a path is, as lstat sees it (type, device number, size, contents of a regular file).
struct Snapshot {
  bool exists = false;
  mode_t type = 0;
  dev_t rdev = 0;
  std::string link_target, contents;
  bool operator==(const Snapshot&) const = default;
};
Snapshot snapshot(const fsys::path& p) {
  Snapshot s;
  struct stat st;
  if (::lstat(p.c_str(), &st) != 0) return s;
  s.exists = true;
  s.type = st.st_mode & S_IFMT;
  s.rdev = st.st_rdev;
  if (S_ISLNK(st.st_mode)) s.link_target = fsys::read_symlink(p).string();
  if (S_ISREG(st.st_mode)) s.contents = slurp(p);
  return s;
}

std::vector<std::string> entries(const fsys::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fsys::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

// The special files of the output-path tests, each in `dir`. A device node only as root (a
// private /dev/null-like node: major 1, minor 3, in our own temporary directory).
struct SpecialFiles {
  std::vector<std::pair<fsys::path, std::string>> paths;  // path, what the message calls it
  explicit SpecialFiles(const fsys::path& dir) {
    const fsys::path fifo = dir / "fifo.csv";
    EXPECT_EQ(::mkfifo(fifo.c_str(), 0644), 0) << std::strerror(errno);
    paths.emplace_back(fifo, "a FIFO (named pipe)");
    std::ofstream(dir / "target.csv") << "precious\n";
    const fsys::path link = dir / "link.csv";
    fsys::create_symlink(dir / "target.csv", link);
    paths.emplace_back(link, "a symbolic link");
    fsys::create_directory(dir / "subdir.csv");
    paths.emplace_back(dir / "subdir.csv", "a directory");
    const fsys::path dev = dir / "dev.csv";
    if (::mknod(dev.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0)
      paths.emplace_back(dev, "a character device");
    else
      std::fprintf(stderr, "note: mknod: %s (not root): the device case is skipped\n",
                   std::strerror(errno));
  }
};

// Issue item 1: stand / trot / compare-observers --out PATH for every kind of special file.
TEST(CliReliability, OutputPathsThatAreNotRegularFilesAreRefusedAndUnchanged) {
  const fsys::path dir = fresh_dir("cli_outpaths"), log = fresh_dir("cli_outpaths_log");
  const SpecialFiles special(dir);
  const std::vector<std::vector<std::string>> commands = {
      {"stand", "--duration", "0.01"}, {"trot", "--duration", "2"}, {"compare-observers"}};
  for (const auto& [path, kind] : special.paths) {
    for (const auto& cmd : commands) {
      const Snapshot before = snapshot(path);
      const Snapshot target_before = snapshot(dir / "target.csv");
      const auto names_before = entries(dir);
      std::vector<std::string> args = cmd;
      args.insert(args.end(), {"--out", path.string()});
      const CliRun r = run_cli(args, log, 20);
      EXPECT_EQ(r.exit_code, 2) << cmd[0] << " " << path << "\n" << r.err;
      EXPECT_TRUE(contains(r.err, "--out: refusing to write '" + path.string() + "': it is " + kind))
          << r.err;
      EXPECT_TRUE(r.out.empty()) << "ran anyway: " << r.out;
      EXPECT_EQ(snapshot(path), before) << path;
      EXPECT_EQ(snapshot(dir / "target.csv"), target_before);
      EXPECT_EQ(entries(dir), names_before) << "a file was created";
    }
  }
}

// Issue item 1, the last line of defence: AtomicFile itself refuses, at construction and again
// just before the rename (a FIFO that appeared while the output was written).
TEST(CliReliability, AtomicFileRefusesNonRegularTargets) {
  const fsys::path dir = fresh_dir("cli_atomic");
  const fsys::path fifo = dir / "f";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  try {
    AtomicFile f(fifo.string());
    ADD_FAILURE() << "AtomicFile accepted a FIFO";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "it is a FIFO (named pipe)")) << e.what();
  }
  const fsys::path late = dir / "late";
  {
    AtomicFile f(late.string());
    f.stream() << "data\n";
    ASSERT_EQ(::mkfifo(late.c_str(), 0644), 0);  // appears before commit
    try {
      f.commit();
      ADD_FAILURE() << "commit renamed over a FIFO";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(contains(e.what(), "cannot write '" + late.string() + "': it is a FIFO")) << e.what();
    }
  }
  EXPECT_TRUE(fsys::is_fifo(late));
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"f", "late"})) << "temporary left behind";
}

// Issue item 1 for `run --out DIR`: a special file under an output's name inside the
// directory is refused before the run (and not removed by the resume clean-up).
TEST(CliReliability, RunOutputDirEntriesThatAreNotRegularFilesAreRefused) {
  const fsys::path dir = fresh_dir("cli_outdir"), out = dir / "out";
  std::ofstream(dir / "q.yaml") << "name: q\nduration: 0.5\nsettle: 0.1\n";
  fsys::create_directories(out);
  ASSERT_EQ(::mkfifo((out / "q.timed.json").c_str(), 0644), 0);
  fsys::create_symlink(dir / "q.yaml", out / "summary.json");
  const auto names_before = entries(out);
  const CliRun r = run_cli({"run", (dir / "q.yaml").string(), "--out", out.string(), "--no-progress"}, dir, 60);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "refusing to write '" + (out / "q.timed.json").string() + "': it is a FIFO"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "refusing to write '" + (out / "summary.json").string() + "': it is a symbolic link"))
      << r.err;
  EXPECT_EQ(entries(out), names_before);
  EXPECT_TRUE(fsys::is_fifo(out / "q.timed.json"));
  EXPECT_TRUE(fsys::is_symlink(out / "summary.json"));
}

// Issue item 2: the table-driven test. Every option that sets a scenario key gets values out
// of any range, NaN, inf and the wrong type; each exits 2 naming the option and its key, the
// message being the scenario parser's own.
TEST(CliReliability, EveryTableOptionRefusesBadValuesNamingIt) {
  const fsys::path log = fresh_dir("cli_table");
  const std::vector<std::string> bad = {"1e300", "-1e300", "nan", ".nan", "inf", "-.inf", "abc", ""};
  int cases = 0;
  for (const CliOption& o : cli_option_table()) {
    if (o.flag) continue;  // takes no value
    for (const std::string& v : bad) {
      const CliRun r = run_cli({std::string(o.command), std::string(o.name), v}, log, 20);
      const std::string named = "footfall: error: " + std::string(o.name) + " (" + std::string(o.key) + "): ";
      EXPECT_EQ(r.exit_code, 2) << o.command << " " << o.name << " '" << v << "'\n" << r.err;
      EXPECT_TRUE(contains(r.err, named)) << o.command << " " << o.name << " '" << v << "': " << r.err;
      ++cases;
    }
  }
  EXPECT_GT(cases, 200);
}

// The same message as the scenario file's key (the parser's text after the location).
TEST(CliReliability, OptionMessageIsTheScenarioKeyMessage) {
  const fsys::path dir = fresh_dir("cli_same_msg");
  std::ofstream(dir / "v.yaml") << "command: {v_forward: 100}\n";
  std::string file_msg;
  try {
    load_scenario_file((dir / "v.yaml").string());
  } catch (const ScenarioError& e) {
    file_msg = e.message();
  }
  ASSERT_EQ(file_msg, "must be in [-3, 3] m/s, got 100");
  const CliRun r = run_cli({"trot", "--v", "100"}, dir, 20);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.err, "--v (command.v_forward): " + file_msg)) << r.err;
}

// Issue item 2: options without a scenario key get their own explicit checks.
TEST(CliReliability, ExplicitOptionsRefuseBadValues) {
  const fsys::path log = fresh_dir("cli_explicit");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"stand", "--kd", "nan"}, "--kd: must be a finite number in [0, 10000] N m s/rad, got 'nan'"},
      {{"stand", "--kd", "-1"}, "--kd: must be a finite number"},
      {{"trot", "--sensor-fault-rate", "inf"}, "--sensor-fault-rate: must be a finite number in [0, 1000]"},
      {{"trot", "--sensor-fault-max", "0"}, "--sensor-fault-max: must be an integer in [1, 1000000]"},
      {{"trot", "--sensor-fault-seed", "-1"}, "--sensor-fault-seed: must be an integer in [0, 9223372036854775807]"},
      {{"trot", "--nan-torque-at", "1e9"}, "--nan-torque-at: must be a finite number in [0, 10] s"},
      {{"trot", "--sensor-dropout", "1.5"}, "--sensor-dropout: expected TIME:SAMPLES"},
      {{"trot", "--sensor-dropout", "nan:3"}, "--sensor-dropout (nan:3) TIME: must be a finite number"},
      {{"trot", "--sensor-nan-burst", "1:1e9"}, "--sensor-nan-burst (1:1e9) SAMPLES: must be an integer"},
      {{"tune", "--evals", "0"}, "--evals: must be an integer in [1, 100000], got '0'"},
      {{"tune", "--max-duration", "nan"}, "--max-duration: must be a finite number in [0, 600] s"},
      {{"tune", "--wc", "-1"}, "--wc: must be a finite number"},
      {{"tune", "--wn", "inf"}, "--wn: must be a finite number"},
      {{"tune", "--jobs", "0"}, "--jobs: must be an integer in [1, 1024]"},
      {{"suite", "--jobs", "-1"}, "--jobs: must be an integer in [0, 1024]"},
      {{"plots", "x.csv", "--t-start", "nan"}, "--t-start: must be a finite number"},
      {{"stand", "--duration", "1e9"}, "--duration (duration): must be in (0, 600] s, got 1000000000"},
      {{"stand", "--duration", "inf"}, "--duration (duration): "},
      {{"trot", "--duration", "1e9"}, "--duration (duration): must be in (0, 600] s"},
      {{"trot", "--mode", "walk"}, "--mode (controller.mode): must be one of timed, event, got 'walk'"},
      {{"trot", "--estimator", "fmi4"}, "--estimator (estimator.backend): must be one of in_process, fmi2, fmi3"},
      {{"trot", "--period", "1e-300"}, "--period (gait.period): must be in [0.05, 10] s"},
      {{"stand", "--seed", "-1"}, "--seed (seed): must be in [0, 9223372036854775807], got -1"},
      // The comparison keeps the paper scenario's 1 s settle (scenarios/suite/paper_flat_trot.yaml).
      {{"compare-observers", "--duration", "1"},
       "--duration: must be more than the paper scenario's settle time 1 s (the metrics start there), got 1 s"},
      {{"compare-observers", "--short-duration", "0.5"},
       "--short-duration: must be more than the paper scenario's settle time 1 s"},
  };
  for (const Case& c : cases) {
    const CliRun r = run_cli(c.args, log, 20);
    EXPECT_EQ(r.exit_code, 2) << c.args[0] << " " << c.args[1] << "\n" << r.err;
    EXPECT_TRUE(contains(r.err, "footfall: error: " + c.message)) << c.args[1] << ": " << r.err;
  }
}

// Issue item 4: every usage error exits 2; --help exits 0.
TEST(CliReliability, UsageErrorsExitTwo) {
  const fsys::path log = fresh_dir("cli_usage");
  const CliRun none = run_cli({}, log);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_TRUE(contains(none.err, "Subcommands:")) << "footfall alone prints the help: " << none.err;
  EXPECT_TRUE(contains(none.err, "A subcommand is required")) << none.err;
  EXPECT_EQ(run_cli({"--help"}, log).exit_code, 0);
  EXPECT_EQ(run_cli({"trot", "--help"}, log).exit_code, 0);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"trot", "--bogus"}, {"trot", "--v"}, {"nosuchcommand"},
        {"run"}, {"plots", "x.csv", "--leg", "7"}, {"suite", "--jobs", "x"}}) {
    const CliRun r = run_cli(args, log);
    EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args.back() << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  std::ofstream(log / "not_a_trace.csv") << "hello\n1,2,3\n";
  std::ofstream(log / "other.csv") << "a,b\n1,2\n3,4\n";
  // Empty numbers (CLI11 would read them as 0, the "default" of -j and --shards) and a shard
  // count below 1, each named (the sweep file need not exist: options are checked first).
  struct Empty {
    std::vector<std::string> args;
    std::string message;
  };
  for (const Empty& c : std::vector<Empty>{
           {{"run", "x.yaml", "-j", ""}, "--jobs: empty value"},
           {{"suite", "--jobs", ""}, "--jobs: empty value"},
           {{"sweep", "x.yaml", "--out", "o", "-j", ""}, "--jobs: empty value"},
           {{"sweep", "x.yaml", "--out", "o", "--slurm", "--shards", "0"}, "--shards: Value 0 not in range 1 to 1000000"},
           {{"sweep", "x.yaml", "--out", "o", "--slurm", "--shards", "-2"}, "--shards: Value -2 not in range"},
           {{"sweep", "x.yaml", "--out", "o", "--slurm", "--array-max", ""}, "--array-max: empty value"},
           // A file that is not a footfall trace is bad input too.
           {{"plots", (log / "not_a_trace.csv").string(), "--out", (log / "png").string()},
            "not_a_trace.csv: row 1 has 3 cells, the header 1"},
           // Well formed, but not a trace: no trailer (refused whether gnuplot is there or not).
           {{"plots", (log / "other.csv").string(), "--out", (log / "png").string()},
            "other.csv: no '# footfall-trace:' trailer line"}}) {
    const CliRun r = run_cli(c.args, log);
    EXPECT_EQ(r.exit_code, 2) << c.args.back() << ": " << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << r.err;
  }
}

// Issue item 3: names with a NUL byte or 5000 characters are refused before the run, and no
// output is written.
TEST(CliReliability, BadScenarioNamesAreRefusedUpFront) {
  const fsys::path dir = fresh_dir("cli_names"), out = dir / "out";
  struct Case {
    std::string yaml, message;
  };
  const std::vector<Case> cases = {
      {"name: \"a\\0b\"\nduration: 0.5\nsettle: 0.1\n", "name: character 2 (byte 0x00) is not allowed"},
      {"name: " + std::string(5000, 'x') + "\nduration: 0.5\nsettle: 0.1\n",
       "name: must be at most 100 characters, got 5000"},
      {"name: a/b\n", "name: character 2 (byte 0x2f) is not allowed"},
      {"name: .hidden\n", "name: character 1 (byte 0x2e) is not allowed"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / "s.yaml") << c.yaml;
    const CliRun r = run_cli({"run", (dir / "s.yaml").string(), "--out", out.string()}, dir, 20);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << r.err;
    EXPECT_FALSE(fsys::exists(out)) << "output written";
  }
}

// Issue item 5: odd input files.
TEST(CliReliability, FifoScenarioFileIsRefusedNotRead) {
  const fsys::path dir = fresh_dir("cli_fifo_in");
  const fsys::path fifo = dir / "s.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const CliRun r = run_cli({"run", fifo.string()}, dir, 20);  // would block forever if opened
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "FILE: '" + fifo.string() + "' is a FIFO (named pipe), not a regular file"))
      << r.err;
  EXPECT_TRUE(fsys::is_fifo(fifo));
  // The library's own check (a suite directory entry takes this path).
  try {
    load_scenario_file(fifo.string());
    ADD_FAILURE() << "a FIFO was loaded";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(contains(e.what(), "not a regular file")) << e.what();
  }
}

TEST(CliReliability, SuiteReportsEveryBadEntryAndRunsNothing) {
  const fsys::path dir = fresh_dir("cli_suite_links"), out = fresh_dir("cli_suite_links_out");
  std::ofstream(dir / "good.yaml") << "duration: 0.5\nsettle: 0.1\n";
  fsys::create_symlink(dir / "loop_b.yaml", dir / "loop_a.yaml");
  fsys::create_symlink(dir / "loop_a.yaml", dir / "loop_b.yaml");
  fsys::create_symlink(dir / "missing.yaml", dir / "dangling.yaml");
  const CliRun r = run_cli({"suite", dir.string(), "--out", out.string(), "--no-progress"}, out.parent_path(), 20);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* name : {"loop_a.yaml", "loop_b.yaml"})
    EXPECT_TRUE(contains(r.err, (dir / name).string() + ": cannot access the file: Too many levels of symbolic links"))
        << name << ": " << r.err;
  EXPECT_TRUE(contains(r.err, (dir / "dangling.yaml").string() + ": a dangling symbolic link")) << r.err;
  EXPECT_TRUE(contains(r.err, "3 problem(s) in the scenario files; nothing was run")) << r.err;
  EXPECT_TRUE(entries(out).empty()) << "something was written";
}

TEST(CliReliability, ScenarioFileOddities) {
  const fsys::path dir = fresh_dir("cli_oddities");
  std::ofstream(dir / "not_a_zip.fmu") << "this is text\n";
  struct Case {
    std::string yaml, message;
  };
  const std::vector<Case> cases = {
      {"dt: 1e-9\n", "dt: must be in [1e-05, 0.01] s, got 1e-09"},
      {"duration: 1\n---\nduration: 2\n", "a scenario file holds one YAML document; found 2"},
      {"estimator: {backend: fmi2, fmu: not_a_zip.fmu}\n",
       "estimator.fmu: " + (dir / "not_a_zip.fmu").string() + ": not a zip archive"},
      {"estimator: {backend: fmi2, fmu: " + std::string(FOOTFALL_FMU3_PATH) + "}\n",
       "is an FMI 3 FMU, but backend fmi2 needs an FMI 2 FMU"},
      {"estimator: {backend: fmi3, fmu: " + std::string(FOOTFALL_FMU2_PATH) + "}\n",
       "is an FMI 2 FMU, but backend fmi3 needs an FMI 3 FMU"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / "s.yaml") << c.yaml;
    const CliRun r = run_cli({"run", (dir / "s.yaml").string(), "--out", (dir / "out").string()}, dir, 20);
    EXPECT_EQ(r.exit_code, 2) << c.yaml << r.err;
    EXPECT_TRUE(contains(r.err, c.message)) << c.yaml << r.err;
    EXPECT_FALSE(fsys::exists(dir / "out"));
  }
  // The right versions pass the check.
  std::ofstream(dir / "ok.yaml") << "estimator: {backend: fmi3, fmu: " << FOOTFALL_FMU3_PATH << "}\n";
  EXPECT_NO_THROW(load_scenario_file((dir / "ok.yaml").string()));
}

// Issue item 2: sample counts are 64-bit and bounded.
TEST(CliReliability, SampleCountsAreBounded) {
  EXPECT_EQ(run_sample_count(10.0, 1e-3), 10001);
  EXPECT_EQ(run_sample_count(600.0, 1e-5), 60'000'001);
  EXPECT_THROW(run_sample_count(1e9, 1e-3), std::invalid_argument);  // 10^12 samples
  EXPECT_THROW(run_sample_count(std::numeric_limits<double>::infinity(), 1e-3), std::invalid_argument);
  EXPECT_THROW(run_sample_count(1.0, 0.0), std::invalid_argument);
  SimulationConfig cfg;
  cfg.duration = 600;
  cfg.dt = 1e-5;  // 6e7 samples: allowed without a trace, refused with one (> 4 GiB)
  cfg.plant.sensors.dt = cfg.estimator.observer.dt = cfg.detection.dt = cfg.dt;
  cfg.record_trace = false;
  EXPECT_NO_THROW(cfg.validate());
  cfg.record_trace = true;
  try {
    cfg.validate();
    ADD_FAILURE() << "a " << 6e7 * sizeof(Sample) / 1e9 << " GB trace was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "would take more than 4 GiB")) << e.what();
  }
}

// Issue item 6: progress is on stderr only and changes no output byte; --no-progress and a
// non-terminal stderr (the default) print none.
TEST(CliReliability, ProgressChangesNoOutput) {
  const fsys::path dir = fresh_dir("cli_progress");
  const auto a = dir / "a.csv", c = dir / "c.csv";
  // 25 s: a tick line while it runs on a loaded machine; at least the final line otherwise.
  const CliRun with = run_cli({"stand", "--duration", "25", "--progress", "--out", a.string()}, dir, 300);
  const CliRun dflt = run_cli({"stand", "--duration", "25", "--out", c.string()}, dir, 300);
  const CliRun off = run_cli({"stand", "--duration", "2", "--progress", "--no-progress"}, dir, 300);
  ASSERT_EQ(with.exit_code, 0) << with.err;
  ASSERT_EQ(dflt.exit_code, 0) << dflt.err;
  ASSERT_EQ(off.exit_code, 0) << off.err;
  EXPECT_EQ(slurp(a), slurp(c));
  EXPECT_FALSE(slurp(a).empty());
  EXPECT_TRUE(contains(with.err, "stand: ")) << "no progress drawn: " << with.err;
  EXPECT_TRUE(contains(with.err, "/25001 samples, t = ")) << with.err;
  EXPECT_TRUE(dflt.err.empty()) << "stderr is a file, not a terminal: " << dflt.err;
  EXPECT_TRUE(off.err.empty()) << off.err;
  // The line: samples, simulated time, rate, time left (a closed form of the inputs).
  EXPECT_EQ(ProgressLine::format("trot", 2000, 6001, 1e-3, 2.0),
            "trot: 2000/6001 samples, t = 2.000 s, 1000 samples/s, ~4.0 s left");
}

// A log that asked for progress (stderr a file) ends with the final count, however fast the
// run: the line stops before its first 1 s tick here.
TEST(CliReliability, ProgressToAFileEndsWithTheFinalCount) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine line("stand", 101, 1e-3, true, f);
    line.counter()->store(101);
  }
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text.push_back(static_cast<char>(c));
  std::fclose(f);
  EXPECT_EQ(text.rfind("stand: 101/101 samples, t = 0.101 s, ", 0), 0u) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  // Disabled: nothing at all.
  std::FILE* g = std::tmpfile();
  ASSERT_NE(g, nullptr);
  { ProgressLine off("stand", 101, 1e-3, false, g); }
  EXPECT_EQ(std::ftell(g), 0L);
  std::fclose(g);
}

// Issue item 6, `run` of one file: its bar (runs and samples) is drawn while the run goes, not
// only at its end; the trace is byte-identical with and without it.
TEST(CliReliability, RunBarCountsSamplesWhileRunning) {
  const fsys::path dir = fresh_dir("cli_run_bar");
  // Bar lines every 20 ms (FOOTFALL_PROGRESS_PERIOD_S, progress.hpp) instead of after 1 s and
  // then every 5 s, so a line drawn while the 6 s trot (about 0.7 s of wall time idle) runs
  // does not depend on the machine's speed.
  std::ofstream(dir / "p.yaml") << "name: p\nduration: 6\nsettle: 1\n";
  const auto run = [&](const char* flag, const char* out) {
    return run_cli({"run", (dir / "p.yaml").string(), flag, "--traces", "--out", (dir / out).string()},
                   dir, 120);
  };
  ::setenv("FOOTFALL_PROGRESS_PERIOD_S", "0.02", 1);
  const CliRun with = run("--progress", "a");
  const CliRun without = run("--no-progress", "b");
  ::unsetenv("FOOTFALL_PROGRESS_PERIOD_S");
  ASSERT_EQ(with.exit_code, 0) << with.err;
  ASSERT_EQ(without.exit_code, 0) << without.err;
  // A tick line while the run goes: no run finished yet, some but not all samples counted.
  bool mid_run = false;
  std::istringstream lines(with.err);
  const std::regex tick(R"(\] 0/1 .* ([0-9]+)/6001 samples)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, tick)) {
      const long long done = std::stoll(m[1].str());
      mid_run = mid_run || (done > 0 && done < 6001);
    }
  }
  EXPECT_TRUE(mid_run) << with.err;
  EXPECT_TRUE(contains(with.err, "6001/6001 samples")) << with.err;  // the run's end line
  EXPECT_TRUE(without.err.empty()) << without.err;
  EXPECT_EQ(slurp(dir / "a" / "p.timed.csv"), slurp(dir / "b" / "p.timed.csv"));
  EXPECT_FALSE(slurp(dir / "a" / "p.timed.csv").empty());
}

// Issue item 6 for the commands that count runs and evaluations (tune, sweep): a line with
// done / total, the rate and the time left, only when asked (stderr here is a file).
TEST(CliReliability, TuneAndSweepShowProgressWhenAsked) {
  const fsys::path dir = fresh_dir("cli_count_progress");
  EXPECT_EQ(ProgressLine::format_count("tune: optimizing", 45, 300, "evaluations", 5.0),
            "tune: optimizing: 45/300 evaluations, 9.0 evaluations/s, ~28.3 s left");
  const std::string paper = std::string(FOOTFALL_SOURCE_DIR) + "/scenarios/suite/paper_flat_trot.yaml";
  // Three 4 s recordings on one thread: more than the 1 s before the first line is drawn
  // (about 2 s at the plant's ~6x real time on an idle machine).
  const std::vector<std::string> tune = {"tune", "--train", paper, "--train", paper, "--train",
                                         paper, "--max-duration", "4", "--evals", "3",
                                         "--jobs", "1", "--no-closed-loop", "--out"};
  std::vector<std::string> with = tune, without = tune;
  with.insert(with.end(), {(dir / "a.yaml").string(), "--progress"});
  without.push_back((dir / "b.yaml").string());
  const CliRun t1 = run_cli(with, dir, 300);
  ASSERT_EQ(t1.exit_code, 0) << t1.err;
  EXPECT_TRUE(contains(t1.err, "tune: recording: ")) << t1.err;
  EXPECT_TRUE(contains(t1.err, "/3 runs, ")) << t1.err;
  const CliRun t2 = run_cli(without, dir, 300);
  ASSERT_EQ(t2.exit_code, 0) << t2.err;
  EXPECT_TRUE(t2.err.empty()) << t2.err;
  EXPECT_EQ(slurp(dir / "a.yaml"), slurp(dir / "b.yaml"));
  std::ofstream(dir / "s.yaml") << "name: p\nbase: " << paper
                                << "\nmodes: [timed]\nset:\n  duration: 1.5\n  settle: 0.5\ngrid:\n  seed: [1, 2]\n";
  const CliRun s1 = run_cli({"sweep", (dir / "s.yaml").string(), "--out", (dir / "sw1").string(),
                             "-j", "1", "--progress"}, dir, 300);
  ASSERT_EQ(s1.exit_code, 0) << s1.err;
  EXPECT_TRUE(contains(s1.err, "[2/2] ")) << s1.err;
  EXPECT_TRUE(contains(s1.err, " s left")) << s1.err;
  const CliRun s2 = run_cli({"sweep", (dir / "s.yaml").string(), "--out", (dir / "sw2").string(),
                             "-j", "1"}, dir, 300);
  ASSERT_EQ(s2.exit_code, 0) << s2.err;
  EXPECT_TRUE(s2.err.empty()) << s2.err;
}

}  // namespace
}  // namespace footfall::scenarios
