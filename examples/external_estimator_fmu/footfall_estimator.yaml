# footfall's own estimator (in process) on the paper's trot (scenarios/suite/paper_flat_trot.yaml,
# timed mode): the reference row beside passthrough_fmu.yaml, which differs only in the
# estimator. Run both: footfall suite examples/external_estimator_fmu
name: footfall_estimator
description: >
  The paper trot (timed mode) with footfall's contact-model-fusion estimator, Table I
  parameters, in process.
duration: 6.0
settle: 1.0
dt: 0.001
seed: 1
terrain: {kind: flat}
gait: {type: trot, period: 0.8, duty: 0.5, t0: 0.3}
command: {v_forward: 0.0, v_lateral: 0.0, yaw_rate: 0.0}
modes: [timed]
estimator:
  observer: discrete
  cutoff_hz: 15
  phase: {mu_c0: 0.0, var_c0: 0.05, mu_c1: 1.0, var_c1: 0.05,
          mu_cbar0: 0.0, var_cbar0: 0.05, mu_cbar1: 1.0, var_cbar1: 0.05}
  height: {mean: 0.0, variance: 0.1}
  force: {mean: 40.0, variance: 25.0}
  fusion: {var_w: 0.998, var_v1: 0.841, var_v2: 0.930}
