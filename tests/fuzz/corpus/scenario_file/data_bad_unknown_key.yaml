# Fixture: an unknown (misspelt) key.
name: bad_unknown_key
duration: 1.0
estimator:
  observer: discrete
  cutof_hz: 15
