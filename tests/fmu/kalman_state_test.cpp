// The estimator FMU with its internal trunk-state Kalman filter (trunk_state_source = 1):
//  - it gives the in-process estimator's outputs and trunk estimate bit for bit (the same
//    fmu::TrunkStateFilter code; outside fact: the in-process InProcessEstimator run);
//  - a run restored from a saved FMU state (format 3: the filter's state and leg trusts are
//    part of it) continues bit-identically, in the same and in a fresh instance;
//  - every truncation and single-byte corruption of such a state is refused at
//    DeSerializeFMUState (size, hash and the filter part are checked), the instance unchanged.
// Synthetic sensors (fmu_test_util.hpp) with the accelerometer reading gravity in trunk axes.
#include <gtest/gtest.h>

#include <cstring>
#include <tuple>

#include "fmu_test_util.hpp"

namespace footfall::fmu {
namespace {

constexpr double kDt = 1e-3;
constexpr int kSave = 437;
constexpr int kEnd = 900;

SensorSample sample(int k) {
  SensorSample s = test::synthetic_sample(k);
  const Eigen::Quaterniond R(s.quat_WB(0), s.quat_WB(1), s.quat_WB(2), s.quat_WB(3));
  s.f_B = R.inverse() * Eigen::Vector3d(0.0, 0.0, 9.81);  // at rest: specific force = -g
  return s;
}

estimator::StateEstimatorParams filter_params() {
  estimator::StateEstimatorParams p;
  p.foot_height = 0.02;
  return p;
}
const Eigen::Vector3d kP0(0.0, 0.0, 0.45);

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_trunk(const TrunkState& a, const TrunkState& b, int k, const char* what) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(same(a.p_WB(i), b.p_WB(i))) << what << " sample " << k;
    EXPECT_TRUE(same(a.v_WB(i), b.v_WB(i))) << what << " sample " << k;
  }
}

struct Step {
  estimator::EstimatorOutput out;
  TrunkState trunk;
};

std::vector<Step> run(SensorEstimator& e, int from, int to) {
  std::vector<Step> v;
  for (int k = from; k < to; ++k) {
    e.update(k * kDt, sample(k));
    v.push_back({e.output(), e.trunk_state()});
  }
  return v;
}

class KalmanState : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { fmu_ = std::make_shared<const Fmu>(test::fmu_path(GetParam())); }
  std::unique_ptr<FmuEstimator> make(const char* name) {
    auto e = std::make_unique<FmuEstimator>(fmu_, estimator::EstimatorParams{}, 9.81,
                                            "cheetah3.urdf", log_.handler(), name);
    e->use_trunk_filter(filter_params(), kP0);
    return e;
  }
  std::shared_ptr<const Fmu> fmu_;
  test::LogCapture log_;
};

TEST_P(KalmanState, MatchesInProcessAndRestoresBitIdentically) {
  InProcessEstimator direct(test::cheetah(), estimator::EstimatorParams{});
  direct.use_trunk_filter(filter_params(), kP0);
  auto a = make("a");
  const auto ref_head = run(direct, 0, kSave);
  const auto head = run(*a, 0, kSave);
  for (int k = 0; k < kSave; ++k) {
    test::expect_identical(ref_head[k].out, head[k].out, k, "fmu vs in-process");
    expect_same_trunk(ref_head[k].trunk, head[k].trunk, k, "fmu vs in-process");
    if (HasFailure()) return;
  }
  // The filter moved the estimate away from the origin (it is not a pass-through of p0).
  EXPECT_GT((head.back().trunk.p_WB - kP0).norm(), 1e-3);
  const FmuEstimator::Snapshot snap = a->save();
  const auto reference = run(*a, kSave, kEnd);
  const auto ref_tail = run(direct, kSave, kEnd);
  a->restore(snap);
  const auto again = run(*a, kSave, kEnd);
  auto b = make("b");
  b->restore(snap);
  const auto fresh = run(*b, kSave, kEnd);
  for (std::size_t i = 0; i < reference.size(); ++i) {
    const int k = kSave + static_cast<int>(i);
    test::expect_identical(ref_tail[i].out, reference[i].out, k, "fmu vs in-process");
    expect_same_trunk(ref_tail[i].trunk, reference[i].trunk, k, "fmu vs in-process");
    test::expect_identical(reference[i].out, again[i].out, k, "same instance");
    expect_same_trunk(reference[i].trunk, again[i].trunk, k, "same instance");
    test::expect_identical(reference[i].out, fresh[i].out, k, "fresh instance");
    expect_same_trunk(reference[i].trunk, fresh[i].trunk, k, "fresh instance");
    if (HasFailure()) return;
  }
  EXPECT_FALSE(log_.contains("", kFmiError)) << log_.all();
}

