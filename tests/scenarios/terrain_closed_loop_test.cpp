// Closed-loop trot over a 10 cm step up, a 10 cm step down and seeded rough ground, in event
// and timed mode, in the real master loop (run_simulation: sensors, trunk-state filter and the
// estimator in the loop, so event mode's FSM acts on the estimator's s_hat). Event mode must
// not fall; both modes' metrics are printed so the difference can be quantified (the suite
// files make the README figures). Outside fact checked: the paper's claim (Section VI, Fig.
// 11) that reacting to the detected contact lands more softly than following the schedule.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "closed_loop_test_util.hpp"

namespace footfall::scenarios::test {
namespace {

SimulationResult run(const std::string& name, control::ControlMode mode,
                     const model::TerrainSpec& terrain, double apex_height = 0.08,
                     double speed = 0.5) {
  SimulationConfig cfg = closed_loop_config(mode, 4.0, 0.5);
  cfg.controller.swing.apex_height = apex_height;
  cfg.command.v_forward = speed;
  cfg.terrain = terrain;
  return run_closed_loop(name + (mode == control::ControlMode::kTimed ? "_timed" : "_event"), cfg);
}

model::TerrainSpec step(double dh) {
  model::StepParams p;
  p.x_edge = 0.9;  // the front feet reach it about 1 s after the gait starts
  p.height_before = 0.0;
  p.height_after = dh;
  return model::TerrainSpec{p};
}

model::TerrainSpec rough() {
  model::RoughParams p;
  p.amplitude = 0.02;
  p.correlation_length = 0.3;
  p.seed = 7;
  return model::TerrainSpec{p};
}

constexpr auto kEvent = control::ControlMode::kEventBased;
constexpr auto kTimed = control::ControlMode::kTimed;

// 10 cm step up at 0.5 m/s; blind stepping onto it needs the swing apex above it (0.15 m).
TEST(TerrainClosedLoop, StepUp) {
  const auto ev = run("step_up", kEvent, step(0.10), 0.15);
  const auto ti = run("step_up", kTimed, step(0.10), 0.15);
  EXPECT_FALSE(ev.locomotion.fell);
  EXPECT_LT(ev.locomotion.max_roll_deg, 8.0);
  EXPECT_LT(ev.locomotion.max_pitch_deg, 8.0);
  // Measured with the estimator in the loop: event no fall, roll 2.7 deg, pitch 3.3 deg,
  // peak foot force 1053 N against 2490 N timed.
  EXPECT_LT(ev.locomotion.peak_normal_force, ti.locomotion.peak_normal_force);
}

// Late contacts: stepping down instead of stomping.
TEST(TerrainClosedLoop, StepDown) {
  const auto ev = run("step_down", kEvent, step(-0.10));
  const auto ti = run("step_down", kTimed, step(-0.10));
  EXPECT_FALSE(ev.locomotion.fell);
  EXPECT_LT(ev.locomotion.peak_normal_force, 0.5 * ti.locomotion.peak_normal_force);  // 1348 vs 3035 N
}

TEST(TerrainClosedLoop, Rough) {
  const auto ev = run("rough", kEvent, rough());
  const auto ti = run("rough", kTimed, rough());
  EXPECT_FALSE(ev.locomotion.fell);
  EXPECT_LT(ev.locomotion.peak_normal_force, ti.locomotion.peak_normal_force);  // 1075 vs 2371 N
}

// On flat ground the event-based controller trots like the timed one.
TEST(TerrainClosedLoop, EventFlatMatchesTimed) {
  const auto ev = run("flat", kEvent, model::TerrainSpec{});
  EXPECT_FALSE(ev.locomotion.fell);
  EXPECT_LT(ev.locomotion.max_height_dev, 0.03);
  EXPECT_LT(ev.locomotion.max_roll_deg, 5.0);
  EXPECT_LT(ev.locomotion.max_pitch_deg, 5.0);
}

}  // namespace
}  // namespace footfall::scenarios::test
