%YAML 1.2
---
name: !!str tagged
duration: !!float 3
seed: 0x10
record_trace: yes
description: |
  literal
  block
...
