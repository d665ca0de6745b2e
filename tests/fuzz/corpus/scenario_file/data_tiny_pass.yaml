# Fixture: a tiny scenario whose expectations hold.
name: tiny_pass
duration: 1.0
settle: 0.3
seed: 11
gait: {type: trot, period: 0.5, t0: 0.2}
modes: [timed]
expect:
  falls: 0
  accuracy_min: 0.5
