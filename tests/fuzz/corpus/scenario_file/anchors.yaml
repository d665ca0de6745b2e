base: &gains [60, 60, 400]
duration: &d 2
settle: 0.5
controller:
  balance: {kp_p: *gains, kd_p: 25}
  swing: &sw {apex_height: 0.08}
