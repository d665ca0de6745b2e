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
    # measured: accuracy 0.9848, paper window 0.9951; touchdown delay mean 0.5 ms, max 2 ms; lift-off delay mean 5.9 ms;
    # missed 0, false 2, bounces 2; roll 4.34 deg, pitch 2.26 deg;
    # settled-swing RMS continuous/discrete 10.27/10.73 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.301 m/s
    falls: 0
    accuracy_min: 0.974
    paper_accuracy_min: 0.985
    touchdown_delay_mean_max_ms: 5
    touchdown_delay_max_ms: 17
    liftoff_delay_mean_max_ms: 10
    missed_max: 2
    false_detections_max: 5
    roll_max_deg: 8
    pitch_max_deg: 4
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9685, paper window 0.9760; touchdown delay mean 2.0 ms, max 7 ms; lift-off delay mean 7.6 ms;
    # missed 0, false 1, bounces 7; roll 3.33 deg, pitch 3.65 deg;
    # settled-swing RMS continuous/discrete 10.30/10.77 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.298 m/s
    falls: 0
    accuracy_min: 0.958
    paper_accuracy_min: 0.965
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_max_ms: 22
    liftoff_delay_mean_max_ms: 12
    missed_max: 2
    false_detections_max: 4
    roll_max_deg: 6
    pitch_max_deg: 6
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.26   # 90 % of the measured mean speed
