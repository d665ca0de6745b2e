terrain:
  kind: composite
  parts:
    - kind: composite
      parts:
        - kind: composite
          parts: [{kind: flat}, {kind: step}, {kind: rough, num_waves: 8}]
        - {kind: slope, angle_deg: 5}
