robot: tuned-minimal
urdf: ok_minimal.urdf
sensors: {noise_sigma: 0.05}
contact:
  sensors:
    - {name: pole, link: pole}
