// Drop and stand on the embedded Cheetah 3: settles, carries its weight, does not drift, and
// two runs write byte-identical traces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "footfall/scenarios/stand.hpp"

namespace fsc = footfall::scenarios;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(Stand, SettlesCarriesWeightAndDoesNotDrift) {
  fsc::StandConfig cfg;
  cfg.duration = 5.0;
  const fsc::StandSummary s = fsc::run_stand(cfg, std::nullopt);
  const double mg = s.total_mass * 9.81;
  // Quasi-static at the end: the feet carry the weight to 1 % (measured 0.2 %).
  EXPECT_NEAR(s.final_normal_force, mg, 0.01 * mg);
  // Nominal pose stands 0.499 m above the ground; the PD sags a little under the legs' load
  // and the feet sink ~1 mm into the penalty contact (measured 0.4977 m).
  EXPECT_NEAR(s.final_trunk_height, 0.497, 0.005);
  // Over the second half (2.5 s): measured 7e-5 m vertical, 4e-4 m horizontal (friction
  // creep of the regularized Coulomb model); bounds 10x / 5x.
  EXPECT_LT(s.height_drift, 1e-3);
  EXPECT_LT(s.horizontal_drift, 2e-3);
}

TEST(Stand, TwoRunsGiveByteIdenticalTraces) {
  const auto dir = std::filesystem::temp_directory_path() / "footfall_stand_determinism";
  std::filesystem::create_directories(dir);
  fsc::StandConfig cfg;
  cfg.duration = 0.5;
  fsc::run_stand(cfg, (dir / "a.csv").string());
  fsc::run_stand(cfg, (dir / "b.csv").string());
  const std::string a = slurp(dir / "a.csv"), b = slurp(dir / "b.csv");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "traces differ";
  // The comparison can fail: a finer encoder changes the PD torques and so the trace. (The
  // sensor seed would not: the stand PD reads only encoders, which are noise-free.)
  cfg.plant.sensors.encoder_counts_per_motor_rev = 8192;
  fsc::run_stand(cfg, (dir / "c.csv").string());
  EXPECT_FALSE(a == slurp(dir / "c.csv"));
  std::filesystem::remove_all(dir);
}

TEST(Stand, TraceHasUnitsAndOneRowPerSample) {
  const auto path = std::filesystem::temp_directory_path() / "footfall_stand_trace.csv";
  fsc::StandConfig cfg;
  cfg.duration = 0.1;
  fsc::run_stand(cfg, path.string());
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  for (const char* col : {"t[s]", "q_pz[m]", "q_FR_knee[rad]", "u_RL_hip[rad/s]",
                          "tau_FL_abad[N m]", "p_WRR_z[m]", "contact_RL[0/1]", "f_WFR_z[N]",
                          "penetration_FL[m]"})
    EXPECT_NE(header.find(col), std::string::npos) << col;
  int rows = 0;
  std::string last;
  for (std::string line; std::getline(in, line); last = line)
    if (line.empty() || line[0] != '#') ++rows;
  EXPECT_EQ(rows, 101);
  // The trailer says the trace is complete (the same marker as the closed-loop traces).
  EXPECT_EQ(last.rfind("# footfall-trace: complete=1 samples=101 t_end=0.1", 0), 0u) << last;
  std::filesystem::remove(path);
}

TEST(Stand, FailedRunLeavesNoPartialTrace) {
  // The integrator gives up mid-run (one CVODE step allowed per sample): the trace file was
  // open, but neither it nor its temporary is left behind, and an older trace survives.
  const auto dir = std::filesystem::temp_directory_path() / "footfall_stand_nothing";
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "t.csv") << "old\n"; }
  fsc::StandConfig cfg;
  cfg.duration = 0.2;
  cfg.plant.integrator.max_steps = 1;
  EXPECT_THROW(fsc::run_stand(cfg, (dir / "t.csv").string()), std::runtime_error);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_EQ(slurp(dir / "t.csv"), "old\n");
  std::filesystem::remove_all(dir);
}
