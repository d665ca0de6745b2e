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

# Expected metrics, set from a measured run (footfall suite; every run is deterministic, so
# these bounds only move when the code does): accuracy 1 percentage point below the
# measurement, touchdown delays 25 % + 2 ms (mean) or + 5 ms (max) above, missed/false
# counts 50 % + 2 above, roll/pitch 50 % + 1 deg above, the discrete observer's
# settled-swing RMS 1 N above. A regression of the detector, the observer or the
# controller breaks them; an improvement passes (one-sided bounds).
expect:
  rejected_max: 0
  timed:
    # measured: accuracy 0.9623; touchdown delay mean 8.0 ms, max 35 ms;
    # missed 0, false 9; roll 0.86 deg, pitch 0.72 deg;
    # settled-swing RMS continuous/discrete 7.97/7.94 N; mean vx 0.301 m/s
    falls: 0
    accuracy_min: 0.952
    touchdown_delay_mean_max_ms: 12
    touchdown_delay_max_ms: 49
    missed_max: 2
    false_detections_max: 16
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 9
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9251; touchdown delay mean 5.9 ms, max 40 ms;
    # missed 0, false 24; roll 2.22 deg, pitch 0.67 deg;
    # settled-swing RMS continuous/discrete 8.02/8.00 N; mean vx 0.305 m/s
    falls: 0
    accuracy_min: 0.915
    touchdown_delay_mean_max_ms: 10
    touchdown_delay_max_ms: 55
    missed_max: 2
    false_detections_max: 38
    roll_max_deg: 5
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 9
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
