# The paper's trot with the plant inside the plant FMU (footfall_plant_fmi3.fmu, built next to
# footfall): footfall's master loop steps the FMU through its importer (fmu::FmuPlant) instead of
# the in-process plant, and the trace is byte-identical to the in-process run's. Compare:
#   build/scenarios/footfall run examples/plant_fmu_in_the_loop/trot_plant_fmu.yaml --out /tmp/fmu
#   build/scenarios/footfall run examples/plant_fmu_in_the_loop/trot_plant_fmu.yaml \
#     --set plant.backend=in_process --out /tmp/inproc
name: trot_plant_fmu
duration: 4.0
settle: 1.0
dt: 0.001
seed: 1
terrain: {kind: flat}
gait: {type: trot, period: 0.8, duty: 0.5, t0: 0.3}
command: {v_forward: 0.0, v_lateral: 0.0, yaw_rate: 0.0}
modes: [timed]
plant: {backend: fmi3}