TEST_P(KalmanState, TruncatedOrCorruptedStatesAreRefused) {
  auto a = make("buffers");
  run(*a, 0, 50);
  const std::vector<std::uint8_t> good = a->save().fmu_state;
  FmuInstance& in = a->instance();
  int refused = 0, tried = 0;
  const auto expect_refused = [&](const std::vector<std::uint8_t>& bytes, const char* what) {
    void* s = nullptr;
    log_.clear();
    ++tried;
    if (in.deserialize_state(bytes, &s) == kFmiError && s == nullptr &&
        log_.contains("cannot deserialize", kFmiError)) {
      ++refused;
    } else {
      ADD_FAILURE() << what << " (" << bytes.size() << " bytes) was not refused";
      in.free_state(&s);
    }
  };
  // Every truncation inside the filter's part (the last bytes) and a stride elsewhere; a
  // flipped byte everywhere in the filter's part and on a stride before it.
  const std::size_t filter_bytes = 8 * (21 + 21 * 21 + 80);  // a lower bound of its size
  ASSERT_GT(good.size(), filter_bytes);
  for (std::size_t n = 0; n < good.size(); n += (n + filter_bytes < good.size() ? 97 : 1))
    expect_refused(std::vector<std::uint8_t>(good.begin(), good.begin() + static_cast<long>(n)),
                   "truncation");
  for (std::size_t i = 0; i < good.size(); i += (i + filter_bytes < good.size() ? 97 : 1)) {
    std::vector<std::uint8_t> flipped = good;
    flipped[i] ^= 0x10;
    expect_refused(flipped, "corruption");
  }
  EXPECT_EQ(refused, tried);
  // Unchanged: the good state still restores and the run goes on.
  void* s = nullptr;
  ASSERT_EQ(in.deserialize_state(good, &s), kFmiOk) << log_.all();
  EXPECT_EQ(in.set_state(s), kFmiOk);
  in.free_state(&s);
}

TEST_P(KalmanState, BadSourceOrFilterParameterIsRefusedAtInitialization) {
  for (const auto& [name, value, message] :
       {std::tuple{"trunk_state_source", 2.0, "trunk_state_source = 2"},
        std::tuple{"state_estimator.accel_noise", -1.0,
                   "Kalman filter parameters (trunk_state_source = 1): footfall::estimator: parameter "
                   "state_estimator.accel_noise = -1 is invalid: must be in [0, 1000] m/s2"}}) {
    FmuInstance in(fmu_, "bad", log_.handler());
    const std::uint32_t vr = in.vr(name);
    if (std::string(name) == "trunk_state_source") {
      const std::int32_t v = static_cast<std::int32_t>(value);
      ASSERT_EQ(in.set_int32(&vr, 1, &v, 1), kFmiOk);
    } else {
      const std::uint32_t src = in.vr("trunk_state_source");
      const std::int32_t one = 1;
      ASSERT_EQ(in.set_int32(&src, 1, &one, 1), kFmiOk);
      ASSERT_EQ(in.set_float64(&vr, 1, &value, 1), kFmiOk);
    }
    log_.clear();
    EXPECT_EQ(in.enter_initialization(0.0), kFmiOk);
    EXPECT_EQ(in.exit_initialization(), kFmiError) << name;
    EXPECT_TRUE(log_.contains(message, kFmiError)) << log_.all();
  }
}

INSTANTIATE_TEST_SUITE_P(Fmi, KalmanState, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace footfall::fmu
