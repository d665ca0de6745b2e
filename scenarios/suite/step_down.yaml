# A 10 cm step down: the feet reach the scheduled touchdown in the air (late contacts).
name: step_down
description: >
  Trotting forward at 0.3 m/s down a 10 cm step at x = 0.5 m: the swing ends 10 cm above the
  new ground, so touchdown comes late; event mode keeps extending the leg (LateContact).
duration: 5.0
settle: 0.5
seed: 5
terrain: {kind: step, x_edge: 0.5, height_before: 0.0, height_after: -0.10}
gait: {type: trot, period: 0.5, t0: 0.3}
command: {v_forward: 0.3}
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
    # measured: accuracy 0.9826, paper window 0.9947; touchdown delay mean 1.0 ms, p95 3 ms, max 3 ms;
    # lift-off delay mean 6.7 ms, p95 9 ms; missed 0, false 3, bounces 1; roll 2.20 deg, pitch 1.88 deg;
    # settled-swing RMS continuous/discrete 8.91/9.08 N (ratio 0.98; paper 8.7 / 4.1 = 2.1); mean vx 0.304 m/s
    # bounds from the worst of 3 runs (nominal, integrator rtol 0.9x and 1.1x)
    falls: 0
    accuracy_min: 0.972
    paper_accuracy_min: 0.984
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 15
    missed_max: 2
    false_detections_max: 8
    roll_max_deg: 4
    pitch_max_deg: 4
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9772, paper window 0.9843; touchdown delay mean 0.9 ms, p95 3 ms, max 3 ms;
    # lift-off delay mean 5.9 ms, p95 11 ms; missed 0, false 7, bounces 8; roll 5.64 deg, pitch 6.51 deg;
    # settled-swing RMS continuous/discrete 9.12/9.33 N (ratio 0.98; paper 8.7 / 4.1 = 2.1); mean vx 0.317 m/s
    # bounds from the worst of 3 runs (nominal, integrator rtol 0.9x and 1.1x)
    falls: 0
    accuracy_min: 0.967
    paper_accuracy_min: 0.974
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 17
    missed_max: 2
    false_detections_max: 14
    roll_max_deg: 9
    pitch_max_deg: 11
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.28   # 90 % of the measured mean speed
