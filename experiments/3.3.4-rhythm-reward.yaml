# Thesis 3.3.4, variant (session 11): as 3.3.4-coupling-fixed-legs.yaml (empty start module, as the
# thesis), with a reward for the ports' rhythm: +0.2 a direction change of the ports, and -2.2 a
# change beyond 4 Hz (net -2), so a 2.5 Hz module earns about +24 a trial, a silent one nothing and a
# 14 Hz one pays about -900. Seed 1, 150 generations: no gait, the
# module ends silent (docs/results.md, experiment 3.3.4).
#   build/bin/isee replicate experiments/3.3.4-rhythm-reward.yaml --seeds 1 --run-dir runs/3.3.4-rhythm --generations 150
robot: aibo
seed: 1
workers: 2
budget:
  generations: 1000
pairing: best         # only the module evolves: every team is a module and the fixed legs
evaluation:
  steps: 750            # 6 s at 125 Hz
  trials: 2
  seeding: shared
  fitness:
    - {kind: signed_square_sum, channel: x, weight: 1}
    - {kind: final, channel: fell, weight: -100}
    - {kind: sum_of_squares, channel: y, weight: -10}
    - {kind: direction_changes, channel: "*.cmd", weight: -0.02, deadband: 0.02}
    - {kind: sum, channel: "*.paw_slip", weight: -1}
    - {kind: direction_changes, channel: "@cpg_*", weight: 0.2, deadband: 0.05, name: rhythm}  # +0.2 a change of the ports
    - {kind: direction_changes, channel: "@cpg_*", weight: -2.2, deadband: 0.05, free_hz: 4}  # net -2 a change beyond 4 Hz
  sensor_noise: 0.01
  contact_sensors: false
  randomization: {body_mass: 0.1, motor_strength: 0.2}
  fall: {min_height_m: 0.12, max_tilt_rad: 0.5}
populations:
  - name: fore_leg
    start: ../examples/gaits/frozen-cpg-fore_leg.json
    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2, keep_best: 1}
  - name: hind_leg
    start: ../examples/gaits/frozen-cpg-hind_leg.json
    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2, keep_best: 1}
  - name: coupling
    start: networks/coupling-empty.json
    params: {target_size: 30, min_size: 6, max_size: 90, keep_best: 1, fitness_memory: 0.8, cost_neuron: 0, cost_synapse: 0,
             p_insert_neuron: 0.05, connectivity: 0.5, p_insert_synapse: 0.05, p_delete_neuron: 0.05,
             p_delete_synapse: 0.05, max_hidden: 8, p_bias: 0.4, sigma_bias: 0.1, p_weight: 0.5,
             sigma_weight: 0.5}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: coupling, instance: coupling}
