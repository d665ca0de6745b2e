// The estimator's outputs do not depend on the absolute start time: the same samples from
// t0 = 0 and from t0 = 1e5, 1.7e9 s give bit-identical outputs (every field but the time).
// FMU importers start at any time (an outside check with Reference-FMUs' importer found the
// early-contact -> stance wait ending one sample late at t0 = 1.7e9 s, where the spacing of
// doubles, 2.4e-7 s, exceeded the FSM's fixed 1e-9 s tolerance).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "footfall/estimator/estimator.hpp"
#include "test_support.hpp"

namespace fe = footfall::estimator;

namespace {

constexpr double kDt = 1e-3;

using fe::testing::Tick;

// Diagonal pairs alternate every 200 ticks; the ground pushes on each foot from 30 ticks
// before its scheduled stance (early contacts: the FSM waits t_delay) until lift-off, and one
// leg in four touches down 25 ticks late (late contacts: the search runs).
std::vector<Tick> stream(int ticks) {
  const auto cycle = [](int i, int k) { return (k + ((i == 0 || i == 3) ? 0 : 200)) % 400; };
  return fe::testing::scripted_stream(
      ticks, kDt, [&](int i, int k) { return cycle(i, k) >= 200; },
      [&](int i, int k) { return (cycle(i, k) % 200) / 200.0; },
      [&](int i, int k) {
        const int early = (k / 400) % 4 == i ? -25 : 30;
        return cycle(i, k) >= 200 - early ? Eigen::Vector3d(3.0, 0.0, 180.0) : Eigen::Vector3d::Zero();
      });
}

std::vector<double> without_time(const fe::EstimatorOutput& o) {
  std::vector<double> v(o.tau_d.data(), o.tau_d.data() + o.tau_d.size());
  v.push_back(static_cast<double>(o.transitions));
  for (const auto& l : o.legs) {
    for (double x : {l.f_hat_W.x(), l.f_hat_W.y(), l.f_hat_W.z(), l.p_phase, l.p_height,
                     l.p_force, l.p_contact, static_cast<double>(l.s_hat),
                     static_cast<double>(static_cast<int>(l.mode)), static_cast<double>(l.hold_foot)})
      v.push_back(x);
  }
  return v;
}

TEST(StartTime, OutputsAreTheSameFromAnyStartTime) {
  const auto s = stream(4000);
  fe::EstimatorParams p;
  p.fsm.start_in_stance = true;
  p.fsm.t_delay_s = 0.01;  // 10 samples
  fe::Estimator ref(p);
  std::vector<std::vector<double>> expected;
  int early = 0, late = 0;
  for (int k = 0; k < 4000; ++k) {
    const auto& o = ref.update(k * kDt, s[k].dyn, s[k].s_phi, s[k].phi);
    expected.push_back(without_time(o));
    for (const auto& l : o.legs) {
      early += l.mode == fe::LegMode::kEarlyContact;
      late += l.mode == fe::LegMode::kLateContact;
    }
  }
  ASSERT_GT(early, 100) << "the stream should hold early contacts";
  ASSERT_GT(late, 10) << "the stream should hold late contacts";
  for (const double t0 : {1e5, 1.7e9}) {
    fe::Estimator e(p);
    for (int k = 0; k < 4000; ++k) {
      const auto& o = e.update(t0 + k * kDt, s[k].dyn, s[k].s_phi, s[k].phi);
      ASSERT_EQ(without_time(o), expected[k]) << "t0 = " << t0 << ", tick " << k;
    }
  }
}

}  // namespace
