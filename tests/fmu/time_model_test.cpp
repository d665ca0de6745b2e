// The FMU follows the standard co-simulation time model, driven the way standard importers
// drive it (not through footfall's own FmuEstimator):
//  * FMI 2.0 section 4.2.1 / FMI 3.0 section 4.2.1: inputs set at the communication point t
//    are u(t); outputs read at t are y(t); doStep(t, h) advances to t + h. An importer feeding
//    time-stamped data (fmusim's input file, FMPy's input=, a Simulink or Modelica master)
//    sets the sample of time t, reads, then calls doStep(t, h). The outputs are declared
//    direct feedthrough in ModelStructure (model_description_test.cpp).
//  * Communication points are accumulated by the importer as t += h (the next point is the
//    previous one plus the step size, FMI 3.0 section 4.2.1), so they drift from t0 + k h by
//    rounding; the FMU must accept them for long runs and large t0.
// The reference is the in-process estimator (InProcessEstimator) fed the same samples at
// t0 + k dt: the FMU's outputs at every communication point must be bit-identical to it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fmu_test_util.hpp"
#include "footfall/fmu/footfall_fmi2.h"
#include "footfall/fmu/footfall_fmi3.h"

namespace footfall::fmu {
namespace {

constexpr double kDt = 1e-3;

// An importer's view of the FMU: rows by name, element-wise for FMI 2 ("q_joint[3]"), whole
// arrays for FMI 3, as a tool reading modelDescription.xml resolves them.
class Importer {
 public:
  Importer(std::shared_ptr<const Fmu> fmu, test::LogCapture& log)
      : in_(fmu, "importer", log.handler()), version_(fmu->description().fmi_version) {}
  FmuInstance& instance() { return in_; }

  std::vector<std::uint32_t> vrs(const std::string& name, int n) const {
    if (version_ == 3 || n == 1) return {in_.vr(name)};
    std::vector<std::uint32_t> v;
    for (int i = 0; i < n; ++i) v.push_back(in_.vr(name + "[" + std::to_string(i) + "]"));
    return v;
  }
  int set(const std::string& name, const double* x, int n) {
    const auto v = vrs(name, n);
    return in_.set_float64(v.data(), v.size(), x, static_cast<std::size_t>(n));
  }
  void set_sample(const SensorSample& s) {
    ASSERT_EQ(set("q_joint", s.q_joint.data(), 12), kFmiOk);
    ASSERT_EQ(set("qd_joint", s.qd_joint.data(), 12), kFmiOk);
    ASSERT_EQ(set("tau_joint", s.tau_joint.data(), 12), kFmiOk);
    ASSERT_EQ(set("quat_WB", s.quat_WB.data(), 4), kFmiOk);
    ASSERT_EQ(set("w_B", s.w_B.data(), 3), kFmiOk);
    ASSERT_EQ(set("p_WB", s.p_WB.data(), 3), kFmiOk);
    ASSERT_EQ(set("v_WB", s.v_WB.data(), 3), kFmiOk);
    ASSERT_EQ(set("phi", s.phi.data(), 4), kFmiOk);
    const auto v = vrs("s_phi", 4);
    ASSERT_EQ(in_.set_bool(v.data(), v.size(), s.s_phi.data(), 4), kFmiOk);
  }
  // The outputs an importer records, as an EstimatorOutput for test::expect_identical.
  estimator::EstimatorOutput get_outputs() {
    estimator::EstimatorOutput o;
    o.tau_d = Eigen::VectorXd::Zero(18);
    double p[5][4], f[12];
    const char* rows[5] = {"p_contact", "p_phase", "p_height", "p_force", "sigma_min_J"};
    for (int r = 0; r < 5; ++r) get_f(rows[r], p[r], 4);
    get_f("f_hat_W", f, 12);
    get_f("tau_d", o.tau_d.data(), 18);
    bool b[6][4];
    const char* brows[6] = {"s_hat", "hold_foot", "balance_available", "extend_to_ground",
                            "force_regularized", "force_valid"};
    for (int r = 0; r < 6; ++r) {
      const auto v = vrs(brows[r], 4);
      EXPECT_EQ(in_.get_bool(v.data(), v.size(), b[r], 4), kFmiOk);
    }
    std::int32_t mode[4], st = 0, tr = 0;
    const auto mv = vrs("mode", 4);
    EXPECT_EQ(in_.get_int32(mv.data(), mv.size(), mode, 4), kFmiOk);
    const std::uint32_t sv = in_.vr("estimator_status"), tv = in_.vr("fsm_transitions"),
                        rv = in_.vr("resynced");
    EXPECT_EQ(in_.get_int32(&sv, 1, &st, 1), kFmiOk);
    EXPECT_EQ(in_.get_int32(&tv, 1, &tr, 1), kFmiOk);
    EXPECT_EQ(in_.get_bool(&rv, 1, &o.resynced, 1), kFmiOk);
    o.status = static_cast<estimator::UpdateStatus>(st);
    o.transitions = tr;
    for (int leg = 0; leg < 4; ++leg) {
      auto& l = o.legs[leg];
      l.p_contact = p[0][leg];
      l.p_phase = p[1][leg];
      l.p_height = p[2][leg];
      l.p_force = p[3][leg];
      l.sigma_min_J_m = p[4][leg];
      // FMI 2 scalars f_hat_W[leg,axis] are resolved by name: row-major, like FMI 3's array.
      l.f_hat_W = Eigen::Vector3d(f[3 * leg], f[3 * leg + 1], f[3 * leg + 2]);
      l.s_hat = b[0][leg];
      l.hold_foot = b[1][leg];
      l.balance_available = b[2][leg];
      l.extend_to_ground = b[3][leg];
      l.force_regularized = b[4][leg];
      l.force_valid = b[5][leg];
      l.mode = static_cast<estimator::LegMode>(mode[leg]);
    }
    return o;
  }
  double time() {
    const std::uint32_t t = in_.vr("time");
    double v = NAN;
    EXPECT_EQ(in_.get_float64(&t, 1, &v, 1), kFmiOk);
    return v;
  }

