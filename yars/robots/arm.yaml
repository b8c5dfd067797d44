# Side file of the tiny test robot (arm.urdf): a base with one hinged arm. Schema: docs/robot.md.
robot: arm
urdf: arm.urdf
control_period_s: 0.008
physics:
  substeps: 2
servo:
  kp: 20.0
  kd: 0.5
sensors:
  noise_sigma: 0.01
contact:
  threshold_n: 0.5
  sensors:
    - {name: tip, link: tip}
fall:
  min_height_m: -1.0             # the base cannot fall
  max_tilt_rad: 1.5
