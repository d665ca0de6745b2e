expect:
  falls: 1
  event: {accuracy_min: 0.9}
