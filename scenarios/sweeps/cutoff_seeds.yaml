# An example sweep (see scenarios/include/footfall/scenarios/sweep.hpp and the README's
# "Sweeps and clusters"): the paper trot, shortened to 4 s, over 5 observer cutoffs and 4
# sensor-noise seeds, both control modes: 5 x 4 x 2 = 40 runs.
#   footfall sweep scenarios/sweeps/cutoff_seeds.yaml --out sweep-out -j 2
#   footfall merge sweep-out
name: cutoff_seeds
base: ../suite/paper_flat_trot.yaml
modes: [timed, event]
set:
  duration: 4
grid:
  estimator.cutoff_hz: [5, 10, 15, 30, 60]
  seed: range(0, 4)
