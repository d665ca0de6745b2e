# Fixture: a value of the wrong type.
name: bad_wrong_type
duration: 1.0
gait:
  type: trot
  period: slow
