// FMU state: a run restored from a saved state continues bit-identically (get/set and
// serialize/deserialize, into the same and into a fresh instance); the saved state includes
// the FMI mode. Both versions.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <tuple>

#include "fmu_test_util.hpp"

namespace footfall::fmu {
namespace {

constexpr double kDt = 1e-3;
constexpr int kSave = 437;  // after several FSM transitions
constexpr int kEnd = 1200;

std::vector<estimator::EstimatorOutput> run(SensorEstimator& e, int from, int to) {
  std::vector<estimator::EstimatorOutput> out;
  for (int k = from; k < to; ++k) out.push_back(e.update(k * kDt, test::synthetic_sample(k)));
  return out;
}

int transitions(const std::vector<estimator::EstimatorOutput>& v) {
  int n = 0;
  for (const auto& o : v) n += o.transitions;
  return n;
}

class State : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { fmu_ = std::make_shared<const Fmu>(test::fmu_path(GetParam())); }
  std::shared_ptr<const Fmu> fmu_;
  test::LogCapture log_;
};

TEST_P(State, RestoredRunContinuesBitIdentically) {
  FmuEstimator a(fmu_, {}, 9.81, "cheetah3.urdf", log_.handler(), "a");
  const auto head = run(a, 0, kSave);
  ASSERT_GT(transitions(head), 4) << "the saved state should be mid-run";
  const FmuEstimator::Snapshot snap = a.save();
  const auto reference = run(a, kSave, kEnd);
  ASSERT_GT(transitions(reference), 4);

  // Same instance, restored.
  a.restore(snap);
  const auto again = run(a, kSave, kEnd);
  for (std::size_t i = 0; i < reference.size(); ++i)
    test::expect_identical(reference[i], again[i], kSave + static_cast<int>(i), "same instance");

  // A fresh instance (mode Instantiated): the state brings the mode (step mode) along.
  FmuEstimator b(fmu_, {}, 9.81, "cheetah3.urdf", log_.handler(), "b");
  b.restore(snap);
  const auto fresh = run(b, kSave, kEnd);
  for (std::size_t i = 0; i < reference.size(); ++i)
    test::expect_identical(reference[i], fresh[i], kSave + static_cast<int>(i), "fresh instance");
  EXPECT_FALSE(log_.contains("", kFmiError)) << log_.all();
}

TEST_P(State, SavedStateIncludesTheMode) {
  FmuInstance in(fmu_, "modes", log_.handler());
  void* instantiated = nullptr;
  ASSERT_EQ(in.get_state(&instantiated), kFmiOk);
  ASSERT_EQ(in.enter_initialization(0.0), kFmiOk);
  ASSERT_EQ(in.exit_initialization(), kFmiOk);
  ASSERT_EQ(in.do_step(0.0, kDt), kFmiOk);
  void* stepping = nullptr;
  ASSERT_EQ(in.get_state(&stepping), kFmiOk);
  ASSERT_EQ(in.terminate(), kFmiOk);
  void* terminated = nullptr;
  ASSERT_EQ(in.get_state(&terminated), kFmiOk);

  // Back to step mode at t = dt: doStep(dt) works, doStep(0) is the wrong time.
  ASSERT_EQ(in.set_state(stepping), kFmiOk);
  EXPECT_EQ(in.do_step(2 * kDt, kDt), kFmiError);
  EXPECT_EQ(in.do_step(kDt, kDt), kFmiOk) << log_.all();
  // Back to Terminated: doStep refused.
  ASSERT_EQ(in.set_state(terminated), kFmiOk);
  log_.clear();
  EXPECT_EQ(in.do_step(2 * kDt, kDt), kFmiError);
  EXPECT_TRUE(log_.contains("not allowed in mode Terminated"));
  // Back to Instantiated: parameters may be set again, initialization works.
  ASSERT_EQ(in.set_state(instantiated), kFmiOk);
  const std::uint32_t c = in.vr("cutoff_hz");
  const double f = 12.0;
  EXPECT_EQ(in.set_float64(&c, 1, &f, 1), kFmiOk) << log_.all();
  EXPECT_EQ(in.enter_initialization(0.0), kFmiOk);
  for (void** s : {&instantiated, &stepping, &terminated}) EXPECT_EQ(in.free_state(s), kFmiOk);
}

TEST_P(State, StateOfAnotherParameterSetRestoresThoseParameters) {
  estimator::EstimatorParams p;
  p.observer.kind = estimator::ObserverKind::kIntegral;
  p.observer.cutoff_hz = 20.0;
  FmuEstimator a(fmu_, p, 9.81, "cheetah3.urdf", log_.handler(), "a");
  run(a, 0, 100);
  const auto snap = a.save();
  const auto reference = run(a, 100, 300);
  FmuEstimator b(fmu_, {}, 9.81, "cheetah3.urdf", log_.handler(), "b");  // default parameters
  b.restore(snap);
  const auto out = run(b, 100, 300);
  for (std::size_t i = 0; i < out.size(); ++i)
    test::expect_identical(reference[i], out[i], 100 + static_cast<int>(i), "restored params");
}

// The serialized layout (fmu/src/slave.hpp, save()): a 40-byte header {magic u64, format u32,
// FMI version u32, token hash u64, payload size u64 (offset 24), payload FNV-1a 64 hash u64
// (offset 32)}, then the payload {mode u32 (40), start time f64 (44), communication point f64
// (52), stop time defined u8 (60), stop time f64 (61), sample index u64 (69), dirty u8 (77),
// the Float64 values (78) in table order: time, then q_joint[0] (86), ...}.
constexpr std::size_t kHeader = 40;
std::uint64_t fnv1a(const std::uint8_t* p, std::size_t n) {  // FNV-1a 64 (published constants)
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}
void rehash(std::vector<std::uint8_t>& b) {
  const std::uint64_t h = fnv1a(b.data() + kHeader, b.size() - kHeader);
  std::memcpy(b.data() + 32, &h, sizeof h);
}

std::vector<std::uint8_t> serialized_mid_run(FmuInstance& in) {
  EXPECT_EQ(in.enter_initialization(0.0), kFmiOk);
  EXPECT_EQ(in.exit_initialization(), kFmiOk);
  EXPECT_EQ(in.do_step(0.0, kDt), kFmiOk);
  void* s = nullptr;
  EXPECT_EQ(in.get_state(&s), kFmiOk);
  std::vector<std::uint8_t> good;
  EXPECT_EQ(in.serialize_state(s, good), kFmiOk);
  EXPECT_EQ(in.free_state(&s), kFmiOk);
  return good;
}

// A deserialized state is checked like a setter's values: a non-finite start time, input or
// parameter is refused, which changes nothing. Such bytes (with a consistent hash, as a
// buggy or hostile writer could make them) are refused at DeSerializeFMUState already.
TEST_P(State, CorruptedStateWithNonFiniteValuesIsRefused) {
  FmuInstance in(fmu_, "corrupt", log_.handler());
  const std::vector<std::uint8_t> good = serialized_mid_run(in);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& [offset, value, what] :
       {std::tuple{std::size_t{44}, nan, "non-finite time"},
        std::tuple{std::size_t{52}, inf, "non-finite time"},
        std::tuple{std::size_t{61}, nan, "non-finite time"},
        std::tuple{std::size_t{86}, inf, "non-finite value of 'q_joint[0]'"}}) {
    std::vector<std::uint8_t> bad = good;
    std::memcpy(bad.data() + offset, &value, sizeof value);
    void* b = nullptr;
    log_.clear();
    EXPECT_EQ(in.deserialize_state(bad, &b), kFmiError);  // hash mismatch
    EXPECT_TRUE(log_.contains("corrupted", kFmiError)) << log_.all();
    rehash(bad);
    log_.clear();
    EXPECT_EQ(in.deserialize_state(bad, &b), kFmiError);
    EXPECT_TRUE(log_.contains(what, kFmiError)) << log_.all();
    EXPECT_EQ(b, nullptr);
  }
  EXPECT_EQ(in.do_step(kDt, kDt), kFmiOk) << log_.all();  // unchanged: still at t = dt
}

