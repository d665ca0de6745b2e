// Closed-loop runs for the control tests (tests/scenarios/*_closed_loop_test.cpp): the real
// master loop, scenarios::run_simulation, with the sensors, the trunk-state filter and the
// estimator in the loop (event mode's FSM runs on the estimator's s_hat). The stand pose, the
// fall limits and the metrics are run_simulation's; these helpers only choose the scenario.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

#include "footfall/scenarios/simulation.hpp"

namespace footfall::scenarios::test {

// The defaults of run_simulation, trotting after `t0` = 0.3 s (0.5 s trot) for `duration`
// (FOOTFALL_CL_DURATION overrides it, for longer debugging runs), metrics after `settle`.
inline SimulationConfig closed_loop_config(control::ControlMode mode, double duration,
                                           double settle) {
  SimulationConfig cfg;
  cfg.controller.mode = mode;
  cfg.controller.gait.t0_s = 0.3;
  const char* d = std::getenv("FOOTFALL_CL_DURATION");
  cfg.duration = d ? std::atof(d) : duration;
  cfg.settle = settle;
  cfg.record_trace = std::getenv("FOOTFALL_CL_TRACE_DIR") != nullptr;
  return cfg;
}

// Runs it (must complete; a fall is a regular end) and prints the locomotion metrics; with
// FOOTFALL_CL_TRACE_DIR set, writes DIR/<tag>.csv.
inline SimulationResult run_closed_loop(const std::string& tag, SimulationConfig cfg) {
  cfg.name = tag;
  SimulationResult r = run_simulation(cfg);
  require_complete(r);
  if (const char* dir = std::getenv("FOOTFALL_CL_TRACE_DIR"))
    write_trace_csv(r, std::string(dir) + "/" + tag + ".csv");
  const LocomotionMetrics& l = r.locomotion;
  const DetectionMetrics& d = r.detection;
  std::printf("[%s] fell=%d t_end=%.2f dz_max=%.4f m roll_max=%.2f deg pitch_max=%.2f deg "
              "vx=%.3f m/s peak_fn=%.0f N bounces=%d fallbacks=%d clipped=%d collisions=%d "
              "accuracy=%.4f liftoffs=%d max_fz_at_liftoff=%.1f N td-sched mean=%.2f ms "
              "[%.0f, %.0f] ms wall=%.1f s\n",
              tag.c_str(), l.fell, l.t_end, l.max_height_dev, l.max_roll_deg, l.max_pitch_deg,
              l.mean_vx, l.peak_normal_force, l.touchdown_bounces, l.qp_fallbacks,
              l.max_clipped_joints, l.collisions, d.accuracy, l.scheduled_liftoffs,
              l.max_liftoff_force, 1e3 * d.touchdown_vs_schedule.mean_s,
              1e3 * d.touchdown_vs_schedule.min_s, 1e3 * d.touchdown_vs_schedule.max_s, r.wall_s);
  return r;
}

}  // namespace footfall::scenarios::test
