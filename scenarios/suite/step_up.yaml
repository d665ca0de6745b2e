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
    # measured: accuracy 0.9856, paper window 0.9962; touchdown delay mean 1.1 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 6.1 ms, p95 8 ms; missed 0, false 1, bounces 0; roll 4.38 deg, pitch 2.40 deg;
    # settled-swing RMS continuous/discrete 10.30/10.77 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.300 m/s
    # bounds from the worst of 3 runs (nominal, integrator rtol 0.9x and 1.1x)
    falls: 0
    accuracy_min: 0.975
    paper_accuracy_min: 0.985
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 14
    missed_max: 2
    false_detections_max: 6
    roll_max_deg: 8
    pitch_max_deg: 5
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9769, paper window 0.9854; touchdown delay mean 1.7 ms, p95 2 ms, max 4 ms;
    # lift-off delay mean 6.7 ms, p95 12 ms; missed 1, false 5, bounces 4; roll 3.93 deg, pitch 4.21 deg;
    # settled-swing RMS continuous/discrete 10.31/10.77 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.296 m/s
    # bounds from the worst of 3 runs (nominal, integrator rtol 0.9x and 1.1x)
    falls: 0
    accuracy_min: 0.965
    paper_accuracy_min: 0.974
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 18
    missed_max: 3
    false_detections_max: 11
    roll_max_deg: 7
    pitch_max_deg: 7
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
