# Thesis 3.3.4: connection module and fixed legs. The leg modules are taken from a well-performing
# controller and may not change (freeze: full); the coordination module starts empty
# (coupling-empty.json: only its ports) and is evolved from scratch. The thesis found a more complex
# CPG evolving, similar in shape, amplitude and phase to Fig. 3.5. The legs are those of
# examples/gaits/frozen-cpg.json (3.3.3 with the thesis's interneuron-only coupling, a gait at
# about 31 cm/s), so they hear the module only through their interneurons (thesis 3.2). The
# evaluation is 3.3.3's, plus eq. 3.2's penalty applied to the module's own outputs (the ports
# @cpg_*) above 4 Hz: without it, evolution found a 14 Hz oscillator that the legs turn into
# vibration, and with a cost on every change of the ports it found a silent module (both in
# docs/results.md). A rhythm up to 4 Hz is free (free_hz); each change beyond that costs 5.
#   build/bin/isee run experiments/3.3.4-coupling-fixed-legs.yaml --run-dir runs/3.3.4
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
    - {kind: direction_changes, channel: "@cpg_*", weight: -5, deadband: 0.05, free_hz: 4}  # 0 up to 4 Hz, about -2 400 at 14 Hz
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
