// SensorFaultInjector: seeded deterministic schedule; dropouts blank exactly the chosen
// groups; NaN bursts corrupt at least one value of each chosen group and nothing else; the
// sensors' own noise stream is untouched; bad parameters are refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "footfall/model/sensors.hpp"

namespace fm = footfall::model;

namespace {

fm::MeasuredSample some_sample(double t) {
  fm::MeasuredSample m;
  m.t = t;
  for (int j = 0; j < fm::kNumJoints; ++j) {
    m.q[j] = 0.1 * j;
    m.qd[j] = -0.2 * j;
    m.tau[j] = 3.0 + j;
  }
  m.qd_valid = true;
  m.quat_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
  m.w_B = Eigen::Vector3d(0.01, 0.02, 0.03);
  m.p_WB = Eigen::Vector3d(0.1, 0.2, 0.5);
  m.v_WB = Eigen::Vector3d(0.3, 0.0, -0.1);
  return m;
}

template <class V>
int non_finite(const V& v) {
  int n = 0;
  for (int i = 0; i < v.size(); ++i) n += !std::isfinite(v[i]);
  return n;
}

int non_finite_in(const fm::MeasuredSample& m, unsigned group) {
  switch (group) {
    case fm::kSensorEncoders: return non_finite(m.q) + non_finite(m.qd);
    case fm::kSensorTorque: return non_finite(m.tau);
    case fm::kSensorImu: return non_finite(m.quat_WB.coeffs()) + non_finite(m.w_B);
    case fm::kSensorTrunk: return non_finite(m.p_WB) + non_finite(m.v_WB);
  }
  return -1;
}

constexpr unsigned kGroups[] = {fm::kSensorEncoders, fm::kSensorTorque, fm::kSensorImu,
                                fm::kSensorTrunk};

}  // namespace

TEST(SensorFaultInjector, ExplicitEventsCoverExactlyTheirSamples) {
  fm::SensorFaultParams p;
  p.events = {{0.0100, 3, fm::SensorFaultKind::kDropout, fm::kSensorImu},
              {0.0204, 2, fm::SensorFaultKind::kNanBurst, fm::kSensorTorque | fm::kSensorTrunk}};
  fm::SensorFaultInjector inj(p, 1e-3, 100);
  ASSERT_EQ(inj.schedule().size(), 2u);
  EXPECT_EQ(inj.schedule()[0].begin, 10);
  EXPECT_EQ(inj.schedule()[0].end, 13);
  EXPECT_EQ(inj.schedule()[1].begin, 20);  // rounded to the sample grid
  EXPECT_EQ(inj.scheduled_samples(), 5);
  for (long k = 0; k < 100; ++k) {
    fm::MeasuredSample m = some_sample(k * 1e-3);
    const fm::MeasuredSample before = m;
    const bool hit = inj.apply(k, m);
    EXPECT_EQ(hit, (k >= 10 && k < 13) || (k >= 20 && k < 22)) << k;
    EXPECT_EQ(hit, inj.covers(k));
    for (const unsigned g : kGroups) {
      const int bad = non_finite_in(m, g);
      if (k >= 10 && k < 13 && g == fm::kSensorImu) {
        EXPECT_EQ(bad, 7);  // a dropout: every value of the group
      } else if (k >= 20 && k < 22 && (g == fm::kSensorTorque || g == fm::kSensorTrunk)) {
        EXPECT_GE(bad, 1);  // a NaN burst: at least one value of each chosen group
      } else {
        EXPECT_EQ(bad, 0) << "k " << k << " group " << g;
      }
    }
    if (!hit) {
      EXPECT_EQ(m.q, before.q);
      EXPECT_EQ(m.tau, before.tau);
    }
  }
  EXPECT_EQ(inj.corrupted_samples(), 5);
}

TEST(SensorFaultInjector, EncoderDropoutClearsVelocityValidity) {
  fm::SensorFaultParams p;
  p.events = {{0.0, 1, fm::SensorFaultKind::kDropout, fm::kSensorEncoders}};
  fm::SensorFaultInjector inj(p, 1e-3, 10);
  fm::MeasuredSample m = some_sample(0);
  ASSERT_TRUE(inj.apply(0, m));
  EXPECT_FALSE(m.qd_valid);
  EXPECT_EQ(non_finite(m.q), fm::kNumJoints);
  EXPECT_EQ(non_finite(m.qd), fm::kNumJoints);
}

