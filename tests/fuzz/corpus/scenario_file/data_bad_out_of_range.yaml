# Fixture: a value out of its range.
name: bad_out_of_range
duration: 1.0
estimator:
  observer: discrete
  cutoff_hz: 900
