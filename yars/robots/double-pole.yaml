# The double pole balancing problem with velocities (Wieland 1991; the benchmark of Stanley &
# Miikkulainen 2002, NEAT): a 1 m pole of 0.1 kg and a 0.1 m pole of 0.01 kg hinged on a 1 kg cart,
# pushed with +-10 N on a track of +-2.4 m, each pole failing beyond 36 degrees; RK4, two steps of
# 0.01 s per action (0.02 s). The network sees all six state values. Schema: docs/robot.md.
robot: double-pole
control_period_s: 0.02
physics:
  substeps: 2          # RK4 steps per action, tau = 0.01 s
  gravity: -9.8
sensors:
  noise_sigma: 0
fall:
  max_tilt_rad: 0.628329   # 36 degrees: a pole beyond it has failed
cart_pole:
  poles: 2
  cart_mass_kg: 1.0
  pole_mass_kg: [0.1, 0.01]
  pole_length_m: [1.0, 0.1]
  force_n: 10
  cart_friction: 0.0005
  pole_friction: 0.000002
  track_half_m: 2.4
  start_angle_rad: 0.07      # the long pole starts at 4 degrees (NEAT's code), all else at rest
  sensor_scale: {x_m: 4.8, v_m_s: 2, angle_rad: 0.52, omega_rad_s: 2}