TEST(SensorFaultInjector, RandomScheduleIsSeededAndRespectsItsLimits) {
  fm::SensorFaultParams p;
  p.burst_rate_hz = 5;
  p.burst_min_samples = 3;
  p.burst_max_samples = 12;
  p.t_begin_s = 0.5;
  p.t_end_s = 9.0;
  p.random_groups = fm::kSensorImu | fm::kSensorEncoders;
  p.seed = 42;
  const fm::SensorFaultInjector a(p, 1e-3, 10001), b(p, 1e-3, 10001);
  ASSERT_GT(a.schedule().size(), 20u);  // about 5 per second over 8.5 s
  ASSERT_EQ(a.schedule().size(), b.schedule().size());
  bool dropouts = false, bursts = false;
  for (size_t i = 0; i < a.schedule().size(); ++i) {
    const auto& x = a.schedule()[i];
    const auto& y = b.schedule()[i];
    EXPECT_EQ(x.begin, y.begin);
    EXPECT_EQ(x.end, y.end);
    EXPECT_EQ(x.groups, y.groups);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_GE(x.begin, 500);
    EXPECT_LT(x.begin, 9000);
    EXPECT_GE(x.end - x.begin, 3);
    EXPECT_LE(x.end - x.begin, 12);
    EXPECT_NE(x.groups, 0u);
    EXPECT_EQ(x.groups & ~(fm::kSensorImu | fm::kSensorEncoders), 0u);
    if (i > 0) {
      EXPECT_GE(x.begin, a.schedule()[i - 1].end);  // random bursts do not overlap
    }
    dropouts |= x.kind == fm::SensorFaultKind::kDropout;
    bursts |= x.kind == fm::SensorFaultKind::kNanBurst;
  }
  EXPECT_TRUE(dropouts && bursts);
  p.seed = 43;
  const fm::SensorFaultInjector c(p, 1e-3, 10001);
  EXPECT_NE(c.schedule().front().begin, a.schedule().front().begin);
  // The corrupted values of NaN bursts are deterministic too.
  fm::SensorFaultInjector d(p, 1e-3, 10001), e(p, 1e-3, 10001);
  for (long k = 0; k < 10001; ++k) {
    fm::MeasuredSample m1 = some_sample(k * 1e-3), m2 = m1;
    ASSERT_EQ(d.apply(k, m1), e.apply(k, m2));
    for (int j = 0; j < fm::kNumJoints; ++j) {
      ASSERT_EQ(std::isnan(m1.q[j]), std::isnan(m2.q[j]));
      ASSERT_EQ(std::isinf(m1.q[j]), std::isinf(m2.q[j]));
    }
  }
}

TEST(SensorFaultInjector, TheSensorsNoiseStreamIsUntouched) {
  // The injector works on the measured sample after the fact: the sensors draw the same
  // noise with and without faults (the master loop relies on this: a faulted run is
  // bit-identical to the fault-free one outside its bursts).
  fm::SensorParams sp;
  fm::Sensors clean(sp), faulted(sp);
  fm::SensorFaultParams fp;
  fp.burst_rate_hz = 50;
  fm::SensorFaultInjector inj(fp, sp.dt, 2000);
  fm::TrueSample truth;
  for (long k = 0; k < 2000; ++k) {
    truth.t = k * sp.dt;
    truth.q.setConstant(0.3 + 1e-4 * k);
    const fm::MeasuredSample a = clean.sample(truth);
    fm::MeasuredSample b = faulted.sample(truth);
    if (!inj.apply(k, b)) {
      ASSERT_EQ(a.q, b.q);
      ASSERT_EQ(a.qd, b.qd);
      ASSERT_EQ(a.tau, b.tau);
      ASSERT_EQ(a.w_B, b.w_B);
      ASSERT_EQ(a.p_WB, b.p_WB);
    }
  }
  EXPECT_GT(inj.corrupted_samples(), 100);
}

TEST(SensorFaultInjector, BadParametersAreRefusedByName) {
  auto msg = [](const fm::SensorFaultParams& p) {
    try {
      fm::SensorFaultInjector inj(p, 1e-3, 10);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  fm::SensorFaultParams p;
  p.events = {{0.1, 0, fm::SensorFaultKind::kDropout, fm::kSensorAll}};
  EXPECT_NE(msg(p).find("SensorFaultParams.events[0].samples"), std::string::npos) << msg(p);
  p.events = {{-1.0, 3, fm::SensorFaultKind::kDropout, fm::kSensorAll}};
  EXPECT_NE(msg(p).find("events[0].t_start_s"), std::string::npos);
  p.events = {{0.1, 3, fm::SensorFaultKind::kDropout, 0u}};
  EXPECT_NE(msg(p).find("events[0].groups"), std::string::npos);
  p.events.clear();
  p.burst_rate_hz = std::nan("");
  EXPECT_NE(msg(p).find("burst_rate_hz"), std::string::npos);
  p.burst_rate_hz = 2;
  p.burst_max_samples = 0;
  EXPECT_NE(msg(p).find("burst_max_samples"), std::string::npos);
}
