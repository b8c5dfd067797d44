# The Aibo without paws: same URDF, the paw spheres dropped; the lower legs touch the ground with
# their capped ends and carry the contact sensors. Schema: docs/robot.md.
robot: aibo-nopaws
urdf: aibo.urdf
control_period_s: 0.008          # 125 Hz, the Aibo's joint frame rate (thesis 2.3.2)
# Thesis leg order: 1 right fore, 2 right hind, 3 left hind, 4 left fore; motors 1..3 per leg.
motors: [rf1, rf2, rf3, rh1, rh2, rh3, lh1, lh2, lh3, lf1, lf2, lf3]
capsule_links: [rf_lower, rh_lower, lh_lower, lf_lower]   # Table 2.1: capped cylinders
exclude_links: [rf_paw, rh_paw, lh_paw, lf_paw]
physics:
  substeps: 2                    # 2 x 4 ms dWorldStep per tick (convergence and speed: docs/robot.md)
  gravity: -9.81
  erp: 0.2
  cfm: 1.0e-5
  start_clearance_m: 0.001
servo:                           # tau = kp (q* - q) - kd qd, capped at <limit effort>
  kp: 20.0                       # N m/rad: 0.43 N m at 1.2 deg error
  kd: 0.2                        # N m s/rad: kd/kp = 10 ms servo time constant
  stop_margin_rad: 0.0873        # ODE stops 5 deg outside the command range (hardware limits)
sensors:
  noise_sigma: 0.01              # thesis 2.4.2: 1 % Gaussian noise
contact:
  enabled: true
  threshold_n: 0.5               # paw switch closes above 0.5 N normal force
  mu: 1.0
  kp: 10000.0                    # N/m ground stiffness
  kd: 200.0                      # N s/m (overdamped: no bouncing)
  max_contacts: 4
  sensors:
    - {name: rf, link: rf_lower}
    - {name: rh, link: rh_lower}
    - {name: lh, link: lh_lower}
    - {name: lf, link: lf_lower}
fall:
  min_height_m: 0.07             # trunk centre below 7 cm: lying on the ground
  max_tilt_rad: 1.0              # trunk tilted more than 57 deg
