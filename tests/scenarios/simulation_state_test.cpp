// The closed loop stepped, saved and restored (simulation.hpp Simulation; unit.hpp, master.hpp):
//  - a run advanced in pieces is the run in one piece, bit for bit (the master's calls are the
//    same: run(m) then run(n) is run(n));
//  - a state saved at sample m and restored, into the same simulation or a fresh one built from
//    the same config, gives the rest of the run again bit for bit: the whole trace (every
//    column at %.17g), the estimator's inputs, the metrics and the integrator's counters. The
//    runs include what carries state across samples: CVODE's multistep history (the plant's
//    snapshot replays it, model/plant.hpp), the Kalman trunk-state filter, the estimator's
//    FSM and observers, the controller's gait and QP, seeded sensor noise and random sensor
//    fault bursts after the save point, the plant and estimator inside their FMUs (FMI
//    Get/Set/Serialize FMUState), and a third-party estimator FMU in the slot (the test
//    pass-through with a lag: its history is its state, saved by the FMI calls);
//  - keeping the history for saves does not change the run (the trace equals run_simulation's);
//  - refusals name what is wrong: a simulation built without savable, a run that has ended, a
//    controller FMU in the slot whose modelDescription.xml does not declare
//    canGetAndSetFMUState (FMI 2.0.4 section 2.1.8, FMI 3.0 section 2.3.6: without it the
//    importer must not call the state functions).
// Outside fact: none beyond the determinism contract itself; the reference each run is compared
// with is run_simulation, the loop every other test and the suite check.
#include <gtest/gtest.h>

#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "test_util.hpp"

namespace fsc = footfall::scenarios;

namespace {

fsc::SimulationConfig trot(double duration) {
  fsc::SimulationConfig cfg = fsc::test::short_trot(duration);
  // Random sensor bursts from 0.7 s on: the injector's schedule runs across the save point.
  cfg.faults.sensors.burst_rate_hz = 4.0;
  cfg.faults.sensors.burst_max_samples = 5;
  cfg.faults.sensors.t_begin_s = 0.7;
  return cfg;
}

using footfall::scenarios::test::trace_rows;

// Equal, element by element, or both NaN (a faulted sample's NaN burst).
template <class A>
bool same(const A& x, const A& y) {
  return (x.array() == y.array() || (x.array().isNaN() && y.array().isNaN())).all();
}

void expect_same_run(const fsc::SimulationResult& a, const fsc::SimulationResult& b,
                     const std::string& tag) {
  ASSERT_TRUE(a.complete) << a.stop_reason;
  ASSERT_TRUE(b.complete) << b.stop_reason;
  const std::string ta = fsc::test::trace_text(a, tag + "_a");
  const std::string tb = fsc::test::trace_text(b, tag + "_b");
  ASSERT_GT(ta.size(), 100000u);
  EXPECT_TRUE(trace_rows(ta) == trace_rows(tb)) << tag << ": the traces differ";
  ASSERT_EQ(a.estimator_inputs.size(), b.estimator_inputs.size());
  for (std::size_t k = 0; k < a.estimator_inputs.size(); ++k) {
    const auto &x = a.estimator_inputs[k], &y = b.estimator_inputs[k];
    ASSERT_TRUE(same(x.q_joint, y.q_joint) && same(x.qd_joint, y.qd_joint) &&
                same(x.f_B, y.f_B) && same(x.w_B, y.w_B) && same(x.p_WB, y.p_WB) &&
                same(x.quat_WB, y.quat_WB) && same(x.tau_joint, y.tau_joint))
        << tag << " k " << k;
  }
  EXPECT_EQ(a.true_contact, b.true_contact);
  EXPECT_EQ(a.sensor_faulted_samples, b.sensor_faulted_samples);
  EXPECT_EQ(a.estimator_rejected, b.estimator_rejected);
  EXPECT_EQ(a.integrator.steps, b.integrator.steps);
  EXPECT_EQ(a.integrator.rhs_evals, b.integrator.rhs_evals);
  EXPECT_EQ(a.integrator.jac_evals, b.integrator.jac_evals);
  EXPECT_EQ(a.locomotion.mean_vx, b.locomotion.mean_vx);
  EXPECT_EQ(a.locomotion.max_height_dev, b.locomotion.max_height_dev);
  EXPECT_EQ(a.detection.samples, b.detection.samples);
  EXPECT_EQ(a.detection.accuracy, b.detection.accuracy);
  EXPECT_EQ(a.detection.paper_accuracy, b.detection.paper_accuracy);
  EXPECT_EQ(a.detection.bounces, b.detection.bounces);
}

// run_simulation; then savable: to m, save, to the end; restore, to the end again; a fresh
// simulation restored from the same state, to the end. All four runs equal.
void expect_restores(const fsc::SimulationConfig& cfg, long long m, const std::string& tag) {
  const fsc::SimulationResult reference = fsc::run_simulation(cfg);
  EXPECT_GT(reference.sensor_faulted_samples, 0);  // bursts after the save point

  fsc::Simulation sim(cfg, {.savable = true});
  ASSERT_TRUE(sim.advance_to(m));
  EXPECT_EQ(sim.next_sample(), m + 1);
  const auto state = sim.save();
  EXPECT_FALSE(sim.advance_to(sim.last_sample()));
  const fsc::SimulationResult first = sim.finish();
  expect_same_run(reference, first, tag + "_savable");

  sim.restore(*state);
  EXPECT_EQ(sim.next_sample(), m + 1);
  EXPECT_FALSE(sim.advance_to(sim.last_sample()));
  expect_same_run(reference, sim.finish(), tag + "_restored");

  fsc::Simulation fresh(cfg, {.savable = true});
  fresh.restore(*state);
  EXPECT_FALSE(fresh.advance_to(fresh.last_sample()));
  expect_same_run(reference, fresh.finish(), tag + "_fresh");
}

}  // namespace

