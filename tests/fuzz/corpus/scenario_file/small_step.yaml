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

# Expected metrics, set from a measured run (footfall suite; every run is deterministic, so
# these bounds only move when the code does): accuracy 1 percentage point below the
# measurement, touchdown delays 25 % + 2 ms (mean) or + 5 ms (max) above, missed/false
# counts 50 % + 2 above, roll/pitch 50 % + 1 deg above, the discrete observer's
# settled-swing RMS 1 N above. A regression of the detector, the observer or the
# controller breaks them; an improvement passes (one-sided bounds).
expect:
  rejected_max: 0
  timed:
    # measured: accuracy 0.9719; touchdown delay mean 1.6 ms, max 4 ms;
    # missed 0, false 0; roll 1.35 deg, pitch 1.29 deg;
    # settled-swing RMS continuous/discrete 8.66/8.78 N; mean vx 0.300 m/s
    falls: 0
    accuracy_min: 0.961
    touchdown_delay_mean_max_ms: 5
    touchdown_delay_max_ms: 10
    missed_max: 2
    false_detections_max: 2
    roll_max_deg: 4
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9653; touchdown delay mean 3.2 ms, max 6 ms;
    # missed 0, false 0; roll 0.94 deg, pitch 0.90 deg;
    # settled-swing RMS continuous/discrete 8.67/8.79 N; mean vx 0.300 m/s
    falls: 0
    accuracy_min: 0.955
    touchdown_delay_mean_max_ms: 7
    touchdown_delay_max_ms: 13
    missed_max: 2
    false_detections_max: 2
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
