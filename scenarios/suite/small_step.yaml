# A small step (paper Section V-A: "up a small step").
name: small_step
description: >
  Trotting forward at 0.3 m/s up a 4 cm step (edge at x = 0.5 m, smoothed over 2 cm): the
  front feet meet it about 0.7 s into the gait, the hind feet about 2.7 s.
duration: 5.0
settle: 0.5
seed: 3
terrain: {kind: step, x_edge: 0.5, height_before: 0.0, height_after: 0.04}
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
    # measured: accuracy 0.9844, paper window 0.9971; touchdown delay mean 1.1 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 6.7 ms, p95 8 ms; missed 0, false 0, bounces 0; roll 0.90 deg, pitch 0.91 deg;
    # settled-swing RMS continuous/discrete 10.11/10.58 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.304 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.974
    paper_accuracy_min: 0.986
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 14
    missed_max: 2
    false_detections_max: 6
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9833, paper window 0.9951; touchdown delay mean 1.5 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 6.3 ms, p95 8 ms; missed 0, false 3, bounces 0; roll 1.09 deg, pitch 1.18 deg;
    # settled-swing RMS continuous/discrete 10.11/10.58 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.303 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.972
    paper_accuracy_min: 0.984
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 14
    missed_max: 2
    false_detections_max: 8
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
