# Random rough ground (paper Section V-A: "on random rough terrain").
name: rough_terrain
description: >
  Trotting forward at 0.2 m/s over seeded random rough ground (Gaussian spectrum, 1.5 cm RMS
  height, 25 cm correlation length): the feet land above and below the height model's mean.
duration: 5.0
settle: 1.0
seed: 2
terrain: {kind: rough, amplitude: 0.015, correlation_length: 0.25, seed: 7}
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
    # measured: accuracy 0.9838, paper window 0.9969; touchdown delay mean 1.2 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 6.8 ms, p95 9 ms; missed 0, false 1, bounces 0; roll 0.67 deg, pitch 0.59 deg;
    # settled-swing RMS continuous/discrete 9.53/9.91 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.201 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.973
    paper_accuracy_min: 0.986
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 15
    missed_max: 2
    false_detections_max: 8
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 11
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9834, paper window 0.9953; touchdown delay mean 1.8 ms, p95 2 ms, max 3 ms;
    # lift-off delay mean 6.4 ms, p95 9 ms; missed 0, false 1, bounces 0; roll 0.79 deg, pitch 0.84 deg;
    # settled-swing RMS continuous/discrete 9.47/9.86 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.201 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.972
    paper_accuracy_min: 0.985
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 11
    liftoff_delay_p95_max_ms: 14
    missed_max: 2
    false_detections_max: 8
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 11.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
