// `footfall run --fmu-inputs`: the signal files, played into the FMUs the way fmusim and FMPy
// play an input file (parse the CSV by column name, set the parameters file's values as start
// values, then per row: set the inputs at t, read the outputs, doStep(t, h), t += h), give at
// every row exactly the outputs file's values -- the in-process estimator's. This checks the
// files' format (names, FMI 3 arrays as space-separated cells, round-trip numbers, the
// parameters an importer must set) together with the FMU's standard time model; the
// estimator here runs inside a real closed-loop trot (event mode, estimator in the loop).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "footfall/fmu/importer.hpp"
#include "footfall/scenarios/fmu_signals.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace fsc = footfall::scenarios;
namespace fmu = footfall::fmu;
namespace sfs = std::filesystem;

namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // cells as text
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, sep)) out.push_back(cell);
  return out;
}

// A header line with RFC 4180 quoted names ("f_hat_W[0,1]").
std::vector<std::string> split_header(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back().push_back(ch);
    }
  }
  return out;
}

Csv read_csv(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  Csv c;
  std::string line;
  std::getline(in, line);
  c.header = split_header(line);
  while (std::getline(in, line)) c.rows.push_back(split(line, ','));
  return c;
}

std::vector<double> numbers(const std::string& cell) {
  std::vector<double> v;
  for (const std::string& t : split(cell, ' ')) v.push_back(std::strtod(t.c_str(), nullptr));
  return v;
}

std::string text(double v) {  // the writer's format
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool is_bool(const fmu::ModelVariable& v) { return v.type == "Boolean"; }
bool is_int(const fmu::ModelVariable& v) { return v.type == "Integer" || v.type == "Int32"; }

void set_values(fmu::FmuInstance& in, const fmu::ModelVariable& v, const std::vector<double>& x) {
  if (is_bool(v)) {
    const auto b = std::make_unique<bool[]>(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) b[i] = x[i] != 0.0;
    ASSERT_EQ(in.set_bool(&v.vr, 1, b.get(), x.size()), fmu::kFmiOk) << v.name;
  } else if (is_int(v)) {
    std::vector<std::int32_t> n(x.begin(), x.end());
    ASSERT_EQ(in.set_int32(&v.vr, 1, n.data(), n.size()), fmu::kFmiOk) << v.name;
  } else {
    ASSERT_EQ(in.set_float64(&v.vr, 1, x.data(), x.size()), fmu::kFmiOk) << v.name;
  }
}

std::string get_text(fmu::FmuInstance& in, const fmu::ModelVariable& v) {
  const std::size_t n = v.elements();
  std::vector<double> x(n);
  if (is_bool(v)) {
    const auto b = std::make_unique<bool[]>(n);
    EXPECT_EQ(in.get_bool(&v.vr, 1, b.get(), n), fmu::kFmiOk);
    for (std::size_t i = 0; i < n; ++i) x[i] = b[i] ? 1.0 : 0.0;
  } else if (is_int(v)) {
    std::vector<std::int32_t> k(n);
    EXPECT_EQ(in.get_int32(&v.vr, 1, k.data(), n), fmu::kFmiOk);
    for (std::size_t i = 0; i < n; ++i) x[i] = k[i];
  } else {
    EXPECT_EQ(in.get_float64(&v.vr, 1, x.data(), n), fmu::kFmiOk);
  }
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) s.push_back(' ');
    s.append(text(x[i]));
  }
  return s;
}

