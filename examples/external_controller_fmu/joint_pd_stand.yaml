# A third-party controller FMU in footfall's loop (the controller slot,
# fmu/include/footfall/fmu/slot_controller.hpp): the test FMU tests/fmu/joint_pd (FMI 3.0, a
# joint PD tau = kp (q_nom - q) - kd qd holding Cheetah 3's stand pose, no gravity
# feed-forward) holds the embedded Cheetah 3 standing; footfall's estimator keeps running on
# the gait schedule. The path is relative to this file (a build in ./build); for another build
# folder: --set controller.external_fmu=BUILD/tests/joint_pd_fmi3.fmu
name: joint_pd_stand
description: >
  Cheetah 3 standing under the joint PD test FMU (kp 300 N m/rad, kd 8 N m s/rad, nominal
  (0, -0.8, 1.6) rad per leg).
duration: 4.0
settle: 1.0
dt: 0.001
seed: 1
terrain: {kind: flat}
command: {v_forward: 0.0, v_lateral: 0.0, yaw_rate: 0.0}
modes: [timed]
controller:
  external_fmu: ../../build/tests/joint_pd_fmi3.fmu
  parameters: {kp: 300, kd: 8, q_nom_abad: 0, q_nom_hip: -0.8, q_nom_knee: 1.6}
