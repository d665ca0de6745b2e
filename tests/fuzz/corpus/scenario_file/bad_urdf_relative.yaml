robot: {urdf: zero_mass.urdf}
