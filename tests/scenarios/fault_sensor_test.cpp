// Sensor dropouts and NaN bursts between the sensors and the estimator.
//  - Recovery (replay): the estimator's recorded inputs of a fault-free timed trot are fed to
//    a copy of the estimator with a burst of N refused samples at many places; after the
//    burst its contact detection s_hat and FSM mode must agree again with the fault-free
//    estimator's within kRecoveryBound samples (and stay so). Measured numbers are printed.
//  - Closed loop: bursts from SimulationConfig::faults are refused sample for sample, the
//    estimator bridges each gap once, the robot does not fall, detection accuracy stays
//    within a point of the fault-free run, the run before the first burst is bit-identical to
//    the fault-free one, and a faulted run (seeded random bursts) is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>

#include "footfall/fmu/sensor_estimator.hpp"
#include "footfall/model/robot_description.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {
namespace {

namespace fe = footfall::estimator;
namespace fm = footfall::model;

// The bound stated for the recovery: after a burst of up to 100 refused samples, s_hat and
// the FSM mode of every leg agree with the fault-free estimator again within this many
// samples (measured maximum: see the printed table; README / report).
constexpr int kRecoveryBound = 80;
constexpr int kHorizon = 400;  // samples checked after each burst

SimulationConfig trot(double duration) {
  SimulationConfig c;
  c.name = "fault-trot";
  c.duration = duration;
  c.settle = 1.0;
  c.controller.gait.t0_s = 0.2;
  return c;
}

fmu::SensorSample nan_sample(const fmu::SensorSample& s) {
  fmu::SensorSample b = s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  b.quat_WB.setConstant(nan);
  b.w_B.setConstant(nan);
  b.p_WB.setConstant(nan);
  b.v_WB.setConstant(nan);
  b.q_joint.setConstant(nan);
  b.qd_joint.setConstant(nan);
  b.tau_joint.setConstant(nan);
  return b;
}

TEST(SensorFaults, DetectionRecoversWithinTheBoundAfterABurst) {
  SimulationConfig cfg = trot(4.0);
  cfg.record_trace = false;
  cfg.record_estimator_inputs = true;
  const SimulationResult rec = run_simulation(cfg);
  ASSERT_TRUE(rec.complete);
  const size_t n = rec.estimator_inputs.size();
  ASSERT_EQ(n, 4001u);

  fe::EstimatorParams params = cfg.estimator;
  params.fsm.start_in_stance = true;
  const fm::RobotDescription robot =
      fm::apply_mismatch(fm::load_quadruped(fm::embedded_cheetah3_urdf(), cfg.legs), cfg.mismatch);
  fmu::InProcessEstimator clean(robot, params);

  const std::vector<int> lengths = {1, 5, 10, 20, 50, 100};
  std::vector<int> starts;
  for (int k = 1000; k + 100 + kHorizon < static_cast<int>(n); k += 37) starts.push_back(k);
  std::map<int, fmu::InProcessEstimator> snapshots;
  std::vector<std::array<bool, 4>> s_hat(n);
  std::vector<std::array<fe::LegMode, 4>> mode(n);
  std::vector<std::array<double, 4>> f_z(n);
  size_t next_start = 0;
  for (size_t k = 0; k < n; ++k) {
    if (next_start < starts.size() && static_cast<size_t>(starts[next_start]) == k)
      snapshots.emplace(starts[next_start++], clean);
    const auto& out = clean.update(static_cast<double>(k) * cfg.dt, rec.estimator_inputs[k]);
    ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
    for (int l = 0; l < 4; ++l) {
      s_hat[k][l] = out.legs[l].s_hat;
      mode[k][l] = out.legs[l].mode;
      f_z[k][l] = out.legs[l].f_hat_W.z();
    }
  }

  std::printf("recovery after a burst of N refused samples (%zu burst positions, t = 1.0 .. %.1f s):\n",
              starts.size(), (starts.back() + 0.0) * cfg.dt);
  std::printf("   N   max [samples]   mean   bursts with any mismatch   peak |df_z| after [N]"
              "   clean moved during [N]\n");
  int worst = 0;
  for (const int len : lengths) {
    int max_r = 0, with_mismatch = 0;
    double sum_r = 0, peak_df = 0, peak_moved = 0, sum_df = 0, sum_moved = 0;
    for (const int k0 : starts) {
      fmu::InProcessEstimator dirty = snapshots.at(k0);
      const fe::EstimatorOutput held = dirty.output();
      for (int k = k0; k < k0 + len; ++k) {
        const auto& out = dirty.update(k * cfg.dt, nan_sample(rec.estimator_inputs[k]));
        ASSERT_EQ(out.status, fe::UpdateStatus::kRejectedNonFinite);
        for (int l = 0; l < 4; ++l) {  // held: nothing moves on garbage
          ASSERT_EQ(out.legs[l].s_hat, held.legs[l].s_hat);
          ASSERT_EQ(out.legs[l].mode, held.legs[l].mode);
          ASSERT_EQ(out.legs[l].p_contact, held.legs[l].p_contact);
        }
      }
      const int end = k0 + len;
      // How far the fault-free force moved while the faulted estimator held its own.
      double moved = 0;
      for (int k = k0; k <= end; ++k)
        for (int l = 0; l < 4; ++l) moved = std::max(moved, std::abs(f_z[k][l] - f_z[k0 - 1][l]));
      int last_mismatch = -1;
      double df = 0;
      for (int k = end; k < end + kHorizon; ++k) {
        const auto& out = dirty.update(k * cfg.dt, rec.estimator_inputs[k]);
        ASSERT_EQ(out.status, fe::UpdateStatus::kOk);
        if (k == end) {
          ASSERT_TRUE(out.resynced);
        }
        for (int l = 0; l < 4; ++l) {
          if (out.legs[l].s_hat != s_hat[k][l] || out.legs[l].mode != mode[k][l]) last_mismatch = k;
          df = std::max(df, std::abs(out.legs[l].f_hat_W.z() - f_z[k][l]));
        }
      }
      peak_df = std::max(peak_df, df);
      peak_moved = std::max(peak_moved, moved);
      sum_df += df;
      sum_moved += moved;
      const int r = last_mismatch < 0 ? 0 : last_mismatch - end + 1;
      EXPECT_LE(r, kRecoveryBound) << "burst of " << len << " at sample " << k0;
      max_r = std::max(max_r, r);
      sum_r += r;
      with_mismatch += r > 0;
    }
    std::printf("%4d   %13d   %5.1f   %7d / %zu %14.1f (mean %5.1f) %12.1f (mean %5.1f)\n", len,
                max_r, sum_r / starts.size(), with_mismatch, starts.size(), peak_df,
                sum_df / starts.size(), peak_moved, sum_moved / starts.size());
    // The gap is bridged, not just held: the force after the burst is on average clearly
    // closer to the fault-free one than the fault-free one moved during the burst (holding
    // the last estimate leaves about 0.9 of that), and in the worst case not further.
    EXPECT_LT(sum_df, 0.85 * sum_moved) << "N = " << len;
    EXPECT_LE(peak_df, peak_moved) << "N = " << len;
    worst = std::max(worst, max_r);
  }
  std::printf("bound: %d samples; worst measured: %d samples\n", kRecoveryBound, worst);
}

TEST(SensorFaults, ClosedLoopRefusesEveryCorruptedSampleAndKeepsWalking) {
  SimulationConfig cfg = trot(2.4);
  auto burst = [](double t, int n, fm::SensorFaultKind kind, unsigned groups) {
    fm::SensorFaultEvent e;
    e.t_start_s = t;
    e.samples = n;
    e.kind = kind;
    e.groups = groups;
    return e;
  };
  cfg.faults.sensors.events = {burst(1.3, 10, fm::SensorFaultKind::kDropout, fm::kSensorAll),
                               burst(1.6, 20, fm::SensorFaultKind::kNanBurst, fm::kSensorAll),
                               burst(1.9, 5, fm::SensorFaultKind::kDropout, fm::kSensorEncoders),
                               burst(2.1, 8, fm::SensorFaultKind::kNanBurst, fm::kSensorTorque)};
  const SimulationResult r = run_simulation(cfg);
  ASSERT_TRUE(r.complete) << r.stop_reason;
  EXPECT_FALSE(r.locomotion.fell);
  EXPECT_EQ(r.sensor_faulted_samples, 43);
  EXPECT_EQ(r.estimator_rejected, 43);
  EXPECT_EQ(r.estimator_resyncs, 4);
  for (const Sample& s : r.trace) {
    const long k = std::lround(s.t / cfg.dt);
    const bool in = (k >= 1300 && k < 1310) || (k >= 1600 && k < 1620) || (k >= 1900 && k < 1905) ||
                    (k >= 2100 && k < 2108);
    ASSERT_EQ(s.sensor_fault, in) << k;
    ASSERT_EQ(s.estimator_status != fe::UpdateStatus::kOk, in) << k;
  }

  SimulationConfig clean_cfg = cfg;
  clean_cfg.faults = {};
  const SimulationResult clean = run_simulation(clean_cfg);
  ASSERT_TRUE(clean.complete);
  // Bit-identical before the first burst: the faults do not touch the sensors' noise.
  SimulationResult a = r, b = clean;
  a.trace.resize(1300);
  b.trace.resize(1300);
  std::string where;
  EXPECT_TRUE(traces_identical(a, b, &where)) << where;
  std::printf("closed loop, 43 corrupted samples in 4 bursts: accuracy %.2f %% (fault-free %.2f %%)\n",
              100 * r.detection.accuracy, 100 * clean.detection.accuracy);
  EXPECT_NEAR(r.detection.accuracy, clean.detection.accuracy, 0.01);
}

TEST(SensorFaults, SeededRandomBurstsInEventModeAreDeterministicAndSurvivable) {
  SimulationConfig cfg = trot(2.5);
  cfg.controller.mode = control::ControlMode::kEventBased;
  cfg.faults.sensors.burst_rate_hz = 5.0;
  cfg.faults.sensors.burst_max_samples = 25;
  cfg.faults.sensors.t_begin_s = 1.0;
  cfg.faults.sensors.seed = 7;
  const fm::SensorFaultInjector schedule(cfg.faults.sensors, cfg.dt, 2501);
  ASSERT_GE(schedule.schedule().size(), 4u);
  const SimulationResult r = run_simulation(cfg);
  ASSERT_TRUE(r.complete) << r.stop_reason;
  EXPECT_FALSE(r.locomotion.fell);
  EXPECT_EQ(r.sensor_faulted_samples, schedule.scheduled_samples());
  EXPECT_EQ(r.estimator_rejected, r.sensor_faulted_samples);
  const SimulationResult again = run_simulation(cfg);
  std::string where;
  EXPECT_TRUE(traces_identical(r, again, &where)) << where;
  // Another fault seed: another schedule.
  fm::SensorFaultParams other = cfg.faults.sensors;
  other.seed = 8;
  const fm::SensorFaultInjector schedule8(other, cfg.dt, 2501);
  EXPECT_NE(schedule8.schedule().front().begin, schedule.schedule().front().begin);
  std::printf("event mode, %zu random bursts (%ld samples): accuracy %.2f %%, no fall\n",
              schedule.schedule().size(), r.sensor_faulted_samples, 100 * r.detection.accuracy);
}

}  // namespace
}  // namespace footfall::scenarios
