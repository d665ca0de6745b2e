// Estimator::Checkpoint: a tentative update followed by rollback() leaves the estimator
// bit-identical (serialize() equal, the same future outputs) to one that never made it,
// including the transition log when its ring is full and the update's transitions
// overwrote its oldest entries. This is what lets the FMU compute the estimate of the sample
// at the current communication point when an output is read and redo it when the inputs at
// that point are set again (fmu/src/estimator_model.hpp).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "test_support.hpp"

namespace fe = footfall::estimator;

namespace {

constexpr double kDt = 1e-3;

using fe::testing::Tick;

// A trot-like stream: diagonal pairs swap every 150 ticks, the ground pushes on stance feet,
// so the FSM logs transitions regularly.
std::vector<Tick> trot_stream(int ticks) {
  const auto stance = [](int i, int k) { return (i == 0 || i == 3) == ((k / 150) % 2 == 0); };
  return fe::testing::scripted_stream(
      ticks, kDt, stance, [](int, int k) { return (k % 150) / 150.0; },
      [&](int i, int k) {
        return stance(i, k) ? Eigen::Vector3d(0.0, 0.0, 200.0) : Eigen::Vector3d::Zero();
      });
}

void update(fe::Estimator& e, int k, const Tick& t) { e.update(k * kDt, t.dyn, t.s_phi, t.phi); }

// log_capacity 3: the ring is full after a few hundred ticks, so rolled-back transitions
// overwrote older entries that must come back.
class Checkpoint : public ::testing::TestWithParam<int> {};

TEST_P(Checkpoint, RollbackUndoesATentativeUpdateBitIdentically) {
  fe::EstimatorParams p;
  p.fsm.log_capacity = GetParam();
  const auto stream = trot_stream(1500);
  const auto garbage = trot_stream(1700);  // other samples for the tentative updates
  fe::Estimator plain(p), tentative(p);
  fe::Estimator::Checkpoint cp;
  int rolled_back_transitions = 0;
  for (int k = 0; k < 1500; ++k) {
    update(plain, k, stream[k]);
    // A tentative update with other inputs, undone; then the real one.
    tentative.save_checkpoint(cp);
    update(tentative, k, garbage[k + 200]);
    rolled_back_transitions += tentative.output().transitions;
    tentative.rollback(cp);
    update(tentative, k, stream[k]);
    ASSERT_EQ(tentative.serialize(), plain.serialize()) << "tick " << k;
  }
  EXPECT_GT(plain.transitions().total(), 20u);
  EXPECT_GT(rolled_back_transitions, 0);
  if (GetParam() < 10) {
    EXPECT_GT(plain.transitions().dropped(), 0u) << "the ring should be full";
  }
}

INSTANTIATE_TEST_SUITE_P(LogCapacity, Checkpoint, ::testing::Values(3, 256));

// Each observer kind keeps different state vectors (the integral observer its p0 and running
// integral, the others their low-pass state): the checkpoint restores all of them, from the
// first sample (initialization) on.
class CheckpointObserver : public ::testing::TestWithParam<fe::ObserverKind> {};

TEST_P(CheckpointObserver, RollbackRestoresEveryStateVector) {
  fe::EstimatorParams p;
  p.observer.kind = GetParam();
  p.observer.cutoff_hz = 10.0;  // valid for all three kinds at 1 kHz
  const auto stream = trot_stream(400);
  const auto garbage = trot_stream(600);
  fe::Estimator plain(p), tentative(p);
  fe::Estimator::Checkpoint cp;
  for (int k = 0; k < 400; ++k) {
    update(plain, k, stream[k]);
    tentative.save_checkpoint(cp);
    update(tentative, k, garbage[k + 200]);
    tentative.rollback(cp);
    update(tentative, k, stream[k]);
    ASSERT_EQ(tentative.serialize(), plain.serialize()) << "tick " << k;
  }
  EXPECT_TRUE(plain.observer().tau_d().norm() > 0.0);
}

INSTANTIATE_TEST_SUITE_P(Kinds, CheckpointObserver,
                         ::testing::Values(fe::ObserverKind::kContinuous,
                                           fe::ObserverKind::kDiscrete,
                                           fe::ObserverKind::kIntegral),
                         [](const auto& info) {
                           return std::string(fe::observer_kind_name(info.param));
                         });

TEST(Checkpoint, RollingBackTwoUpdatesIsRefusedOrExact) {
  const auto stream = trot_stream(400);
  fe::Estimator e;
  fe::Estimator::Checkpoint cp;
  EXPECT_THROW(e.rollback(cp), std::logic_error);  // no checkpoint saved yet
  for (int k = 0; k < 300; ++k) update(e, k, stream[k]);
  const std::vector<double> before = e.serialize();
  e.save_checkpoint(cp);
  update(e, 300, stream[300]);
  update(e, 301, stream[301]);
  e.rollback(cp);  // two updates with few transitions: within kMaxUndo, exact
  EXPECT_EQ(e.serialize(), before);
}

}  // namespace
