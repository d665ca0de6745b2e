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
    # measured: accuracy 0.9852, paper window 0.9960; touchdown delay mean 0.9 ms, max 2 ms; lift-off delay mean 6.0 ms;
    # missed 0, false 1, bounces 3; roll 1.71 deg, pitch 1.15 deg;
    # settled-swing RMS continuous/discrete 9.48/9.88 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.201 m/s
    falls: 0
    accuracy_min: 0.975
    paper_accuracy_min: 0.986
    touchdown_delay_mean_max_ms: 5
    touchdown_delay_max_ms: 17
    liftoff_delay_mean_max_ms: 10
    missed_max: 2
    false_detections_max: 4
    roll_max_deg: 4
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 11
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9786, paper window 0.9886; touchdown delay mean 1.9 ms, max 3 ms; lift-off delay mean 6.6 ms;
    # missed 0, false 0, bounces 2; roll 2.28 deg, pitch 2.06 deg;
    # settled-swing RMS continuous/discrete 9.53/9.93 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.201 m/s
    falls: 0
    accuracy_min: 0.968
    paper_accuracy_min: 0.978
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_max_ms: 18
    liftoff_delay_mean_max_ms: 11
    missed_max: 2
    false_detections_max: 3
    roll_max_deg: 4
    pitch_max_deg: 4
    settled_swing_rms_discrete_max_N: 11
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
