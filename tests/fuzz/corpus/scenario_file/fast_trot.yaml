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

# Expected metrics, set from a measured run (footfall suite; every run is deterministic, so
# these bounds only move when the code does): accuracy 1 percentage point below the
# measurement, touchdown delays 25 % + 2 ms (mean) or + 5 ms (max) above, missed/false
# counts 50 % + 2 above, roll/pitch 50 % + 1 deg above, the discrete observer's
# settled-swing RMS 1 N above. A regression of the detector, the observer or the
# controller breaks them; an improvement passes (one-sided bounds).
expect:
  rejected_max: 0
  timed:
    # measured: accuracy 0.9557; touchdown delay mean 4.2 ms, max 22 ms;
    # missed 0, false 1; roll 0.70 deg, pitch 0.76 deg;
    # settled-swing RMS continuous/discrete 7.65/7.73 N; mean vx 0.504 m/s
    falls: 0
    accuracy_min: 0.945
    touchdown_delay_mean_max_ms: 8
    touchdown_delay_max_ms: 33
    missed_max: 2
    false_detections_max: 4
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 9
    settled_swing_rms_ratio_min: 0.9   # paper 8.7 / 4.1 = 2.1; we measure 0.99 (README)
    vx_min_m_s: 0.45   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9504; touchdown delay mean 6.4 ms, max 22 ms;
    # missed 0, false 1; roll 0.89 deg, pitch 0.85 deg;
    # settled-swing RMS continuous/discrete 7.76/7.82 N; mean vx 0.504 m/s
    falls: 0
    accuracy_min: 0.94
    touchdown_delay_mean_max_ms: 10
    touchdown_delay_max_ms: 33
    missed_max: 2
    false_detections_max: 4
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 9
    settled_swing_rms_ratio_min: 0.9   # paper 8.7 / 4.1 = 2.1; we measure 0.99 (README)
    vx_min_m_s: 0.45   # 90 % of the measured mean speed
