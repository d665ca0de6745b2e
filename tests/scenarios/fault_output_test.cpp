// Unwritable output directories and a full disk. Permission bits do not stop root (CI runs as
// root), so "unwritable" is a path under a regular file (ENOTDIR) or under /proc; "full" is
// /dev/full (a real ENOSPC from write(2)), the simulated full disk of AtomicFile
// (set_simulated_disk_budget, and the CLI's hidden --fault-disk-budget), and, when this
// process may mount, a real 256 KiB tmpfs. In every case: a clear error naming the path, a
// non-zero exit, no final-name file that is not whole, no temporary left behind.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <functional>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {
namespace {

namespace fsys = std::filesystem;
using test::fresh_dir;  // tests/scenarios/test_util.hpp
using test::slurp;

struct DiskBudget {  // the simulated full disk, always switched off again
  explicit DiskBudget(long long bytes) { set_simulated_disk_budget(bytes); }
  ~DiskBudget() { set_simulated_disk_budget(-1); }
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

int count_files(const fsys::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fsys::directory_iterator(dir)) ++n;
  return n;
}

// Every file in `dir` is whole: JSON parses (run JSONs and the index), CSVs end with their
// trailer; no temporary. Returns the number of files checked.
int expect_only_whole_files(const fsys::path& dir) {
  int n = 0;
  for (const auto& e : fsys::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << "temporary left: " << name;
    const std::string text = slurp(e.path());
    if (e.path().extension() == ".json") {
      EXPECT_NO_THROW(Json::parse(text)) << name;
    } else if (e.path().extension() == ".csv") {
      const size_t nl = text.rfind('\n', text.size() - 2);
      const std::string last = text.substr(nl == std::string::npos ? 0 : nl + 1);
      EXPECT_EQ(last.rfind("# footfall-trace: complete=", 0), 0u) << name << ": " << last;
    }
    ++n;
  }
  return n;
}

void write_tiny_suite(const fsys::path& dir) {
  for (const char* n : {"a", "b"}) {
    std::ofstream(dir / (std::string(n) + ".yaml"))
        << "name: tiny_" << n << "\nduration: 0.4\nsettle: 0.1\ngait: {type: trot, t0: 0.1}\n";
  }
}

SuiteOptions quiet(std::ostringstream& table, std::ostringstream& err) {
  SuiteOptions opt;
  opt.out = &table;
  opt.err = &err;
  opt.progress = false;
  opt.jobs = 1;
  return opt;
}

TEST(OutputFaults, PathUnderARegularFileIsRefusedNamingThePath) {
  const fsys::path dir = fresh_dir("notdir");
  std::ofstream(dir / "plain") << "x";
  const std::string target = (dir / "plain" / "x.json").string();
  const std::string msg = error_of([&] { AtomicFile f(target); });
  EXPECT_NE(msg.find("cannot write '" + target + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Not a directory"), std::string::npos) << msg;
  EXPECT_EQ(count_files(dir), 1);
  const std::string proc = "/proc/footfall_no_such_dir/x.json";
  EXPECT_NE(error_of([&] { AtomicFile f(proc); }).find("cannot write '" + proc + "'"), std::string::npos);
  fsys::remove_all(dir);
}

TEST(OutputFaults, DevFullGivesENOSPCThroughTheWriter) {
  const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  ASSERT_GE(fd, 0) << "no /dev/full";
  FdOutBuf buf(fd);
  std::ostream os(&buf);
  const std::string chunk(1000, 'x');
  for (int i = 0; i < 200; ++i) os << chunk;
  os.flush();
  EXPECT_EQ(buf.error(), ENOSPC);
  EXPECT_FALSE(os.good());
  ::close(fd);
}

TEST(OutputFaults, FullDiskLeavesTheOldFileAndNoTemporary) {
  const fsys::path dir = fresh_dir("full");
  const fsys::path target = dir / "result.json";
  std::ofstream(target) << "old\n";
  {
    DiskBudget full(1000);
    const std::string msg = error_of([&] {
      AtomicFile f(target.string());
      for (int i = 0; i < 100; ++i) f.stream() << std::string(100, 'y') << '\n';
      f.commit();
    });
    EXPECT_NE(msg.find("cannot write '" + target.string() + "': No space left on device"),
              std::string::npos)
        << msg;
  }
  EXPECT_EQ(slurp(target), "old\n");
  EXPECT_EQ(count_files(dir), 1);
  // A trace on a full disk: the same, and nothing under the final name.
  SimulationConfig cfg;
  cfg.duration = 0.3;
  cfg.settle = 0.1;
  const SimulationResult r = run_simulation(cfg);
  {
    DiskBudget full(20000);
    const std::string msg = error_of([&] { write_trace_csv(r, (dir / "t.csv").string()); });
    EXPECT_NE(msg.find("t.csv': No space left on device"), std::string::npos) << msg;
  }
  EXPECT_FALSE(fsys::exists(dir / "t.csv"));
  EXPECT_EQ(count_files(dir), 1);
  fsys::remove_all(dir);
}

TEST(OutputFaults, SuiteRefusesAnOutputDirectoryItCannotCreate) {
  const fsys::path in = fresh_dir("suite_in");
  write_tiny_suite(in);
  std::ofstream(in / "plain") << "x";
  for (const std::string& out : {(in / "plain" / "out").string(), std::string("/proc/footfall_out")}) {
    std::ostringstream table, err;
    SuiteOptions opt = quiet(table, err);
    opt.out_dir = out;
    const SuiteReport rep = run_suite(in.string(), opt);
    EXPECT_EQ(rep.exit_code, kExitBadInput);
    EXPECT_NE(err.str().find("cannot create output directory '" + out + "'"), std::string::npos)
        << err.str();
    EXPECT_TRUE(rep.runs.empty() || rep.runs[0].state == RunState::kNotStarted);
  }
  fsys::remove_all(in);
}

// The disk fills up at different points of a suite run with traces: whatever got written is
// whole, the exit code is 1 and the error names a file in the output directory; with enough
// room everything is written and the suite passes.
TEST(OutputFaults, SuiteOnAFillingDiskKeepsOnlyWholeFiles) {
  const fsys::path in = fresh_dir("fill_in");
  write_tiny_suite(in);
  for (const long long budget : {0LL, 3000LL, 200000LL, 600000LL, 900000LL, -1LL}) {
    SCOPED_TRACE("budget " + std::to_string(budget));
    const fsys::path out = fresh_dir("fill_out");
    std::ostringstream table, err;
    SuiteOptions opt = quiet(table, err);
    opt.out_dir = out.string();
    opt.write_traces = true;
    SuiteReport rep;
    {
      DiskBudget disk(budget);
      rep = run_suite(in.string(), opt);
    }
    expect_only_whole_files(out);
    if (budget < 0) {
      EXPECT_EQ(rep.exit_code, kExitPass) << table.str() << err.str();
      EXPECT_EQ(count_files(out), 5);  // 2 JSON + 2 CSV + summary
    } else {
      EXPECT_EQ(rep.exit_code, kExitFail) << table.str();
      EXPECT_NE(rep.output_error.find("cannot write '" + out.string() + "/"), std::string::npos)
          << rep.output_error;
      EXPECT_NE(rep.output_error.find("No space left on device"), std::string::npos);
      EXPECT_NE(err.str().find("footfall: error: cannot write '"), std::string::npos) << err.str();
      // The runs themselves completed; the index, if it could be written, says which outputs
      // are missing.
      for (const RunReport& r : rep.runs) EXPECT_EQ(r.state, RunState::kDone);
    }
    fsys::remove_all(out);
  }
  fsys::remove_all(in);
}

TEST(OutputFaults, CommandLineReportsTheFullDiskAndTheBadDirectory) {
  const fsys::path in = fresh_dir("cli_in"), out = fresh_dir("cli_out");
  write_tiny_suite(in);
  const std::string file = (in / "a.yaml").string();
  auto run = [&](const std::string& args) {
    const std::string cmd = std::string(FOOTFALL_CLI) + " " + args + " > " + (in / "o.txt").string() +
                            " 2> " + (in / "e.txt").string();
    const int st = std::system(cmd.c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  EXPECT_EQ(run("--fault-disk-budget 2000 run " + file + " --no-progress --traces --out " + out.string()), 1);
  std::string e = slurp(in / "e.txt");
  EXPECT_NE(e.find("footfall: error: cannot write '" + out.string() + "/"), std::string::npos) << e;
  EXPECT_NE(e.find("No space left on device"), std::string::npos) << e;
  expect_only_whole_files(out);
  std::ofstream(in / "plain") << "x";
  const std::string bad = (in / "plain" / "out").string();
  EXPECT_EQ(run("run " + file + " --no-progress --out " + bad), kExitBadInput);
  e = slurp(in / "e.txt");
  EXPECT_NE(e.find("cannot create output directory '" + bad + "'"), std::string::npos) << e;
  // A trace whose directory is a file: refused before the run (it ran to its end first).
  EXPECT_EQ(run("trot --duration 0.3 --settle 0.1 --out " + (in / "plain" / "t.csv").string()),
            kExitBadInput);
  e = slurp(in / "e.txt");
  EXPECT_NE(e.find("cannot write '" + (in / "plain" / "t.csv").string() + "': '" +
                   (in / "plain").string() + "' is not a directory"),
            std::string::npos) << e;
  EXPECT_EQ(slurp(in / "o.txt"), "");  // nothing ran
  fsys::remove_all(in);
  fsys::remove_all(out);
}

// A real full file system, when this process may mount one (root with CAP_SYS_ADMIN; skipped
// otherwise): a 256 KiB tmpfs, a suite with traces (each trace is ~700 KB).
TEST(OutputFaults, RealFullTmpfs) {
  const fsys::path in = fresh_dir("tmpfs_in"), mnt = fresh_dir("tmpfs_mnt");
  if (::mount("footfall_test", mnt.c_str(), "tmpfs", 0, "size=256k") != 0) {
    const int e = errno;
    fsys::remove_all(in);
    fsys::remove_all(mnt);
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(e);
  }
  struct Unmount {
    fsys::path p;
    ~Unmount() {
      ::umount2(p.c_str(), MNT_DETACH);
      std::error_code ec;
      fsys::remove(p, ec);
    }
  } guard{mnt};
  write_tiny_suite(in);
  std::ostringstream table, err;
  SuiteOptions opt = quiet(table, err);
  opt.out_dir = (mnt / "out").string();
  opt.write_traces = true;
  const SuiteReport rep = run_suite(in.string(), opt);
  EXPECT_EQ(rep.exit_code, kExitFail);
  EXPECT_NE(rep.output_error.find("No space left on device"), std::string::npos) << rep.output_error;
  EXPECT_NE(rep.output_error.find("cannot write '" + opt.out_dir + "/"), std::string::npos);
  expect_only_whole_files(opt.out_dir);
  EXPECT_FALSE(fsys::exists(mnt / "out" / "tiny_a.timed.csv"));  // too big: never a partial one
  EXPECT_TRUE(fsys::exists(mnt / "out" / "tiny_a.timed.json"));  // the result itself fits
  fsys::remove_all(in);
}

}  // namespace
}  // namespace footfall::scenarios
