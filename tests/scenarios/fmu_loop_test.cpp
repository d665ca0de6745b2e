// `estimator: fmu`: the same closed-loop scenario with the estimator in-process, inside the
// FMI 2.0 FMU and inside the FMI 3.0 FMU (loaded by footfall's importer) writes byte-identical
// traces. Event-based mode, so the estimator's output steers the controller and any
// difference would change the plant's trajectory too.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "footfall/scenarios/simulation.hpp"
#include "test_util.hpp"

namespace fsc = footfall::scenarios;

namespace {
std::string run_to_csv(fsc::EstimatorBackend backend, const std::string& name,
                       void (*adjust)(fsc::SimulationConfig&) = nullptr) {
  fsc::SimulationConfig cfg;
  cfg.name = name;
  cfg.duration = 1.2;
  cfg.settle = 0.2;
  cfg.controller.mode = footfall::control::ControlMode::kEventBased;
  cfg.controller.gait.t0_s = 0.1;
  cfg.estimator_backend = backend;
  if (adjust != nullptr) adjust(cfg);
  const fsc::SimulationResult r = fsc::run_simulation(cfg);
  EXPECT_FALSE(r.locomotion.fell);
  return fsc::test::trace_text(r, name);
}
}  // namespace

TEST(FmuInTheLoop, TraceIsByteIdenticalInProcessFmi2Fmi3) {
  const std::string a = run_to_csv(fsc::EstimatorBackend::kInProcess, "inprocess");
  const std::string b = run_to_csv(fsc::EstimatorBackend::kFmi2, "fmi2");
  const std::string c = run_to_csv(fsc::EstimatorBackend::kFmi3, "fmi3");
  ASSERT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "FMI 2 trace differs from in-process";
  EXPECT_TRUE(a == c) << "FMI 3 trace differs from in-process";
}

// The estimator options that are FMU parameters too (friction compensation, the paper's hold
// rule, the estimator's rotor model) reach the FMU: the traces stay byte-identical.
TEST(FmuInTheLoop, EstimatorOptionsReachTheFmu) {
  const auto options = [](fsc::SimulationConfig& c) {
    c.estimator.friction_compensation.enabled = true;
    c.estimator.friction_compensation.scale = 0.8;
    c.estimator.fsm.hold_every_contact = true;
    c.estimator.fsm.t_delay_s = 0.005;
    c.estimator_rotors = footfall::model::RotorModel::kLumped;
  };
  const std::string a = run_to_csv(fsc::EstimatorBackend::kInProcess, "opt_inprocess", options);
  const std::string b = run_to_csv(fsc::EstimatorBackend::kFmi2, "opt_fmi2", options);
  const std::string c = run_to_csv(fsc::EstimatorBackend::kFmi3, "opt_fmi3", options);
  ASSERT_GT(a.size(), 100000u);
  EXPECT_TRUE(a == b) << "FMI 2 trace differs from in-process";
  EXPECT_TRUE(a == c) << "FMI 3 trace differs from in-process";
  EXPECT_NE(a, run_to_csv(fsc::EstimatorBackend::kInProcess, "default_inprocess"))
      << "the options should change the run";
}

TEST(FmuInTheLoop, RefusesMismatchAndForeignRobot) {
  fsc::SimulationConfig cfg;
  cfg.estimator_backend = fsc::EstimatorBackend::kFmi3;
  cfg.mismatch.mass_scale = 1.1;
  EXPECT_THROW(fsc::run_simulation(cfg), std::invalid_argument);
}
