// Sweeps: the sweep file's strictness, the expansion (grid order, a reproducible random
// design), run ids, and the merge: the same merged files whatever the shard count and order,
// missing / failed runs reported by id and completed by --resume, results of another binary
// refused. Student's t quantile against closed forms (nu = 1, 2) and published table values.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/sweep.hpp"

namespace fsc = footfall::scenarios;
namespace sfs = std::filesystem;

namespace {

struct TempDir {
  sfs::path path;
  explicit TempDir(const std::string& name)
      : path(sfs::temp_directory_path() / ("footfall_sweep_" + name + "_" + std::to_string(::getpid()))) {
    sfs::remove_all(path);
    sfs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    sfs::remove_all(path, ec);
  }
  std::string file(const std::string& name, const std::string& text) const {
    const std::string p = (path / name).string();
    std::ofstream(p) << text;
    return p;
  }
};

std::string slurp(const sfs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

const std::string kBase = std::string(FOOTFALL_SOURCE_DIR) + "/scenarios/suite/paper_flat_trot.yaml";

// Short runs (0.6 s): the merge is tested, not the robot.
std::string sweep_text(const std::string& axes) {
  return "name: t\nbase: " + kBase + "\nmodes: [timed]\nset:\n  duration: 0.6\n  settle: 0.2\n" + axes;
}

std::string error_of(const std::string& path) {
  try {
    (void)fsc::load_sweep(path);
  } catch (const fsc::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Sweep, StudentTQuantileMatchesClosedFormsAndTables) {
  // nu = 1 (Cauchy): t_p = tan(pi (p - 1/2)); nu = 2: t_p = (2p - 1) / sqrt(2 p (1 - p)).
  for (double p : {0.6, 0.9, 0.975, 0.995}) {
    EXPECT_NEAR(fsc::student_t_quantile(p, 1), std::tan(M_PI * (p - 0.5)), 1e-9 * std::tan(M_PI * (p - 0.5)));
    EXPECT_NEAR(fsc::student_t_quantile(p, 2), (2 * p - 1) / std::sqrt(2 * p * (1 - p)), 1e-10);
  }
  // Published two-sided 95 % values (e.g. NIST/SEMATECH handbook table), 4 decimals.
  EXPECT_NEAR(fsc::student_t_quantile(0.975, 10), 2.2281, 5e-5);
  EXPECT_NEAR(fsc::student_t_quantile(0.975, 30), 2.0423, 5e-5);
  EXPECT_NEAR(fsc::student_t_quantile(0.95, 5), 2.0150, 5e-5);
  EXPECT_NEAR(fsc::student_t_quantile(0.975, 1e7), 1.959964, 1e-5);  // the normal quantile
  EXPECT_DOUBLE_EQ(fsc::student_t_quantile(0.025, 10), -fsc::student_t_quantile(0.975, 10));
}

TEST(Sweep, BadFilesNameTheKeyAndLine) {
  TempDir d("bad");
  EXPECT_NE(error_of(d.file("a.yaml", sweep_text("gird:\n  seed: [1]\n"))).find("a.yaml:7:1: gird: unknown key"),
            std::string::npos)
      << error_of(d.path / "a.yaml");
  // An axis value the scenario schema refuses: the parser's own message, with the run.
  const std::string e = error_of(d.file("b.yaml", sweep_text("grid:\n  estimator.cutoff_hz: [15, 900]\n")));
  EXPECT_NE(e.find("b.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("estimator.cutoff_hz=900"), std::string::npos) << e;
  EXPECT_NE(e.find("must be < 0.5 / sample_period = 500 Hz"), std::string::npos) << e;
  EXPECT_NE(error_of(d.file("c.yaml", sweep_text("grid:\n  seed: range(5, 2)\n"))).find("range(a, b[, step])"),
            std::string::npos);
  EXPECT_NE(error_of(d.file("d.yaml", sweep_text("grid:\n  seed: [1]\nrandom:\n  samples: 2\n  axes: {seed: {integers: [0, 9]}}\n")))
                .find("not both"),
            std::string::npos);
  EXPECT_NE(error_of(d.file("e.yaml", sweep_text("grid:\n  expect.accuracy_min: [0.9]\n"))).find("not sweepable"),
            std::string::npos);
  EXPECT_NE(error_of(d.file("f.yaml", "base: nothing_here.yaml\n")).find("nothing_here.yaml"), std::string::npos);
}

TEST(Sweep, GridOrderAndReproducibleRandomDesign) {
  TempDir d("expand");
  const fsc::Sweep g = fsc::load_sweep(d.file("g.yaml", sweep_text("grid:\n  seed: range(0, 3)\n  estimator.cutoff_hz: [10, 15]\n")));
  ASSERT_EQ(g.runs.size(), 6u);
  EXPECT_EQ(g.runs[1].axes[0].value, "0");  // the last axis varies fastest
  EXPECT_EQ(g.runs[1].axes[1].value, "15");
  EXPECT_EQ(g.runs[5].axes[0].value, "2");
  std::set<std::string> ids;
  for (const auto& r : g.runs) ids.insert(r.id);
  EXPECT_EQ(ids.size(), 6u) << "every point has its own id";
  EXPECT_NE(g.runs[0].resolved_yaml.find("cutoff_hz: 10"), std::string::npos) << g.runs[0].resolved_yaml;
  EXPECT_EQ(g.runs[0].resolved_yaml.find("expect"), std::string::npos);
  // The same file again: the same ids (ids are over content, not paths or time).
  EXPECT_EQ(fsc::load_sweep(d.file("g2.yaml", sweep_text("grid:\n  seed: range(0, 3)\n  estimator.cutoff_hz: [10, 15]\n")))
                .runs[4]
                .id,
            g.runs[4].id);

  const std::string rnd = "random:\n  samples: 50\n  seed: 7\n  axes:\n    estimator.cutoff_hz: {uniform: [10, 30]}\n"
                          "    seed: {integers: [0, 5]}\n    sensors.encoder_counts: {choice: [1024, 4096]}\n";
  const fsc::Sweep a = fsc::load_sweep(d.file("r.yaml", sweep_text(rnd)));
  const fsc::Sweep b = fsc::load_sweep(d.file("r2.yaml", sweep_text(rnd)));
  ASSERT_EQ(a.runs.size(), 50u);
  std::set<std::string> seeds, counts;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].id, b.runs[i].id);
    const double c = std::stod(a.runs[i].axes[0].value);
    EXPECT_GE(c, 10.0);
    EXPECT_LT(c, 30.0);
    seeds.insert(a.runs[i].axes[1].value);
    counts.insert(a.runs[i].axes[2].value);
  }
  EXPECT_EQ(seeds.size(), 6u) << "integers [0, 5] inclusive, 50 draws";
  EXPECT_EQ(counts, (std::set<std::string>{"1024", "4096"}));
}

// Local -j 2 versus three shards run in reverse order: byte-identical merged files. Then a
// missing and a failed result, resume, and a result of another binary.
// A second, different sweep into a directory that holds a sweep's results is refused (it
// overwrote sweep.json and orphaned the first one's runs); the same sweep again is not.
TEST(Sweep, AnotherSweepsDirectoryIsRefused) {
  TempDir d("other");
  const fsc::Sweep first = fsc::load_sweep(d.file("a.yaml", sweep_text("grid:\n  seed: [1]\n")));
  std::string text = sweep_text("grid:\n  seed: [2]\n");
  text.replace(text.find("name: t"), 7, "name: u");
  const fsc::Sweep second = fsc::load_sweep(d.file("b.yaml", text));
  fsc::SweepOptions o;
  o.out_dir = (d.path / "out").string();
  o.progress = false;
  std::ostringstream out, err;
  ASSERT_EQ(fsc::run_sweep(first, o, out, err).exit_code, 0) << err.str();
  const std::string manifest = slurp(d.path / "out" / "sweep.json");
  EXPECT_EQ(fsc::run_sweep(second, o, out, err).exit_code, 2);
  EXPECT_NE(err.str().find("holds the results of sweep 't' (its sweep.json), not of sweep 'u'"),
            std::string::npos) << err.str();
  EXPECT_EQ(slurp(d.path / "out" / "sweep.json"), manifest);  // untouched
  err.str("");
  o.resume = true;
  EXPECT_EQ(fsc::run_sweep(first, o, out, err).exit_code, 0) << err.str();
}

TEST(Sweep, MergeIsIndependentOfShardsAndReportsMissingRuns) {
  TempDir d("merge");
  const std::string file = d.file("m.yaml", sweep_text("grid:\n  seed: range(0, 3)\n  estimator.cutoff_hz: [10, 15]\n"));
  const fsc::Sweep sw = fsc::load_sweep(file);
  std::ostringstream out, err;
  fsc::SweepOptions one;
  one.out_dir = (d.path / "one").string();
  one.jobs = 2;
  one.progress = false;
  ASSERT_EQ(fsc::run_sweep(sw, one, out, err).exit_code, 0) << err.str();
  for (int shard = 2; shard >= 0; --shard) {
    fsc::SweepOptions s = one;
    s.out_dir = (d.path / "three").string();
    s.jobs = 1;
    s.shard = shard;
    s.shards = 3;
    const fsc::SweepReport r = fsc::run_sweep(sw, s, out, err);
    ASSERT_EQ(r.exit_code, 0) << err.str();
    EXPECT_EQ(r.ran, 2);
  }
  for (const char* dir : {"one", "three"}) {
    fsc::MergeOptions m;
    m.dir = (d.path / dir).string();
    m.plots = false;
    const fsc::MergeReport r = fsc::merge_sweep(m, out, err);
    ASSERT_EQ(r.exit_code, 0) << err.str();
    EXPECT_EQ(r.merged, 6);
  }
  for (const char* f : {"merged.csv", "merged.json", "stats.md"})
    EXPECT_EQ(slurp(d.path / "one" / f), slurp(d.path / "three" / f)) << f;

  // One result gone, one failed: both reported by id, exit 1; --resume re-runs exactly those.
  const std::string gone = sw.runs[1].id, bad = sw.runs[4].id;
  sfs::remove(d.path / "one" / "runs" / (gone + ".json"));
  {
    std::string j = slurp(d.path / "one" / "runs" / (bad + ".json"));
    const auto at = j.find("\"complete\": true");
    ASSERT_NE(at, std::string::npos);
    j.replace(at, 16, "\"complete\": false");
    std::ofstream(d.path / "one" / "runs" / (bad + ".json")) << j;
  }
  fsc::MergeOptions m;
  m.dir = (d.path / "one").string();
  m.plots = false;
  m.junit_path = (d.path / "junit.xml").string();
  const fsc::MergeReport r = fsc::merge_sweep(m, out, err);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.missing_ids, std::vector<std::string>{gone});
  EXPECT_EQ(r.failed_ids, std::vector<std::string>{bad});
  {
    // The JUnit report: one case per run of the manifest, the missing one skipped, the
    // incomplete one an error (well-formedness is checked by xmllint in junit_test.cpp).
    const std::string x = slurp(d.path / "junit.xml");
    EXPECT_NE(x.find("tests=\"6\" failures=\"0\" errors=\"1\" skipped=\"1\""), std::string::npos) << x;
    EXPECT_NE(x.find("name=\"" + bad + " "), std::string::npos) << x;
    EXPECT_NE(x.find("<error message=\"the result is not complete\""), std::string::npos) << x;
  }
  m.junit_path.clear();
  fsc::SweepOptions again = one;
  again.resume = true;
  const fsc::SweepReport rr = fsc::run_sweep(sw, again, out, err);
  EXPECT_EQ(rr.ran, 2);
  EXPECT_EQ(rr.resumed, 4);
  EXPECT_EQ(fsc::merge_sweep(m, out, err).exit_code, 0);
  EXPECT_EQ(slurp(d.path / "one" / "merged.csv"), slurp(d.path / "three" / "merged.csv"));

  // A result of another binary is refused, nothing written.
  {
    std::string j = slurp(d.path / "one" / "runs" / (gone + ".json"));
    const auto at = j.rfind("\"binary\": \"");
    ASSERT_NE(at, std::string::npos);
    j.replace(at + 11, 16, "0000000000000000");
    std::ofstream(d.path / "one" / "runs" / (gone + ".json")) << j;
  }
  sfs::remove(d.path / "one" / "merged.csv");
  std::ostringstream err2;
  EXPECT_EQ(fsc::merge_sweep(m, out, err2).exit_code, 2);
  EXPECT_NE(err2.str().find("another footfall binary"), std::string::npos) << err2.str();
  EXPECT_FALSE(sfs::exists(d.path / "one" / "merged.csv"));
}
