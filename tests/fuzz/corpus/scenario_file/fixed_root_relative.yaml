robot: {urdf: fixed_root.urdf, legs: {FR: {joints: [a, b, c]}}}
