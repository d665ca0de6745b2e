// The estimator FMU's internal trunk-state Kalman filter (trunk_state_source = 1) is the
// master loop's: the estimator inputs a closed-loop run recorded (timed mode, kalman trunk
// state; IMU, accelerometer, encoders, torques, schedule) replayed through the FMI 2 and FMI 3
// FMUs with the filter switched on, and through the in-process estimator with the same filter,
// give the loop's trunk estimate (trace p_WB_est, v_WB_est) in p_hat_WB / v_hat_WB and the
// loop's contact estimate, bit for bit, at every sample. The outside fact is the master loop's
// own trace; the recorded p_WB, v_WB (the loop's estimate) are sent as zeros, which the
// filter ignores (it keeps only non-finite entries), so matching the trace means the FMU
// computed the estimate itself. In a fault run the loop feeds its filter the finite part of a
// corrupted sample while the importer sends a corrupted sample as all zeros (FMI setters refuse
// NaN), so the two may differ there: fmu/README.md says so.
#include <gtest/gtest.h>

#include <cstring>

#include "footfall/fmu/fmu_estimator.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/compare_observers.hpp"
#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios {
namespace {

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(FmuKalman, InternalFilterReproducesTheLoopsTrunkEstimate) {
  SimulationConfig cfg = paper_scenario_config(control::ControlMode::kTimed);
  cfg.duration = 1.5;
  cfg.settle = 0.5;
  cfg.record_estimator_inputs = true;
  ASSERT_EQ(cfg.trunk_state, TrunkStateSource::kKalman);
  const SimulationResult r = run_simulation(cfg);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.estimator_inputs.size(), r.trace.size());

  // The filter as run_simulation sets it up: dt, the plant's gravity (each foot's radius comes
  // from the robot, in process and inside the FMU); the odometry origin is the true initial
  // trunk position.
  const model::RobotDescription robot =
      model::load_quadruped(model::embedded_cheetah3_urdf(), cfg.legs);
  estimator::StateEstimatorParams se = cfg.state_estimator;
  se.dt = cfg.dt;
  se.gravity = fmu::kDefaultGravity;
  const Eigen::Vector3d p0 = r.trace[0].p_WB;

  fmu::InProcessEstimator direct = loop_estimator(cfg, robot);
  direct.use_trunk_filter(se, p0);
  estimator::EstimatorParams params = cfg.estimator;
  params.fsm.start_in_stance = true;
  fmu::FmuEstimator fmi2(FOOTFALL_FMU2_PATH, params), fmi3(FOOTFALL_FMU3_PATH, params);
  for (fmu::FmuEstimator* f : {&fmi2, &fmi3}) {
    f->set_rotor_model(cfg.estimator_rotors);
    f->use_trunk_filter(se, p0);
  }
  int differ = 0;
  for (std::size_t k = 0; k < r.trace.size() && differ < 5; ++k) {
    const double t = static_cast<double>(k) * cfg.dt;
    // The recorded p_WB, v_WB are the loop's estimate: replaced by zeros, so that only a
    // filter inside the estimator box can give the trace's values.
    fmu::SensorSample s = r.estimator_inputs[k];
    s.p_WB.setZero();
    s.v_WB.setZero();
    const Sample& want = r.trace[k];
    direct.update(t, s);
    fmi2.update(t, s);
    fmi3.update(t, s);
    for (const fmu::SensorEstimator* e : {static_cast<const fmu::SensorEstimator*>(&direct),
                                          static_cast<const fmu::SensorEstimator*>(&fmi2),
                                          static_cast<const fmu::SensorEstimator*>(&fmi3)}) {
      bool ok = true;
      for (int a = 0; a < 3; ++a)
        ok = ok && same(e->trunk_state().p_WB(a), want.p_WB_est(a)) &&
             same(e->trunk_state().v_WB(a), want.v_WB_est(a));
      for (int leg = 0; leg < kNumLegs; ++leg)
        ok = ok && same(e->output().legs[leg].p_contact, want.legs[leg].p_contact) &&
             same(e->output().legs[leg].f_hat_W.z(), want.legs[leg].f_hat_W.z());
      if (!ok) {
        ++differ;
        ADD_FAILURE() << "sample " << k << ": p_hat " << e->trunk_state().p_WB.transpose()
                      << " vs loop " << want.p_WB_est.transpose();
      }
    }
  }
  EXPECT_EQ(differ, 0);
  // The estimate is the filter's, not the truth: it moved away from the true trunk state.
  const Sample& last = r.trace.back();
  EXPECT_GT((last.v_WB_est - last.v_WB).norm(), 0.0);
}

}  // namespace
}  // namespace footfall::scenarios
