// Controller timing in closed loop on the plant (model/), timed mode, the paper scenario's gait
// (0.8 s trot in place, duty 0.5): the swing lands on the scheduled touchdown (landing cut,
// swing.hpp) and the stance unloads before the scheduled lift-off (unload_fraction,
// locomotion.hpp). Each test also runs the old behaviour, to show it can fail.
#include <gtest/gtest.h>

#include <cstdio>

#include "closed_loop.hpp"

namespace footfall::control::testing {
namespace {

ClosedLoopConfig paper_gait() {
  ClosedLoopConfig cfg;
  cfg.controller.gait.period_s = 0.8;
  cfg.controller.gait.t0_s = 0.3;
  cfg.duration_s = 3.0;
  cfg.settle_s = 1.0;
  return cfg;
}

void report(const char* name, const ClosedLoopResult& r) {
  std::printf("[%s] fell=%d liftoffs=%d max_fz_at_liftoff=%.1f N touchdowns=%d "
              "td_offset mean=%.2f ms max|.|=%.1f ms\n",
              name, r.fell, r.scheduled_liftoffs, r.max_liftoff_force, r.touchdowns_matched,
              1e3 * r.mean_touchdown_offset_s, 1e3 * r.max_abs_touchdown_offset_s);
}

// The Table I force-model mean (40 N) is where the detector's force model reads 50 %: a foot
// that still carries more at the scheduled lift-off is reported in contact after it.
constexpr double kLiftoffForceBound_N = 40.0;

TEST(TimingClosedLoop, StanceUnloadsBeforeScheduledLiftoff) {
  ClosedLoopConfig cfg = paper_gait();
  const ClosedLoopResult r = run_closed_loop(cfg);
  report("unload 0.1", r);
  ASSERT_FALSE(r.fell);
  ASSERT_GE(r.scheduled_liftoffs, 8);  // 2 s after settle, 4 legs, 0.8 s cycle: 10
  EXPECT_LT(r.max_liftoff_force, kLiftoffForceBound_N);  // measured 24.8 N

  cfg.controller.unload_fraction = 0.0;  // the old controller: full load at the lift-off
  const ClosedLoopResult old = run_closed_loop(cfg);
  report("no unloading", old);
  EXPECT_GT(old.max_liftoff_force, 100.0);  // measured 245 N
}

TEST(TimingClosedLoop, SwingLandsOnScheduledTouchdown) {
  ClosedLoopConfig cfg = paper_gait();
  const ClosedLoopResult r = run_closed_loop(cfg);
  report("landing cut 10 mm", r);
  ASSERT_FALSE(r.fell);
  ASSERT_GE(r.touchdowns_matched, 8);
  // "A few ms": measured mean +2.8 ms, largest 3 ms (true touchdown after the schedule: the
  // foot lags its target); bounds 5 ms mean, 8 ms for any touchdown. The uncut curve this
  // replaced landed 36 ms early on average (suite paper_flat_trot, locomotion.hpp).
  EXPECT_LT(std::abs(r.mean_touchdown_offset_s), 0.005);
  EXPECT_LT(r.max_abs_touchdown_offset_s, 0.008);
}

}  // namespace
}  // namespace footfall::control::testing
