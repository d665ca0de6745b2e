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

# Expected metrics, set from a measured run (footfall suite; every run is deterministic, so
# these bounds only move when the code does): accuracy 1 percentage point below the
# measurement, touchdown delays 25 % + 2 ms (mean) or + 5 ms (max) above, missed/false
# counts 50 % + 2 above, roll/pitch 50 % + 1 deg above, the discrete observer's
# settled-swing RMS 1 N above. A regression of the detector, the observer or the
# controller breaks them; an improvement passes (one-sided bounds).
expect:
  rejected_max: 0
  timed:
    # measured: accuracy 0.9507; touchdown delay mean 7.5 ms, max 32 ms;
    # missed 7, false 13; roll 1.49 deg, pitch 0.67 deg;
    # settled-swing RMS continuous/discrete 8.11/8.16 N; mean vx 0.300 m/s
    falls: 0
    accuracy_min: 0.94
    touchdown_delay_mean_max_ms: 12
    touchdown_delay_max_ms: 45
    missed_max: 13
    false_detections_max: 22
    roll_max_deg: 4
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9338; touchdown delay mean 13.1 ms, max 83 ms;
    # missed 6, false 4; roll 3.43 deg, pitch 4.28 deg;
    # settled-swing RMS continuous/discrete 7.99/8.04 N; mean vx 0.302 m/s
    falls: 0
    accuracy_min: 0.923
    touchdown_delay_mean_max_ms: 19
    touchdown_delay_max_ms: 109
    missed_max: 11
    false_detections_max: 8
    roll_max_deg: 7
    pitch_max_deg: 8
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
