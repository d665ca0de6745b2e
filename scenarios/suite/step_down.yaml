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
    # measured: accuracy 0.9830, paper window 0.9947; touchdown delay mean 0.8 ms, p95 2 ms, max 3 ms;
    # lift-off delay mean 6.6 ms, p95 9 ms; missed 0, false 0, bounces 2; roll 4.53 deg, pitch 2.57 deg;
    # settled-swing RMS continuous/discrete 9.02/9.18 N (ratio 0.98; paper 8.7 / 4.1 = 2.1); mean vx 0.302 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.971
    paper_accuracy_min: 0.983
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 14
    missed_max: 2
    false_detections_max: 7
    roll_max_deg: 8
    pitch_max_deg: 5
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9771, paper window 0.9843; touchdown delay mean 1.7 ms, p95 3 ms, max 4 ms;
    # lift-off delay mean 5.9 ms, p95 11 ms; missed 0, false 7, bounces 3; roll 5.74 deg, pitch 6.45 deg;
    # settled-swing RMS continuous/discrete 9.07/9.27 N (ratio 0.98; paper 8.7 / 4.1 = 2.1); mean vx 0.319 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.965
    paper_accuracy_min: 0.971
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 18
    missed_max: 2
    false_detections_max: 20
    roll_max_deg: 11
    pitch_max_deg: 11
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.28   # 90 % of the measured mean speed
