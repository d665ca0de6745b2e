# A faster trot on flat ground.
name: fast_trot
description: >
  0.5 m/s forward on flat ground with a 0.4 s trot: the more dynamic gait, where the paper
  expects the discrete-time observer's advantage to grow.
duration: 4.0
settle: 1.0
seed: 9
terrain: {kind: flat}
gait: {type: trot, period: 0.4, t0: 0.3}
command: {v_forward: 0.5}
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
    # measured: accuracy 0.9781, paper window 0.9783; touchdown delay mean 1.3 ms, max 2 ms; lift-off delay mean 7.5 ms;
    # missed 0, false 1, bounces 0; roll 0.36 deg, pitch 0.52 deg;
    # settled-swing RMS continuous/discrete 9.09/9.41 N (ratio 0.97; paper 8.7 / 4.1 = 2.1); mean vx 0.507 m/s
    falls: 0
    accuracy_min: 0.968
    paper_accuracy_min: 0.968
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_max_ms: 17
    liftoff_delay_mean_max_ms: 12
    missed_max: 2
    false_detections_max: 4
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.45   # 90 % of the measured mean speed
  event:
    # measured: accuracy 0.9773, paper window 0.9777; touchdown delay mean 1.7 ms, max 2 ms; lift-off delay mean 7.3 ms;
    # missed 0, false 2, bounces 0; roll 0.57 deg, pitch 0.56 deg;
    # settled-swing RMS continuous/discrete 9.05/9.37 N (ratio 0.97; paper 8.7 / 4.1 = 2.1); mean vx 0.507 m/s
    falls: 0
    accuracy_min: 0.967
    paper_accuracy_min: 0.967
    touchdown_delay_mean_max_ms: 6
    touchdown_delay_max_ms: 17
    liftoff_delay_mean_max_ms: 12
    missed_max: 2
    false_detections_max: 5
    roll_max_deg: 3
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10.5
    settled_swing_rms_ratio_min: 0.85
    vx_min_m_s: 0.45   # 90 % of the measured mean speed