TEST(SimulationState, ARunInPiecesIsTheRunInOnePiece) {
  const fsc::SimulationConfig cfg = trot(1.2);
  const fsc::SimulationResult whole = fsc::run_simulation(cfg);
  fsc::Simulation sim(cfg);
  EXPECT_TRUE(sim.advance_to(0));    // sample 0 alone
  EXPECT_TRUE(sim.advance_to(0));    // nothing to do
  EXPECT_TRUE(sim.advance_to(437));
  EXPECT_TRUE(sim.advance_to(900));
  EXPECT_FALSE(sim.advance_to(1000000));  // clipped to the last sample
  EXPECT_TRUE(sim.ended());
  expect_same_run(whole, sim.finish(), "pieces");
}

TEST(SimulationState, RestoreRepeatsTheTimedTrotWithTheKalmanFilter) {
  expect_restores(trot(1.2), 600, "timed_kalman");
}

TEST(SimulationState, RestoreRepeatsTheEventTrot) {
  fsc::SimulationConfig cfg = trot(1.2);
  cfg.controller.mode = footfall::control::ControlMode::kEventBased;
  cfg.trunk_state = fsc::TrunkStateSource::kTruthNoise;
  expect_restores(cfg, 701, "event_truth");
}

TEST(SimulationState, RestoreRepeatsTheRunWithPlantAndEstimatorFmus) {
  fsc::SimulationConfig cfg = trot(1.0);
  cfg.plant_backend = fsc::PlantBackend::kFmi3;
  cfg.estimator_backend = fsc::EstimatorBackend::kFmi3;
  expect_restores(cfg, 500, "fmus3");
  cfg.plant_backend = fsc::PlantBackend::kFmi2;
  cfg.estimator_backend = fsc::EstimatorBackend::kFmi2;
  expect_restores(cfg, 333, "fmus2");
}

// The pass-through estimator FMU with a 25-sample lag: its s_hat is the schedule 25 samples
// ago, a history kept inside the FMU, which reaches the trace through s_hat and the detection
// metrics (the timed controller does not act on it).
TEST(SimulationState, RestoreRepeatsARunWithAThirdPartyEstimatorFmu) {
  for (const int version : {3, 2}) {
    fsc::SimulationConfig cfg = trot(1.0);
    cfg.estimator_backend = fsc::EstimatorBackend::kExternalFmu;
    cfg.fmu_path = version == 2 ? FOOTFALL_PASSTHROUGH_FMU2 : FOOTFALL_PASSTHROUGH_FMU3;
    footfall::fmu::SlotParameter lag;
    lag.name = "lag_samples";
    lag.number = 25;
    cfg.fmu_parameters = {lag};
    expect_restores(cfg, 512, "passthrough" + std::to_string(version));
  }
}

// A robot from another URDF with an arm: the arm's encoders and joint PD carry state too.
TEST(SimulationState, RestoreRepeatsARunOfARobotWithAnArm) {
  const std::string urdf =
      std::string(FOOTFALL_SOURCE_DIR) + "/tests/model/urdf/arm_on_trunk_14kg.urdf";
  fsc::SimulationConfig cfg =
      fsc::parse_scenario("name: arm\nduration: 1\nsettle: 0.2\nrobot: {urdf: " + urdf +
                              "}\ncommand: {v_forward: 0.3}\n",
                          "arm.yaml")
          .config;
  const fsc::SimulationConfig faults = trot(1.0);
  cfg.faults = faults.faults;
  cfg.record_estimator_inputs = true;
  expect_restores(cfg, 450, "arm");
}

TEST(SimulationState, RefusalsNameTheReason) {
  const fsc::SimulationConfig cfg = trot(0.3);
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::logic_error& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  fsc::Simulation plain(cfg);
  plain.advance_to(10);
  EXPECT_NE(message([&] { (void)plain.save(); }).find("without Options::savable"),
            std::string::npos);
  fsc::Simulation sim(cfg, {.savable = true});
  sim.advance_to(10);
  const auto state = sim.save();
  sim.advance_to(sim.last_sample());
  EXPECT_NE(message([&] { (void)sim.save(); }).find("the run has ended"), std::string::npos);
  (void)sim.finish();
  EXPECT_NE(message([&] { sim.advance_to(5); }).find("after finish()"), std::string::npos);
  sim.restore(*state);  // and it goes on
  EXPECT_FALSE(sim.advance_to(sim.last_sample()));

  fsc::SimulationConfig with_fmu = cfg;
  with_fmu.controller_backend = fsc::ControllerBackend::kExternalFmu;
  with_fmu.controller_fmu_path = FOOTFALL_JOINT_PD_FMU3;
  fsc::Simulation slot(with_fmu, {.savable = true});
  slot.advance_to(10);
  EXPECT_EQ(message([&] { (void)slot.save(); }),
            "unit 'controller': the controller slot's FMU '" +
                std::string(FOOTFALL_JOINT_PD_FMU3) +
                "' cannot save its state: its modelDescription.xml does not declare "
                "canGetAndSetFMUState");
  // A state of the loop with footfall's controller does not restore into one with an FMU.
  try {
    slot.restore(*state);
    ADD_FAILURE() << "restored a state without a controller FMU";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unit 'controller': the state is of a unit without a controller FMU");
  }
}