// Every truncation, padding and single-byte corruption of a real state is refused at
// DeSerializeFMUState with a message (a session's review found 2,996 of 3,020 truncations
// accepted there before the size and hash were checked), and the instance is unchanged.
TEST_P(State, TruncatedPaddedOrCorruptedStatesAreRefusedAtDeserialize) {
  FmuInstance in(fmu_, "buffers", log_.handler());
  const std::vector<std::uint8_t> good = serialized_mid_run(in);
  ASSERT_GT(good.size(), 1000u);
  void* ok = nullptr;
  ASSERT_EQ(in.deserialize_state(good, &ok), kFmiOk) << log_.all();
  ASSERT_EQ(in.free_state(&ok), kFmiOk);
  int refused = 0, tried = 0;
  const auto expect_refused = [&](const std::vector<std::uint8_t>& bytes, const char* what) {
    void* b = nullptr;
    log_.clear();
    ++tried;
    const int st = in.deserialize_state(bytes, &b);
    if (st == kFmiError && b == nullptr && log_.contains("cannot deserialize", kFmiError)) {
      ++refused;
    } else {
      ADD_FAILURE() << what << " (" << bytes.size() << " bytes) was not refused: " << log_.all();
      in.free_state(&b);
    }
  };
  for (std::size_t n = 0; n < good.size(); ++n) {
    expect_refused(std::vector<std::uint8_t>(good.begin(), good.begin() + static_cast<long>(n)),
                   "truncation");
  }
  for (std::size_t extra : {1u, 7u, 8u, 100u}) {
    std::vector<std::uint8_t> padded = good;
    padded.resize(good.size() + extra, 0);
    expect_refused(padded, "padding");
  }
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::vector<std::uint8_t> flipped = good;
    flipped[i] ^= 0x10;
    expect_refused(flipped, "corruption");
  }
  EXPECT_EQ(refused, tried);
  EXPECT_EQ(in.do_step(kDt, kDt), kFmiOk) << log_.all();  // unchanged: still at t = dt
}

INSTANTIATE_TEST_SUITE_P(Fmi, State, ::testing::Values(2, 3),
                         [](const auto& info) { return "fmi" + std::to_string(info.param); });

}  // namespace
}  // namespace footfall::fmu
