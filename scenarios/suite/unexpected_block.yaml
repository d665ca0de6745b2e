# An unexpected block: early contact during the scheduled swing.
name: unexpected_block
description: >
  Trotting forward at 0.2 m/s over a 6 cm block (x 0.5-0.8 m) under the right feet only: the
  right feet hit it before the scheduled touchdown (early contact), the left feet do not.
duration: 5.0
settle: 0.5
seed: 6
terrain:
  kind: boxes
  blocks:
    - {x_min: 0.5, x_max: 0.8, y_min: -0.35, y_max: -0.05, top: 0.06}
gait: {type: trot, period: 0.5, t0: 0.3}
command: {v_forward: 0.2}
controller:
  swing: {apex_height: 0.12}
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
    # measured: accuracy 0.9850, paper window 0.9960; touchdown delay mean 1.2 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 6.1 ms, p95 8 ms; missed 0, false 3, bounces 1; roll 1.85 deg, pitch 1.19 deg;
    # settled-swing RMS continuous/discrete 9.55/9.95 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.201 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.974
    paper_accuracy_min: 0.985
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 14
    missed_max: 2
    false_detections_max: 8
    roll_max_deg: 4
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 11
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9807, paper window 0.9918; touchdown delay mean 1.7 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 6.8 ms, p95 10 ms; missed 0, false 0, bounces 2; roll 2.40 deg, pitch 2.14 deg;
    # settled-swing RMS continuous/discrete 9.54/9.94 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.200 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.97
    paper_accuracy_min: 0.981
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 17
    missed_max: 2
    false_detections_max: 7
    roll_max_deg: 5
    pitch_max_deg: 4
    settled_swing_rms_discrete_max_N: 11
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.17   # 90 % of the measured mean speed
