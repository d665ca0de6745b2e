robot:
  urdf: fixed_rl_knee.urdf
  legs:
    RL: {joints: [RL_abad_joint, RL_hip_joint, RL_knee_joint]}
