# footfall's own FMI 3 estimator FMU, connected through the estimator slot like any other FMU
# (estimator.external_fmu) instead of `backend: fmi3`: its parameters keep their start values
# (Table I, as footfall_estimator.yaml) except start_in_stance, which the loop sets for its own
# estimators (the robot starts standing). The row equals footfall_estimator's. The path is
# relative to this file (a build in ./build).
name: footfall_fmu_in_slot
description: >
  The paper trot (timed mode) with footfall's FMI 3 estimator FMU through the estimator slot.
duration: 6.0
settle: 1.0
dt: 0.001
seed: 1
terrain: {kind: flat}
gait: {type: trot, period: 0.8, duty: 0.5, t0: 0.3}
command: {v_forward: 0.0, v_lateral: 0.0, yaw_rate: 0.0}
modes: [timed]
estimator:
  external_fmu: ../../build/footfall_estimator_fmi3.fmu
  parameters: {start_in_stance: true}
