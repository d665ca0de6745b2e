// The same synthetic sensor sequence through the in-process path (RigidBodyTerms +
// Estimator) and through each FMU via the importer gives bit-identical outputs at every tick;
// several instances are independent, also when stepped from different threads.
#include <gtest/gtest.h>

#include <sstream>
#include <thread>

#include "fmu_test_util.hpp"

namespace footfall::fmu {
namespace {

constexpr double kDt = 1e-3;
constexpr int kTicks = 2000;

estimator::EstimatorParams params_for(int variant) {
  estimator::EstimatorParams p;
  if (variant == 1) {
    p.observer.kind = estimator::ObserverKind::kContinuous;
    p.fsm.start_in_stance = true;
    p.hysteresis.on_level = 0.55;
    p.fsm.t_delay_s = 0.02;
  }
  return p;
}

class Equivalence : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(Equivalence, FmuMatchesInProcessBitForBit) {
  const auto [version, variant] = GetParam();
  const auto robot = test::cheetah();
  const estimator::EstimatorParams p = params_for(variant);
  InProcessEstimator direct(robot, p);
  test::LogCapture log;
  FmuEstimator fmu(test::fmu_path(version), p, 9.81, "cheetah3.urdf", log.handler());
  int transitions = 0, stance_ticks = 0, rejected = 0;
  for (int k = 0; k < kTicks; ++k) {
    SensorSample s = test::synthetic_sample(k);
    if (k == 777) s.qd_joint(4) = std::numeric_limits<double>::quiet_NaN();  // a refused sample
    const auto& a = direct.update(k * kDt, s);
    const auto& b = fmu.update(k * kDt, s);
    test::expect_identical(a, b, k, "fmu vs in-process");
    if (HasFatalFailure()) return;
    ASSERT_EQ(a.time_s, b.time_s) << k;
    transitions += a.transitions;
    stance_ticks += a.legs[0].s_hat ? 1 : 0;
    rejected += a.status != estimator::UpdateStatus::kOk ? 1 : 0;
  }
  EXPECT_EQ(direct.output().accepted, fmu.output().accepted);
  EXPECT_EQ(direct.output().rejected, fmu.output().rejected);
  // The sequence exercises the estimator: contacts come and go, the FSM moves.
  EXPECT_GT(transitions, 20);
  EXPECT_GT(stance_ticks, 100);
  EXPECT_LT(stance_ticks, kTicks - 100);
  EXPECT_EQ(rejected, 1);
  EXPECT_FALSE(log.contains("", kFmiError)) << log.all();
}

INSTANTIATE_TEST_SUITE_P(Fmi, Equivalence,
                         ::testing::Combine(::testing::Values(2, 3), ::testing::Values(0, 1)),
                         [](const auto& info) {
                           std::ostringstream os;
                           os << "fmi" << std::get<0>(info.param) << "_params"
                              << std::get<1>(info.param);
                           return os.str();
                         });

class Independence : public ::testing::TestWithParam<int> {};

TEST_P(Independence, InterleavedAndThreadedInstancesMatchSoloRuns) {
  const int version = GetParam();
  auto shared = std::make_shared<const Fmu>(test::fmu_path(version));
  estimator::EstimatorParams p1, p2 = params_for(1);
  // Solo references.
  std::vector<estimator::EstimatorOutput> ref1, ref2;
  {
    FmuEstimator a(shared, p1, 9.81, "cheetah3.urdf", {}, "solo1");
    FmuEstimator b(shared, p2, 9.81, "cheetah3.urdf", {}, "solo2");
    for (int k = 0; k < 600; ++k) ref1.push_back(a.update(k * kDt, test::synthetic_sample(k, kDt, 0.0)));
    for (int k = 0; k < 600; ++k) ref2.push_back(b.update(k * kDt, test::synthetic_sample(k, kDt, 1.0)));
  }
  // Interleaved in one thread.
  {
    FmuEstimator a(shared, p1, 9.81, "cheetah3.urdf", {}, "i1");
    FmuEstimator b(shared, p2, 9.81, "cheetah3.urdf", {}, "i2");
    for (int k = 0; k < 600; ++k) {
      test::expect_identical(ref1[k], a.update(k * kDt, test::synthetic_sample(k, kDt, 0.0)), k, "i1");
      test::expect_identical(ref2[k], b.update(k * kDt, test::synthetic_sample(k, kDt, 1.0)), k, "i2");
      if (HasFatalFailure()) return;
    }
  }
  // Two threads, one instance each (instantiated in the threads too).
  std::vector<estimator::EstimatorOutput> out1, out2;
  std::thread t1([&] {
    FmuEstimator a(shared, p1, 9.81, "cheetah3.urdf", {}, "t1");
    for (int k = 0; k < 600; ++k) out1.push_back(a.update(k * kDt, test::synthetic_sample(k, kDt, 0.0)));
  });
  std::thread t2([&] {
    FmuEstimator b(shared, p2, 9.81, "cheetah3.urdf", {}, "t2");
    for (int k = 0; k < 600; ++k) out2.push_back(b.update(k * kDt, test::synthetic_sample(k, kDt, 1.0)));
  });
  t1.join();
  t2.join();
  ASSERT_EQ(out1.size(), 600u);
  ASSERT_EQ(out2.size(), 600u);
  for (int k = 0; k < 600; ++k) {
    test::expect_identical(ref1[k], out1[k], k, "thread 1");
    test::expect_identical(ref2[k], out2[k], k, "thread 2");
    if (HasFatalFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Fmi, Independence, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

TEST(FmuEstimator, SampleTimesMustFollowTheFixedStep) {
  FmuEstimator fmu(test::fmu_path(3), {});
  fmu.update(0.0, test::synthetic_sample(0));
  try {
    fmu.update(2 * kDt, test::synthetic_sample(2));
    FAIL();
  } catch (const FmuError& e) {
    EXPECT_NE(std::string(e.what()).find("is not the next sample time"), std::string::npos);
  }
}

}  // namespace
}  // namespace footfall::fmu
