# The paper's simulation study (Section V-A, Fig. 7, Table I).
name: paper_flat_trot
description: >
  Slow, long-period trot in place (zero forward velocity and turn rate) on flat ground, the
  Table I contact-model parameters, the discrete-time observer at 15 Hz, 1 kHz sampling and
  the default (assumed Cheetah 3) sensor noise and encoder quantization.
duration: 6.0
settle: 1.0
dt: 0.001
seed: 1
terrain: {kind: flat}
gait: {type: trot, period: 0.8, duty: 0.5, t0: 0.3}
command: {v_forward: 0.0, v_lateral: 0.0, yaw_rate: 0.0}
modes: [timed, event]
estimator:
  observer: discrete
  cutoff_hz: 15
  phase: {mu_c0: 0.0, var_c0: 0.05, mu_c1: 1.0, var_c1: 0.05,
          mu_cbar0: 0.0, var_cbar0: 0.05, mu_cbar1: 1.0, var_cbar1: 0.05}
  height: {mean: 0.0, variance: 0.1}
  force: {mean: 40.0, variance: 25.0}
  fusion: {var_w: 0.998, var_v1: 0.841, var_v2: 0.930}

# Expected metrics, set from a measured run (footfall suite; every run is deterministic, so
# these bounds only move when the code does): accuracy 1 percentage point below the
# measurement, touchdown delays 25 % + 2 ms (mean) or + 5 ms (max) above, missed/false
# counts 50 % + 2 above, roll/pitch 50 % + 1 deg above, the discrete observer's
# settled-swing RMS 1 N above. A regression of the detector, the observer or the
# controller breaks them; an improvement passes (one-sided bounds).
expect:
  rejected_max: 0
  timed:
    # measured: accuracy 0.9422; touchdown delay mean 27.0 ms, max 51 ms;
    # missed 2, false 10; roll 2.34 deg, pitch 0.89 deg;
    # settled-swing RMS continuous/discrete 8.02/8.11 N; mean vx 0.001 m/s
    falls: 0
    accuracy_min: 0.932
    touchdown_delay_mean_max_ms: 36
    touchdown_delay_max_ms: 69
    missed_max: 5
    false_detections_max: 17
    roll_max_deg: 5
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    settled_swing_rms_ratio_min: 0.9   # paper 8.7 / 4.1 = 2.1; we measure 0.99 (README)
  event:
    # measured: accuracy 0.9337; touchdown delay mean 29.0 ms, max 50 ms;
    # missed 1, false 24; roll 2.35 deg, pitch 0.94 deg;
    # settled-swing RMS continuous/discrete 8.06/8.15 N; mean vx 0.001 m/s
    falls: 0
    accuracy_min: 0.923
    touchdown_delay_mean_max_ms: 39
    touchdown_delay_max_ms: 68
    missed_max: 4
    false_detections_max: 38
    roll_max_deg: 5
    pitch_max_deg: 3
    settled_swing_rms_discrete_max_N: 10
    settled_swing_rms_ratio_min: 0.9   # paper 8.7 / 4.1 = 2.1; we measure 0.99 (README)
