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
    # measured: accuracy 0.9844, paper window 0.9970; touchdown delay mean 1.1 ms, max 2 ms; lift-off delay mean 6.6 ms;
    # missed 0, false 1, bounces 2; roll 0.86 deg, pitch 0.87 deg;
    # settled-swing RMS continuous/discrete 10.06/10.52 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.303 m/s
    falls: 0
    accuracy_min: 0.974
    paper_accuracy_min: 0.986
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_max_ms: 17
    liftoff_delay_mean_max_ms: 11
    missed_max: 2
    false_detections_max: 4
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9826, paper window 0.9940; touchdown delay mean 1.6 ms, max 2 ms; lift-off delay mean 6.3 ms;
    # missed 0, false 1, bounces 0; roll 0.96 deg, pitch 1.19 deg;
    # settled-swing RMS continuous/discrete 10.09/10.56 N (ratio 0.96; paper 8.7 / 4.1 = 2.1); mean vx 0.304 m/s
    falls: 0
    accuracy_min: 0.972
    paper_accuracy_min: 0.983
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_max_ms: 17
    liftoff_delay_mean_max_ms: 11
    missed_max: 2
    false_detections_max: 4
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 12
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.27   # 90 % of the measured mean speed
