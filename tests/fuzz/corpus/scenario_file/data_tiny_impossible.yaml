# Fixture: a tiny scenario with an impossible expectation (perfect detection).
name: tiny_impossible
duration: 1.0
settle: 0.3
seed: 12
gait: {type: trot, period: 0.5, t0: 0.2}
modes: [timed]
expect:
  falls: 0
  accuracy_min: 1.0
