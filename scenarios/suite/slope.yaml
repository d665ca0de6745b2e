# An 8 degree incline.
name: slope
description: >
  Trotting at 0.3 m/s up an 8 degree incline along +x (a plane through the origin; the robot
  starts level on it, lowest foot at the ground, and settles in the first second).
duration: 5.0
settle: 1.0
seed: 8
terrain: {kind: slope, angle_deg: 8}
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
    # measured: accuracy 0.9809, paper window 0.9946; touchdown delay mean 2.1 ms, p95 3 ms, max 3 ms;
    # lift-off delay mean 7.4 ms, p95 10 ms; missed 0, false 1, bounces 0; roll 0.33 deg, pitch 0.50 deg;
    # settled-swing RMS continuous/discrete 9.05/9.19 N (ratio 0.99; paper 8.7 / 4.1 = 2.1); mean vx 0.297 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.97
    paper_accuracy_min: 0.984
    touchdown_delay_mean_max_ms: 7
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 12
    liftoff_delay_p95_max_ms: 15
    missed_max: 2
    false_detections_max: 8
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9804, paper window 0.9942; touchdown delay mean 2.3 ms, p95 3 ms, max 3 ms;
    # lift-off delay mean 7.5 ms, p95 9 ms; missed 0, false 1, bounces 0; roll 1.45 deg, pitch 0.57 deg;
    # settled-swing RMS continuous/discrete 9.13/9.27 N (ratio 0.99; paper 8.7 / 4.1 = 2.1); mean vx 0.301 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.97
    paper_accuracy_min: 0.984
    touchdown_delay_mean_max_ms: 7
    touchdown_delay_p95_max_ms: 8
    liftoff_delay_mean_max_ms: 12
    liftoff_delay_p95_max_ms: 15
    missed_max: 2
    false_detections_max: 9
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
