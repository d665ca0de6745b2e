# A 10 cm step up: early contacts on the riser and a ground 10 cm above the last stance.
name: step_up
description: >
  Trotting forward at 0.3 m/s (swing apex 15 cm) up a 10 cm step at x = 0.5 m.
duration: 5.0
settle: 0.5
seed: 4
terrain: {kind: step, x_edge: 0.5, height_before: 0.0, height_after: 0.10}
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
    # measured: accuracy 0.9641; touchdown delay mean 4.4 ms, max 23 ms;
    # missed 3, false 0; roll 7.92 deg, pitch 4.69 deg;
    # settled-swing RMS continuous/discrete 8.68/8.78 N; mean vx 0.300 m/s
    falls: 0
    accuracy_min: 0.954
    touchdown_delay_mean_max_ms: 8
    touchdown_delay_max_ms: 34
    missed_max: 7
    false_detections_max: 2
    roll_max_deg: 13
    pitch_max_deg: 9
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9499; touchdown delay mean 4.1 ms, max 23 ms;
    # missed 4, false 3; roll 1.65 deg, pitch 1.62 deg;
    # settled-swing RMS continuous/discrete 8.68/8.80 N; mean vx 0.300 m/s
    falls: 0
    accuracy_min: 0.939
    touchdown_delay_mean_max_ms: 8
    touchdown_delay_max_ms: 34
    missed_max: 8
    false_detections_max: 7
    roll_max_deg: 4
    pitch_max_deg: 4
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
