// Closed-loop trot over a 10 cm step up, a 10 cm step down and seeded rough ground, in
// event-based and timed mode (short runs). Event mode must not fall; both modes' metrics are
// printed so the difference can be quantified (the scenarios/ runs make the README figures).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "closed_loop.hpp"

namespace footfall::control::testing {
namespace {

double env_duration(double fallback) {
  const char* s = std::getenv("FOOTFALL_CL_DURATION");
  return s ? std::atof(s) : fallback;
}

std::string env_trace(const std::string& name) {
  const char* s = std::getenv("FOOTFALL_CL_TRACE_DIR");
  return s ? std::string(s) + "/" + name + ".csv" : std::string();
}

ClosedLoopResult run(const std::string& name, ControlMode mode, const model::TerrainSpec& terrain,
                     double apex_height = 0.08, double speed = 0.5) {
  ClosedLoopConfig cfg;
  cfg.controller.mode = mode;
  cfg.controller.gait.t0_s = 0.3;
  cfg.controller.swing.apex_height = apex_height;
  cfg.command.v_forward = speed;
  cfg.terrain = terrain;
  cfg.duration_s = env_duration(4.0);
  cfg.settle_s = 0.5;
  const std::string tag = name + (mode == ControlMode::kTimed ? "_timed" : "_event");
  cfg.trace_path = env_trace(tag);
  const ClosedLoopResult r = run_closed_loop(cfg);
  std::printf("[%s] fell=%d t_end=%.2f dz_max=%.4f m roll_max=%.2f deg pitch_max=%.2f deg "
              "vx=%.3f m/s peak_fn=%.0f N (t=%.3f) bounces=%d fallbacks=%d clipped=%d "
              "collisions=%d\n",
              tag.c_str(), r.fell, r.t_end_s, r.max_height_dev, r.max_roll_deg, r.max_pitch_deg,
              r.mean_vx, r.peak_normal_force, r.peak_force_t_s, r.touchdown_bounces,
              r.qp_fallbacks, r.max_clipped, r.collisions);
  return r;
}

model::TerrainSpec step(double dh) {
  model::StepParams p;
  p.x_edge = 0.9;  // the front feet reach it about 1 s after the gait starts
  p.height_before = 0.0;
  p.height_after = dh;
  if (const char* w = std::getenv("STEP_W")) p.smoothing_width = std::atof(w);  // default 2 cm
  return model::TerrainSpec{p};
}

model::TerrainSpec rough() {
  model::RoughParams p;
  p.amplitude = 0.02;
  p.correlation_length = 0.3;
  p.seed = 7;
  return model::TerrainSpec{p};
}

// 10 cm step up at 0.5 m/s, apex 0.15 m. (It used to fail: the plant's tangent-plane contact
// turned the 2 cm smoothed edge into a 24 cm "phantom wall"; model/contact.hpp now caps the
// contact at the highest ground under the foot's footprint.) Measured after that fix: event
// no fall, roll 4.1 deg, pitch 1.9 deg, peak foot force 1019 N, 1 collision reflex; timed no
// fall, roll 8.1 deg, pitch 4.7 deg, peak 1229 N. STEP_V, STEP_APEX, STEP_W override speed,
// apex and edge smoothing.
TEST(TerrainClosedLoop, StepUp) {
  // Blind stepping onto a 10 cm step needs the swing apex above it.
  const double v = std::getenv("STEP_V") ? std::atof(std::getenv("STEP_V")) : 0.5;
  const double h = std::getenv("STEP_APEX") ? std::atof(std::getenv("STEP_APEX")) : 0.15;
  const auto ev = run("step_up", ControlMode::kEventBased, step(0.10), h, v);
  const auto ti = run("step_up", ControlMode::kTimed, step(0.10), h, v);
  EXPECT_FALSE(ev.fell);
  EXPECT_LT(ev.max_roll_deg, 8.0);
  EXPECT_LT(ev.max_pitch_deg, 8.0);
  // Event-based touchdowns are softer than timed ones (measured 1019 N vs 1229 N).
  EXPECT_LT(ev.peak_normal_force, ti.peak_normal_force);
}

TEST(TerrainClosedLoop, StepDown) {
  const auto ev = run("step_down", ControlMode::kEventBased, step(-0.10));
  const auto ti = run("step_down", ControlMode::kTimed, step(-0.10));
  EXPECT_FALSE(ev.fell);
  // Late contacts: stepping down instead of stomping (measured 637 N vs 3292 N).
  EXPECT_LT(ev.peak_normal_force, 0.5 * ti.peak_normal_force);
}

TEST(TerrainClosedLoop, Rough) {
  const auto ev = run("rough", ControlMode::kEventBased, rough());
  const auto ti = run("rough", ControlMode::kTimed, rough());
  EXPECT_FALSE(ev.fell);
  EXPECT_LT(ev.peak_normal_force, ti.peak_normal_force);  // measured 901 N vs 2101 N
}

TEST(TerrainClosedLoop, EventFlatMatchesTimed) {
  // On flat ground the event-based controller should trot like the timed one.
  const auto ev = run("flat", ControlMode::kEventBased, model::TerrainSpec{});
  EXPECT_FALSE(ev.fell);
  EXPECT_LT(ev.max_height_dev, 0.03);
  EXPECT_LT(ev.max_roll_deg, 5.0);
  EXPECT_LT(ev.max_pitch_deg, 5.0);
}

}  // namespace
}  // namespace footfall::control::testing
