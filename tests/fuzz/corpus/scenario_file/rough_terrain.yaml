# Random rough ground (paper Section V-A: "on random rough terrain").
name: rough_terrain
description: >
  Trotting forward at 0.2 m/s over seeded random rough ground (Gaussian spectrum, 1.5 cm RMS
  height, 25 cm correlation length): the feet land above and below the height model's mean.
duration: 5.0
settle: 1.0
seed: 2
terrain: {kind: rough, amplitude: 0.015, correlation_length: 0.25, seed: 7}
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
    # measured: accuracy 0.9661; touchdown delay mean 2.5 ms, max 21 ms;
    # missed 1, false 5; roll 0.93 deg, pitch 0.78 deg;
    # settled-swing RMS continuous/discrete 8.34/8.48 N; mean vx 0.201 m/s
    falls: 0
    accuracy_min: 0.956
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_max_ms: 32
    missed_max: 4
    false_detections_max: 10
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9606; touchdown delay mean 5.1 ms, max 21 ms;
    # missed 1, false 2; roll 0.93 deg, pitch 1.08 deg;
    # settled-swing RMS continuous/discrete 8.30/8.45 N; mean vx 0.200 m/s
    falls: 0
    accuracy_min: 0.95
    touchdown_delay_mean_max_ms: 9
    touchdown_delay_max_ms: 32
    missed_max: 4
    false_detections_max: 5
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.18   # 90 % of the measured mean speed
