# An unexpected block: early contact during the scheduled swing.
name: unexpected_block
description: >
  Trotting forward at 0.2 m/s over a 6 cm block (x 0.5-0.8 m) under the right feet only: the
  right feet hit it before the scheduled touchdown (early contact), the left feet do not.
duration: 5.0
settle: 0.5
seed: 6
terrain:
  kind: boxes
  blocks:
    - {x_min: 0.5, x_max: 0.8, y_min: -0.35, y_max: -0.05, top: 0.06}
gait: {type: trot, period: 0.5, t0: 0.3}
command: {v_forward: 0.2}
controller:
  swing: {apex_height: 0.12}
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
    # measured: accuracy 0.9623; touchdown delay mean 4.0 ms, max 14 ms;
    # missed 3, false 2; roll 3.26 deg, pitch 2.20 deg;
    # settled-swing RMS continuous/discrete 8.30/8.44 N; mean vx 0.201 m/s
    falls: 0
    accuracy_min: 0.952
    touchdown_delay_mean_max_ms: 8
    touchdown_delay_max_ms: 23
    missed_max: 7
    false_detections_max: 5
    roll_max_deg: 6
    pitch_max_deg: 5
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9537; touchdown delay mean 5.6 ms, max 22 ms;
    # missed 3, false 3; roll 1.80 deg, pitch 1.88 deg;
    # settled-swing RMS continuous/discrete 8.36/8.50 N; mean vx 0.201 m/s
    falls: 0
    accuracy_min: 0.943
    touchdown_delay_mean_max_ms: 10
    touchdown_delay_max_ms: 33
    missed_max: 7
    false_detections_max: 7
    roll_max_deg: 4
    pitch_max_deg: 4
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
