# Like the paper's hardware experiment (Section V-B, Figs. 8, 9, 11).
name: foot_bounce
description: >
  The slow trot of the simulation study (0.8 s period) walking at 0.2 m/s over a low 3 cm
  plate (the "force plate", x 0.45-0.75 m) under the right feet' touchdown region: contact
  comes earlier and higher than scheduled, and the foot can bounce off it.
duration: 5.0
settle: 0.5
seed: 7
terrain:
  kind: boxes
  blocks:
    - {x_min: 0.45, x_max: 0.75, y_min: -0.30, y_max: -0.05, top: 0.03}
gait: {type: trot, period: 0.8, t0: 0.3}
command: {v_forward: 0.2}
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
    # measured: accuracy 0.9919, paper window 0.9921; touchdown delay mean 1.9 ms, p95 3 ms, max 3 ms;
    # lift-off delay mean 3.3 ms, p95 6 ms; missed 1, false 0, bounces 1; roll 1.43 deg, pitch 0.96 deg;
    # settled-swing RMS continuous/discrete 8.51/8.61 N (ratio 0.99; paper 8.7 / 4.1 = 2.1); mean vx 0.197 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.981
    paper_accuracy_min: 0.981
    touchdown_delay_mean_max_ms: 7
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 8
    liftoff_delay_p95_max_ms: 11
    missed_max: 4
    false_detections_max: 7
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.17   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9888, paper window 0.9873; touchdown delay mean 2.8 ms, p95 4 ms, max 4 ms;
    # lift-off delay mean 2.4 ms, p95 7 ms; missed 1, false 1, bounces 1; roll 1.50 deg, pitch 1.10 deg;
    # settled-swing RMS continuous/discrete 8.46/8.55 N (ratio 0.99; paper 8.7 / 4.1 = 2.1); mean vx 0.199 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.978
    paper_accuracy_min: 0.977
    touchdown_delay_mean_max_ms: 7
    touchdown_delay_p95_max_ms: 9
    liftoff_delay_mean_max_ms: 7
    liftoff_delay_p95_max_ms: 12
    missed_max: 5
    false_detections_max: 8
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.17   # 90 % of the measured mean speed
