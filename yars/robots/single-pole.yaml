# The single pole balancing problem (Barto, Sutton & Anderson 1983, as the double pole's equations
# give it for one pole): a 1 m pole of 0.1 kg on a 1 kg cart, +-10 N, track +-2.4 m, failing beyond
# 12 degrees as in Barto et al. (the double pole allows 36); RK4, two steps of 0.01 s per action.
# Schema: docs/robot.md.
robot: single-pole
control_period_s: 0.02
physics:
  substeps: 2
  gravity: -9.8
sensors:
  noise_sigma: 0
fall:
  max_tilt_rad: 0.2094395   # 12 degrees, as Barto et al.
cart_pole:
  poles: 1
  cart_mass_kg: 1.0
  pole_mass_kg: [0.1]
  pole_length_m: [1.0]
  force_n: 10
  cart_friction: 0.0005
  pole_friction: 0.000002
  track_half_m: 2.4
  start_angle_rad: 0.07
  sensor_scale: {x_m: 4.8, v_m_s: 2, angle_rad: 0.52, omega_rad_s: 2}
