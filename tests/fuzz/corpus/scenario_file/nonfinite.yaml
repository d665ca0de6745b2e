duration: .inf
settle: .nan
seed: -1
dt: 1e-400