 private:
  void get_f(const std::string& name, double* x, int n) {
    if (name == "f_hat_W" && version_ == 2) {
      std::vector<std::uint32_t> v;
      for (int i = 0; i < n; ++i)
        v.push_back(in_.vr("f_hat_W[" + std::to_string(i / 3) + "," + std::to_string(i % 3) + "]"));
      EXPECT_EQ(in_.get_float64(v.data(), v.size(), x, static_cast<std::size_t>(n)), kFmiOk);
      return;
    }
    const auto v = vrs(name, n);
    EXPECT_EQ(in_.get_float64(v.data(), v.size(), x, static_cast<std::size_t>(n)), kFmiOk);
  }
  FmuInstance in_;
  int version_;
};

class TimeModel : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { fmu_ = std::make_shared<const Fmu>(test::fmu_path(GetParam())); }
  void run_importer(Importer& imp, double t0, int ticks, bool meddle);
  std::shared_ptr<const Fmu> fmu_;
  test::LogCapture log_;
  model::RobotDescription robot_ = test::cheetah();
};

// The importer's loop: set u(t), read y(t), doStep(t, h), t += h. Also, in `meddle` mode,
// what masters do besides: read the outputs right after doStep (computed from the held
// inputs, e.g. a recorder sampling at t + h), and set wrong inputs at t, read, then set the
// right ones (an iterating master); the final outputs at every point must still be those of
// the in-process estimator, because the FMU redoes a sample whose inputs were set again.
void TimeModel::run_importer(Importer& imp, double t0, int ticks, bool meddle) {
  InProcessEstimator ref(robot_, {});
  FmuInstance& in = imp.instance();
  ASSERT_EQ(in.enter_initialization(t0), kFmiOk);
  imp.set_sample(test::synthetic_sample(meddle ? 500 : 0));  // meddle: replaced at t0 below
  ASSERT_EQ(in.exit_initialization(), kFmiOk);
  double t = t0;
  for (int k = 0; k < ticks; ++k) {
    if (meddle && k % 7 == 3) {
      imp.set_sample(test::synthetic_sample(k + 40));
      (void)imp.get_outputs();
    }
    if (k > 0 || meddle) imp.set_sample(test::synthetic_sample(k));
    const auto expected = ref.update(t0 + k * kDt, test::synthetic_sample(k));
    test::expect_identical(expected, imp.get_outputs(), k, meddle ? "meddling importer" : "importer");
    if (::testing::Test::HasFatalFailure()) return;
    ASSERT_EQ(in.do_step(t, kDt), kFmiOk) << log_.all();
    t += kDt;
    if (meddle && k % 5 == 0) (void)imp.get_outputs();  // a recorder at t + h
  }
  EXPECT_EQ(imp.time(), t);
}

TEST_P(TimeModel, ImporterOrderGivesTheInProcessEstimateAtEveryPoint) {
  Importer imp(fmu_, log_);
  run_importer(imp, 0.0, 1500, false);
}

TEST_P(TimeModel, ImporterOrderFromALargeStartTime) {
  Importer imp(fmu_, log_);
  run_importer(imp, 1e5, 1500, false);
}

TEST_P(TimeModel, OutputsReadEarlyOrInputsSetTwiceAreRedoneExactly) {
  Importer imp(fmu_, log_);
  run_importer(imp, 0.0, 1500, true);
}

// t += h from several start times (the old check against t0 + k dt within 1e-6 dt refused a
// run from 1.7e9 s after 2 steps and from 0 after about 334,000): no refusal, and a point that
// is off by more than the tolerance is still refused.
TEST_P(TimeModel, AccumulatedCommunicationPointsAreAccepted) {
  for (const double t0 : {0.0, 0.1, 1e5, 1.7e9}) {
    FmuInstance in(fmu_, "accumulate", log_.handler());
    ASSERT_EQ(in.enter_initialization(t0), kFmiOk);
    ASSERT_EQ(in.exit_initialization(), kFmiOk);
    double t = t0;
    for (int k = 0; k < 5000; ++k) {
      ASSERT_EQ(in.do_step(t, kDt), kFmiOk) << "t0 = " << t0 << ", step " << k << "\n"
                                            << log_.all();
      t += kDt;
    }
    log_.clear();
    EXPECT_EQ(in.do_step(t + 0.5 * kDt, kDt), kFmiError);
    EXPECT_TRUE(log_.contains("is not the FMU's current time", kFmiError)) << log_.all();
    EXPECT_EQ(in.do_step(t, kDt), kFmiOk) << log_.all();  // the refusal changed nothing
  }
}

// 10^6 steps of t += h from 0 (1000 s; the old check failed after about 334,000). Excluded
// from the valgrind and sanitizer runs (.ci/valgrind.sh, .ci/run) for time: it exercises the
// same code as the 5,000-step runs above, only longer.
TEST_P(TimeModel, LongRunOfAMillionAccumulatedSteps) {
  FmuInstance in(fmu_, "million", log_.handler());
  ASSERT_EQ(in.enter_initialization(0.0), kFmiOk);
  ASSERT_EQ(in.exit_initialization(), kFmiOk);
  double t = 0.0;
  for (int k = 0; k < 1000000; ++k) {
    if (in.do_step(t, kDt) != kFmiOk) {
      FAIL() << "step " << k << " at t = " << t << " refused:\n" << log_.all();
    }
    t += kDt;
  }
  EXPECT_GT(std::abs(t - 1000.0), 0.0) << "the accumulated time should have drifted from k h";
}

// FMI 2.0 fmi2SetupExperiment / FMI 3.0 fmi3EnterInitializationMode: with stopTimeDefined,
// computing past stopTime is an Error (as Reference-FMUs' own FMUs do).
TEST_P(TimeModel, DoStepPastADefinedStopTimeIsAnError) {
  FmuInstance in(fmu_, "stop", log_.handler());
  const double stop = 10 * kDt;
  if (GetParam() == 2) {
    auto* setup = reinterpret_cast<fmi2SetupExperimentTYPE*>(fmu_->symbol("fmi2SetupExperiment"));
    auto* enter =
        reinterpret_cast<fmi2EnterInitializationModeTYPE*>(fmu_->symbol("fmi2EnterInitializationMode"));
    ASSERT_EQ(setup(in.handle(), fmi2False, 0.0, 0.0, fmi2True, -1.0), fmi2Error);  // before start
    ASSERT_EQ(setup(in.handle(), fmi2False, 0.0, 0.0, fmi2True, stop), fmi2OK);
    ASSERT_EQ(enter(in.handle()), fmi2OK);
  } else {
    auto* enter =
        reinterpret_cast<fmi3EnterInitializationModeTYPE*>(fmu_->symbol("fmi3EnterInitializationMode"));
    ASSERT_EQ(enter(in.handle(), false, 0.0, 0.0, true, stop), fmi3OK);
  }
  ASSERT_EQ(in.exit_initialization(), kFmiOk);
  double t = 0.0;
  for (int k = 0; k < 10; ++k, t += kDt) ASSERT_EQ(in.do_step(t, kDt), kFmiOk) << log_.all();
  log_.clear();
  EXPECT_EQ(in.do_step(t, kDt), kFmiError);
  EXPECT_TRUE(log_.contains("would go past the stopTime", kFmiError)) << log_.all();
}

INSTANTIATE_TEST_SUITE_P(Fmi, TimeModel, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace footfall::fmu