// Plays <stem>.fmi{2,3}.csv into the FMU; returns the number of rows whose outputs differ
// from <stem>.outputs.csv (reported in detail for the first one).
int play(int version, const std::string& stem, int* rows_played) {
  auto f = std::make_shared<const fmu::Fmu>(version == 2 ? FOOTFALL_FMU2_PATH : FOOTFALL_FMU3_PATH);
  const fmu::ModelDescription& md = f->description();
  fmu::FmuInstance in(f, "player");
  // Start values from the parameters file (fmusim --start-value NAME VALUE).
  std::ifstream pf(stem + ".parameters.txt");
  std::string line;
  while (std::getline(pf, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::string name = line.substr(0, line.find(" = "));
    const std::string value = line.substr(line.find(" = ") + 3);
    const fmu::ModelVariable& v = md.variable(name);
    if (v.type == "String") {
      const char* s = value.c_str();
      EXPECT_EQ(in.set_string(&v.vr, 1, &s, 1), fmu::kFmiOk);
    } else {
      set_values(in, v, {std::strtod(value.c_str(), nullptr)});
    }
  }
  const Csv inputs = read_csv(stem + (version == 2 ? ".fmi2.csv" : ".fmi3.csv"));
  const Csv outputs = read_csv(stem + ".outputs.csv");
  EXPECT_EQ(inputs.rows.size(), outputs.rows.size());
  // Output columns are FMI 2 scalar names; for FMI 3 read each array and split it.
  std::vector<const fmu::ModelVariable*> out_vars;
  std::vector<std::string> out_names;  // FMI 3: arrays in column order
  for (std::size_t c = 1; c < outputs.header.size(); ++c) {
    const std::string& col = outputs.header[c];
    const std::string row = version == 2 ? col : col.substr(0, col.find('['));
    if (!out_names.empty() && out_names.back() == row) continue;
    out_names.push_back(row);
    out_vars.push_back(&md.variable(row));
  }
  const double h = md.default_step;
  double t = std::strtod(inputs.rows.at(0).at(0).c_str(), nullptr);
  EXPECT_EQ(in.enter_initialization(t), fmu::kFmiOk);
  int differing = 0;
  for (std::size_t r = 0; r < inputs.rows.size(); ++r) {
    for (std::size_t c = 1; c < inputs.header.size(); ++c)
      set_values(in, md.variable(inputs.header[c]), numbers(inputs.rows[r][c]));
    if (r == 0) {
      EXPECT_EQ(in.exit_initialization(), fmu::kFmiOk);
    }
    std::string got;
    for (const auto* v : out_vars) {
      if (!got.empty()) got.push_back(' ');
      got.append(get_text(in, *v));
    }
    std::string want;
    for (std::size_t c = 1; c < outputs.rows[r].size(); ++c) {
      if (c > 1) want.push_back(' ');
      want.append(outputs.rows[r][c]);
    }
    if (got != want && differing++ == 0)
      ADD_FAILURE() << "FMI " << version << " row " << r << " (t = " << t << "):\n  FMU  " << got
                    << "\n  file " << want;
    EXPECT_EQ(in.do_step(t, h), fmu::kFmiOk);
    t += h;
  }
  *rows_played = static_cast<int>(inputs.rows.size());
  return differing;
}

}  // namespace

TEST(FmuSignals, PlayedIntoBothFmusTheyReproduceTheOutputsFile) {
  fsc::SimulationConfig cfg;
  cfg.name = "signals";
  cfg.duration = 1.5;
  cfg.settle = 0.2;
  cfg.controller.mode = footfall::control::ControlMode::kEventBased;
  cfg.controller.gait.t0_s = 0.1;
  cfg.record_trace = false;
  cfg.record_estimator_inputs = true;
  ASSERT_EQ(fsc::fmu_signals_unsupported(cfg), "");
  const fsc::SimulationResult res = fsc::run_simulation(cfg);
  ASSERT_TRUE(res.complete);
  const sfs::path dir = sfs::temp_directory_path() / ("footfall_signals_" + std::to_string(::getpid()));
  sfs::create_directories(dir);
  const auto paths = fsc::write_fmu_signals(cfg, res, dir.string(), "run");
  ASSERT_EQ(paths.size(), 4u);
  const std::string stem = (dir / "run").string();
  for (int version : {2, 3}) {
    int rows = 0;
    EXPECT_EQ(play(version, stem, &rows), 0) << "FMI " << version;
    EXPECT_EQ(rows, static_cast<int>(res.estimator_inputs.size()));
  }
  // Some contact events happened (the comparison is not of a constant signal).
  const Csv out = read_csv(stem + ".outputs.csv");
  int switches = 0;
  for (std::size_t r = 1; r < out.rows.size(); ++r) switches += out.rows[r][17] != out.rows[r - 1][17];
  EXPECT_EQ(out.header[17], "s_hat[0]");
  EXPECT_GT(switches, 2);
  sfs::remove_all(dir);
}

TEST(FmuSignals, RunsTheFmuCannotComputeAreNamed) {
  fsc::SimulationConfig cfg;
  cfg.mismatch.mass_scale = 1.1;
  EXPECT_NE(fsc::fmu_signals_unsupported(cfg).find("mismatch"), std::string::npos);
  cfg = {};
  cfg.urdf = "/some/robot.urdf";
  EXPECT_NE(fsc::fmu_signals_unsupported(cfg).find("/some/robot.urdf"), std::string::npos);
}
