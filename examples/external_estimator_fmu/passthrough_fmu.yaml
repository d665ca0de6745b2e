# A third-party contact-estimator FMU in footfall's loop (the estimator slot,
# fmu/include/footfall/fmu/slot_estimator.hpp): the test FMU tests/fmu/passthrough (FMI 3.0,
# s_hat = the scheduled contact s_phi, the baseline MIT's public code uses) on the same trot
# as footfall_estimator.yaml. The path is relative to this file (a build in ./build); for
# another build folder: --set estimator.external_fmu=BUILD/tests/passthrough_contact_fmi3.fmu
# Timed mode only: the FMU has no FSM-mode output for the event-based controller.
name: passthrough_fmu
description: >
  The paper trot (timed mode) with the schedule pass-through test FMU as the contact
  estimator.
duration: 6.0
settle: 1.0
dt: 0.001
seed: 1
terrain: {kind: flat}
gait: {type: trot, period: 0.8, duty: 0.5, t0: 0.3}
command: {v_forward: 0.0, v_lateral: 0.0, yaw_rate: 0.0}
modes: [timed]
estimator:
  external_fmu: ../../build/tests/passthrough_contact_fmi3.fmu
  parameters: {lag_samples: 0}
