name: all_sections
description: every section once
duration: 2
settle: 0.5
dt: 0.001
seed: 3
initial_clearance: 0.002
contact_force_threshold: 1
fall_height: 0.2
fall_angle_deg: 45
record_trace: false
modes: [timed, event]
robot:
  urdf: embedded
  joint_friction: false
  default_foot_radius: 0.02
  balance_inertia: false
  legs:
    FR: {foot: FR_foot, joints: [FR_abad_joint, FR_hip_joint, FR_knee_joint]}
    RL: {foot: RL_foot}
contact: {stiffness: 1e5, dissipation: 2, friction_coefficient: 0.8, slip_velocity: 0.02}
terrain:
  kind: composite
  parts:
    - {kind: step, x_edge: 0.3, height_before: 0, height_after: 0.05, smoothing_width: 0.02}
    - {kind: boxes, base_height: 0, edge_width: 0.02, blocks: [{x_min: 0, x_max: 1, y_min: -1, y_max: 1, top: 0.02}]}
    - {kind: slope, normal: [0.1, 0, 1], height_at_origin: 0}
    - {kind: rough, amplitude: 0.01, correlation_length: 0.2, seed: 5, num_waves: 16, mean_height: 0}
    - {kind: flat, height: 0}
gait: {type: walk, period: 0.8, duty: 0.75, offsets: [0, 0.5, 0.25, 0.75], t0: 0.1}
command: {v_forward: 0.1, v_lateral: 0, yaw_rate: 0, body_height: 0.479}
controller:
  max_accel: 1
  max_yaw_accel: 2
  swing: {apex_height: 0.08, touchdown_depth: 0.01, ff_mass: 1.5, kp: 3000, kd: [60, 60, 60], foothold_kv: 0.03, max_reach: 0.2}
  event: {extend_speed: 1, max_extend: 0.2, hold_kp: 700, hold_kd: 20}
  balance: {kp_p: [60, 60, 400], kd_p: 25, kp_R: 400, kd_w: 40, mu: 0.6, fz_min: 5, fz_max: 900, max_position_error: 0.1}
estimator:
  backend: in_process
  observer: integral
  cutoff_hz: 15
  phase: {mu_c0: 0, var_c0: 0.05, mu_c1: 1, var_c1: 0.05, mu_cbar0: 0, var_cbar0: 0.05, mu_cbar1: 1, var_cbar1: 0.05}
  height: {mean: 0, variance: 0.1}
  force: {mean: 40, variance: 25}
  fusion: {var_w: 0.998, var_v1: 0.841, var_v2: 0.930}
  hysteresis: {enabled: true, on_level: 0.5, off_level: 0.4}
  t_delay: 0.01
  search_timeout: 0.15
  force_map: {sigma_threshold: 0.02, damping_max: 0.02}
sensors:
  encoder_counts: 4096
  gear_ratio: [7.667, 7.667, 8.846]
  velocity_cutoff_hz: 100
  noise: {torque: 0.5, orientation: 1e-3, gyro: 1e-2, gyro_bias: 5e-3, position: 5e-3, velocity: 2e-2}
mismatch: {mass_scale: 1.1, inertia_scale: 0.9, com_offset: [0.01, 0, 0], added_damping: 0.1, added_friction: 0.2}
integrator: {rtol: 1e-3, atol_q: 1e-5, atol_u: 1e-2, max_steps: 20000, max_step: 0, restart_at_samples: false}
detection: {match_window: 0.02, min_stance: 0.005, bounce_gap: 0.05}
expect:
  falls: 0
  accuracy_min: 0.5
  touchdown_delay_mean_max_ms: 30
  vx_min_m_s: 0
  timed: {roll_max_deg: 10}
  event: {pitch_max_deg: 10, settled_swing_rms_ratio_min: 0}
