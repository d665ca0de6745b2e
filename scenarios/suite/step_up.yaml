# A 10 cm step up: early contacts on the riser and a ground 10 cm above the last stance.
name: step_up
description: >
  Trotting forward at 0.3 m/s (swing apex 15 cm) up a 10 cm step at x = 0.5 m.
duration: 5.0
settle: 0.5
seed: 4
terrain: {kind: step, x_edge: 0.5, height_before: 0.0, height_after: 0.10}
gait: {type: trot, period: 0.5, t0: 0.3}
command: {v_forward: 0.3}
controller:
  swing: {apex_height: 0.15}
modes: [timed, event]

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
    # measured: accuracy 0.9853, paper window 0.9962; touchdown delay mean 1.1 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 6.1 ms, p95 9 ms; missed 0, false 2, bounces 0; roll 4.30 deg, pitch 2.41 deg;
    # settled-swing RMS continuous/discrete 10.16/10.64 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.298 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.973
    paper_accuracy_min: 0.983
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 14
    missed_max: 3
    false_detections_max: 8
    roll_max_deg: 8
    pitch_max_deg: 5
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9768, paper window 0.9857; touchdown delay mean 1.5 ms, p95 2 ms, max 4 ms;
    # lift-off delay mean 6.9 ms, p95 12 ms; missed 0, false 5, bounces 4; roll 3.64 deg, pitch 3.93 deg;
    # settled-swing RMS continuous/discrete 10.33/10.79 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.298 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.966
    paper_accuracy_min: 0.974
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 18
    missed_max: 3
    false_detections_max: 13
    roll_max_deg: 7
    pitch_max_deg: 7
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
