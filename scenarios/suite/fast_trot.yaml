# A faster trot on flat ground.
name: fast_trot
description: >
  0.5 m/s forward on flat ground with a 0.4 s trot: the more dynamic gait, where the paper
  expects the discrete-time observer's advantage to grow.
duration: 4.0
settle: 1.0
seed: 9
terrain: {kind: flat}
gait: {type: trot, period: 0.4, t0: 0.3}
command: {v_forward: 0.5}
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
    # measured: accuracy 0.9773, paper window 0.9777; touchdown delay mean 1.2 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 7.9 ms, p95 9 ms; missed 0, false 0, bounces 0; roll 0.44 deg, pitch 0.45 deg;
    # settled-swing RMS continuous/discrete 9.19/9.52 N (ratio 0.97; paper 8.7 / 4.1 = 2.1); mean vx 0.508 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.966
    paper_accuracy_min: 0.966
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 13
    liftoff_delay_p95_max_ms: 15
    missed_max: 2
    false_detections_max: 7
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 11
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.45   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9773, paper window 0.9776; touchdown delay mean 1.7 ms, p95 2 ms, max 2 ms;
    # lift-off delay mean 7.3 ms, p95 9 ms; missed 0, false 1, bounces 0; roll 0.58 deg, pitch 0.51 deg;
    # settled-swing RMS continuous/discrete 9.26/9.58 N (ratio 0.97; paper 8.7 / 4.1 = 2.1); mean vx 0.506 m/s
    # bounds from the worst of 9 runs (nominal and the integrator's rtol moved by up to +-10 %)
    falls: 0
    accuracy_min: 0.966
    paper_accuracy_min: 0.966
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_p95_max_ms: 7
    liftoff_delay_mean_max_ms: 12
    liftoff_delay_p95_max_ms: 15
    missed_max: 2
    false_detections_max: 10
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 11
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.45   # 90 % of the measured mean speed
