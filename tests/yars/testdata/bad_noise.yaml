urdf: ok_minimal.urdf
sensors: {noise_sigma: -0.1}
