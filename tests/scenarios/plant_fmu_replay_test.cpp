// A CSV of torques through the plant FMU, the way fmusim or FMPy drive it: `footfall stand`
// records its joint torques in its trace (tau_*, commanded at t and held over (t, t + h]);
// played open loop into footfall_plant(_fmi3).fmu (inputs set at t, then doStep(t, h), the FMI
// co-simulation convention), the FMU's ground truth reproduces the stand's trajectory bit for
// bit: the plant FMU is the same plant, its time convention is the standard's, and the trace's
// 17 significant digits round-trip. (fmu/README.md shows the same replay with fmusim, which
// agrees to its 16-digit output: 6e-17 m.) The FMU's parameters are its defaults except
// initial_clearance (the stand's drop height).
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "footfall/fmu/importer.hpp"
#include "footfall/scenarios/stand.hpp"

namespace fs = std::filesystem;
namespace fsc = footfall::scenarios;
namespace ffmu = footfall::fmu;

namespace {

// The tau_* columns of a stand trace, one row per sample.
std::vector<std::vector<double>> trace_torques(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  std::vector<int> cols;
  {
    std::istringstream is(line);
    std::string name;
    for (int i = 0; std::getline(is, name, ','); ++i)
      if (name.rfind("tau_", 0) == 0 && cols.size() < 12) cols.push_back(i);
  }
  std::vector<std::vector<double>> rows;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> all;
    std::istringstream is(line);
    std::string cell;
    while (std::getline(is, cell, ',')) all.push_back(std::stod(cell));
    std::vector<double> tau;
    for (int c : cols) tau.push_back(all[static_cast<std::size_t>(c)]);
    rows.push_back(tau);
  }
  return rows;
}

std::vector<std::uint32_t> vrs(const ffmu::FmuInstance& fmu, const std::string& name, int n) {
  if (fmu.fmi_version() == 3) return {fmu.vr(name)};
  std::vector<std::uint32_t> out;
  for (int i = 0; i < n; ++i) out.push_back(fmu.vr(name + "[" + std::to_string(i) + "]"));
  return out;
}

class PlantFmuReplay : public ::testing::TestWithParam<int> {};

TEST_P(PlantFmuReplay, AStandsTorquesReproduceItsTrajectoryBitForBit) {
  const fs::path dir =
      fs::temp_directory_path() /
      ("footfall_plant_replay_" + std::to_string(::getpid()) + "_" + std::to_string(GetParam()));
  fs::create_directories(dir);
  fsc::StandConfig cfg;
  cfg.duration = 0.6;  // the drop, the impact and the settling
  cfg.record_q = true;
  const fsc::StandSummary stand = fsc::run_stand(cfg, (dir / "stand.csv").string());
  const std::vector<std::vector<double>> tau = trace_torques((dir / "stand.csv").string());
  ASSERT_EQ(tau.size(), stand.q_history.size());

  auto fmu = std::make_shared<const ffmu::Fmu>(GetParam() == 2 ? FOOTFALL_PLANT_FMU2_PATH
                                                               : FOOTFALL_PLANT_FMU3_PATH);
  ffmu::FmuInstance inst(fmu, "replay");
  inst.check(inst.enter_initialization(0.0), "enter_initialization");
  const std::uint32_t clearance = inst.vr("initial_clearance");
  inst.check(inst.set_float64(&clearance, 1, &cfg.drop_height, 1), "set initial_clearance");
  inst.check(inst.exit_initialization(), "exit_initialization");
  const auto tau_vr = vrs(inst, "tau_joint", 12), p_vr = vrs(inst, "true_p_WB", 3),
             quat_vr = vrs(inst, "true_quat_WB", 4), q_vr = vrs(inst, "true_q_joint", 12);
  const double h = cfg.dt;
  int exact = 0;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    double p[3], quat[4], q[12];
    inst.check(inst.get_float64(p_vr.data(), p_vr.size(), p, 3), "get");
    inst.check(inst.get_float64(quat_vr.data(), quat_vr.size(), quat, 4), "get");
    inst.check(inst.get_float64(q_vr.data(), q_vr.size(), q, 12), "get");
    const Eigen::VectorXd& qs = stand.q_history[k];  // (quat w x y z, p, 12 joints)
    // The FMU's true_quat_WB is Plant::quat_WB(): q's quaternion normalized.
    const Eigen::Quaterniond R = Eigen::Quaterniond(qs[0], qs[1], qs[2], qs[3]).normalized();
    const double r[4] = {R.w(), R.x(), R.y(), R.z()};
    for (int i = 0; i < 4; ++i) ASSERT_EQ(quat[i], r[i]) << "sample " << k;
    for (int i = 0; i < 3; ++i) ASSERT_EQ(p[i], qs[4 + i]) << "sample " << k;
    for (int j = 0; j < 12; ++j) ASSERT_EQ(q[j], qs[7 + j]) << "sample " << k << " joint " << j;
    ++exact;
    inst.check(inst.set_float64(tau_vr.data(), tau_vr.size(), tau[k].data(), 12), "set tau");
    inst.check(inst.do_step(static_cast<double>(k) * h, h), "do_step");
  }
  EXPECT_EQ(exact, 601);
  EXPECT_LT(stand.q_history.back()[6], stand.q_history.front()[6]);  // it dropped and landed
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Fmi, PlantFmuReplay, ::testing::Values(2, 3),
                         [](const auto& info) { return "Fmi" + std::to_string(info.param); });

}  // namespace
