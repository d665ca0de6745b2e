# The paper's simulation study (Section V-A, Fig. 7, Table I): "a slow, long period trotting
# gait with zero forward velocity and turn rate". THE paper scenario, defined once: `footfall
# main` (results table, traces), `footfall compare-observers` (every sweep's base) and `footfall
# suite` all load this file (scenarios/include/footfall/scenarios/compare_observers.hpp).
# The covariances are the paper's tuned values (its fmincon result, Section V-A).
name: paper_flat_trot
description: >
  Slow, long-period trot in place (zero forward velocity and turn rate) on flat ground, the
  Table I contact-model parameters, the discrete-time observer at 15 Hz, 1 kHz sampling and
  the default (assumed Cheetah 3) sensor noise and encoder quantization.
duration: 6.0
settle: 1.0
dt: 0.001
seed: 1
terrain: {kind: flat}
gait: {type: trot, period: 0.8, duty: 0.5, t0: 0.3}
command: {v_forward: 0.0, v_lateral: 0.0, yaw_rate: 0.0}
modes: [timed, event]
estimator:
  observer: discrete
  cutoff_hz: 15
  phase: {mu_c0: 0.0, var_c0: 0.05, mu_c1: 1.0, var_c1: 0.05,
          mu_cbar0: 0.0, var_cbar0: 0.05, mu_cbar1: 1.0, var_cbar1: 0.05}
  height: {mean: 0.0, variance: 0.1}
  force: {mean: 40.0, variance: 25.0}
  fusion: {var_w: 0.998, var_v1: 0.841, var_v2: 0.930}

# Expected metrics, derived from a measured run by scenarios/tools/rederive_bounds.py (one
# rule for every file): accuracy 1 percentage point below the measurement, mean delays
# + 4 ms, the 95th-percentile delays max(1.5x, + 5 ms) (the single worst delay is reported in
# the comment, not bounded: it flips under round-off-level integrator changes), missed
# + 2, false + 5, roll/pitch 1.5x + 0.5 deg, the discrete observer's settled-swing RMS
# + 1 N. A regression of the detector, the observer or the controller breaks them; an
# improvement passes (one-sided bounds). Checked to hold with the integrator's rtol moved
# by +-10 % (README, "The regression suite").
expect:
  rejected_max: 0
  timed:
    # measured: accuracy 0.9938, paper window 0.9952; touchdown delay mean 1.8 ms, p95 3 ms, max 3 ms;
    # lift-off delay mean 2.9 ms, p95 4 ms; missed 0, false 0, bounces 0; roll 1.83 deg, pitch 0.80 deg;
    # settled-swing RMS continuous/discrete 8.53/8.67 N (ratio 0.98; paper 8.7 / 4.1 = 2.1); mean vx -0.002 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.982
    paper_accuracy_min: 0.984
    touchdown_delay_mean_max_ms: 7
    touchdown_delay_p95_max_ms: 9
    liftoff_delay_mean_max_ms: 8
    liftoff_delay_p95_max_ms: 9
    missed_max: 2
    false_detections_max: 7
    roll_max_deg: 4
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    settled_swing_rms_ratio_min: 0.85
  event:
    # measured: accuracy 0.9927, paper window 0.9916; touchdown delay mean 3.2 ms, p95 4 ms, max 4 ms;
    # lift-off delay mean 2.3 ms, p95 3 ms; missed 0, false 2, bounces 0; roll 2.03 deg, pitch 0.85 deg;
    # settled-swing RMS continuous/discrete 8.49/8.63 N (ratio 0.98; paper 8.7 / 4.1 = 2.1); mean vx -0.002 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.982
    paper_accuracy_min: 0.981
    touchdown_delay_mean_max_ms: 8
    touchdown_delay_p95_max_ms: 9
    liftoff_delay_mean_max_ms: 7
    liftoff_delay_p95_max_ms: 9
    missed_max: 2
    false_detections_max: 8
    roll_max_deg: 4
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    settled_swing_rms_ratio_min: 0.85
