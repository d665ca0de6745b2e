// The plant FMU's keep_state_history parameter on the slave itself (Slave<PlantModel>, compiled
// against fmu/src; the robot from model/urdf):
//   * on (the default): the plant's snapshot history grows by (12 + 2) doubles per doStep, the
//     closed form of Plant's history stride (num_joints + 2: the "torques set" flag, the 12
//     held torques, t_next);
//   * off: it stays empty over the run, getFMUState is refused with Error and a message naming
//     the parameter, and the refusal changes nothing;
//   * the outputs are the same bit for bit either way (the history is recorded, never read).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "footfall/fmu/plant_variables.hpp"
#include "plant_model.hpp"
#include "slave.hpp"

namespace footfall::fmu {
namespace {

struct Log {
  std::string text;
  static void sink(void* c, Status, const char* category, const char* m) {
    static_cast<Log*>(c)->text += std::string(category) + ": " + m + "\n";
  }
};

using PlantSlave = Slave<PlantModel>;

std::vector<double> get(PlantSlave& s, PlantVar id) {
  const VariableDef& row = plant_var(id);
  std::vector<double> x(static_cast<std::size_t>(row.elements()));
  EXPECT_EQ(s.get<double>("get", VarType::kFloat64, &row.vr, 1, x.data(), x.size()), Status::kOk)
      << row.name;
  return x;
}

// Every Float64 output of the plant.
std::vector<double> outputs(PlantSlave& s) {
  std::vector<double> all;
  for (const VariableDef& row : kPlantVariables) {
    if (row.causality != Causality::kOutput || row.type != VarType::kFloat64) continue;
    const std::vector<double> x = get(s, row.id);
    all.insert(all.end(), x.begin(), x.end());
  }
  return all;
}

// Joint PD on the encoders towards the stand (the torques change every sample).
void pd_step(PlantSlave& s, int k, double h) {
  const std::vector<double> q = get(s, PlantVar::kQJoint), qd = get(s, PlantVar::kQdJoint);
  std::vector<double> tau(12);
  for (std::size_t j = 0; j < 12; ++j) {
    const double stand = plant_detail::kStand[j];
    tau[j] = 300.0 * (stand - q[j]) - 8.0 * qd[j];
  }
  const std::uint32_t vr = plant_var(PlantVar::kTauJoint).vr;
  ASSERT_EQ(s.set<double>("set", VarType::kFloat64, &vr, 1, tau.data(), 12), Status::kOk);
  ASSERT_EQ(s.do_step("doStep", k * h, h), Status::kOk);
}

std::unique_ptr<PlantSlave> start(bool keep, Log& log) {
  // Logging on with the debug categories off (FMI 3's loggingOn = false silences errors too).
  auto s = std::make_unique<PlantSlave>(3, "plant", FOOTFALL_SOURCE_DIR "/model/urdf", &Log::sink,
                                        &log, true);
  const char* debug[] = {"logEvents", "logCalls"};
  EXPECT_EQ(s->set_debug_logging(false, 2, debug), Status::kOk);
  const std::uint32_t vr = plant_var(PlantVar::kKeepStateHistory).vr;
  EXPECT_EQ(s->set<bool>("set", VarType::kBoolean, &vr, 1, &keep, 1), Status::kOk);
  EXPECT_EQ(s->enter_initialization("enter"), Status::kOk);
  EXPECT_EQ(s->exit_initialization("exit"), Status::kOk) << log.text;
  return s;
}

TEST(PlantStateHistory, OffKeepsNoHistoryRefusesStatesAndGivesTheSameOutputs) {
  Log log_on, log_off;
  auto on = start(true, log_on);
  auto off = start(false, log_off);
  const double h = 1e-3;
  constexpr std::size_t kStride = 12 + 2;
  EXPECT_EQ(on->model().history_size(), 0u);
  for (int k = 0; k < 150; ++k) {
    pd_step(*on, k, h);
    pd_step(*off, k, h);
    ASSERT_EQ(outputs(*on), outputs(*off)) << "k " << k;
    ASSERT_EQ(on->model().history_size(), kStride * static_cast<std::size_t>(k + 1)) << k;
    ASSERT_EQ(off->model().history_size(), 0u) << k;
    if (k == 99) {  // a state of each: the off instance refuses and runs on unchanged
      void* state = nullptr;
      ASSERT_EQ(on->get_state("fmi3GetFMUState", &state), Status::kOk);
      void* none = nullptr;
      EXPECT_EQ(off->get_state("fmi3GetFMUState", &none), Status::kError);
      EXPECT_EQ(none, nullptr);
      EXPECT_NE(log_off.text.find("fmi3GetFMUState: cannot save the state"), std::string::npos)
          << log_off.text;
      EXPECT_NE(log_off.text.find("keep_state_history = false"), std::string::npos) << log_off.text;
      EXPECT_EQ(off->mode(), kModeStep);
      ASSERT_EQ(on->free_state("fmi3FreeFMUState", &state), Status::kOk);
    }
  }
}

// Before exitInitializationMode nothing is configured and there is no history to miss: the
// state of a fresh instance is kept either way.
TEST(PlantStateHistory, AnInstanceNotYetInitializedHasAStateEitherWay) {
  Log log;
  PlantSlave s(3, "plant", FOOTFALL_SOURCE_DIR "/model/urdf", &Log::sink, &log, false);
  const std::uint32_t vr = plant_var(PlantVar::kKeepStateHistory).vr;
  const bool keep = false;
  ASSERT_EQ(s.set<bool>("set", VarType::kBoolean, &vr, 1, &keep, 1), Status::kOk);
  void* state = nullptr;
  ASSERT_EQ(s.get_state("fmi3GetFMUState", &state), Status::kOk) << log.text;
  ASSERT_EQ(s.set_state("fmi3SetFMUState", state), Status::kOk) << log.text;
  ASSERT_EQ(s.free_state("fmi3FreeFMUState", &state), Status::kOk);
}

}  // namespace
}  // namespace footfall::fmu
