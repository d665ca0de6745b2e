# Like the paper's hardware experiment (Section V-B, Figs. 8, 9, 11).
name: foot_bounce
description: >
  The slow trot of the simulation study (0.8 s period) walking at 0.2 m/s over a low 3 cm
  plate (the "force plate", x 0.45-0.75 m) under the right feet' touchdown region: contact
  comes earlier and higher than scheduled, and the foot can bounce off it.
duration: 5.0
settle: 0.5
seed: 7
terrain:
  kind: boxes
  blocks:
    - {x_min: 0.45, x_max: 0.75, y_min: -0.30, y_max: -0.05, top: 0.03}
gait: {type: trot, period: 0.8, t0: 0.3}
command: {v_forward: 0.2}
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
    # measured: accuracy 0.9515; touchdown delay mean 16.2 ms, max 52 ms;
    # missed 3, false 12; roll 3.91 deg, pitch 1.89 deg;
    # settled-swing RMS continuous/discrete 7.99/8.03 N; mean vx 0.199 m/s
    falls: 0
    accuracy_min: 0.941
    touchdown_delay_mean_max_ms: 23
    touchdown_delay_max_ms: 71
    missed_max: 7
    false_detections_max: 20
    roll_max_deg: 7
    pitch_max_deg: 4
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.17   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9396; touchdown delay mean 12.9 ms, max 53 ms;
    # missed 4, false 31; roll 1.99 deg, pitch 0.98 deg;
    # settled-swing RMS continuous/discrete 8.00/8.03 N; mean vx 0.200 m/s
    falls: 0
    accuracy_min: 0.929
    touchdown_delay_mean_max_ms: 19
    touchdown_delay_max_ms: 72
    missed_max: 8
    false_detections_max: 49
    roll_max_deg: 4
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    vx_min_m_s: 0.17   # 90 % of the measured mean speed
