# Thesis 3.3.2: imposed leg networks and a CPG, in the barrier environment. The legs start from
# the hand-designed networks of Fig. 3.6 (leg-fig3.6-*.json: CPG-driven pendulum swing, knee lift,
# the paw contact switch inhibiting the lift), each hearing the CPG only through its interneuron
# (port_wiring: interneuron, thesis 3.2); the CPG adapts as in 3.3.3. Against the vibration-like
# "gait" the thesis met here, its two countermeasures (thesis 3.3.2): low barriers across the path
# (Fig. 3.7) and eq. 3.2, which punishes direction changes of the leg movements. The fitness is the
# thesis's eq. 3.2 alone: with 3.3.3's extra terms (a fall charge, paw slip, sideways) the start,
# which falls on the barriers, lost to standing still, and the run never moved (docs/results.md).
# A fall still ends the trial (the thresholds of 3.3.3), which costs the distance not walked.
# Pairing and selection memory are 3.3.3's (docs/results.md, "Deviations from the thesis").
#   build/bin/isee run experiments/3.3.2-imposed-legs-barriers.yaml --run-dir runs/3.3.2
robot: aibo
seed: 1
workers: 2
budget:
  generations: 500
pairing: alternating   # one leg population changes partner per generation: no untested teams
evaluation:
  steps: 750            # 6 s at 125 Hz
  trials: 2
  seeding: shared
  fitness:
    - {kind: signed_square_sum, channel: x, weight: 1}                           # eq. 3.1
    - {kind: direction_changes, channel: "*.cmd", weight: -0.02, deadband: 0.02}  # eq. 3.2's c(t), against vibration
  sensor_noise: 0.01
  environment: {terrain: barriers}      # 1 cm high, every 25 cm from 0.3 m (docs/robot.md)
  contact_sensors: true
  randomization: {body_mass: 0.1, motor_strength: 0.2}
  fall: {min_height_m: 0.12, max_tilt_rad: 0.5}   # a walking posture: crawling on the shins is a fall
populations:
  - name: fore_leg
    start: networks/leg-fig3.6-fore.json
    params: &leg {port_wiring: interneuron, target_size: 20, min_size: 6, max_size: 60, keep_best: 1, cost_neuron: 0, cost_synapse: 0,
                  p_insert_neuron: 0.02, connectivity: 0.3, p_insert_synapse: 0.01, p_delete_neuron: 0.02,
                  p_delete_synapse: 0.01, max_hidden: 8, fitness_memory: 0.8, p_bias: 0.4, sigma_bias: 0.1, p_weight: 0.5,
                  sigma_weight: 0.2}
  - name: hind_leg
    start: networks/leg-fig3.6-hind.json
    params: *leg
  - name: cpg
    start: networks/cpg-so2-ports-adapting.json
    # The adapting CPG of 3.3.3 (thesis 4.2.3): oscillator weights fixed; biases and the return
    # synapses from the interneurons evolve within bounds that cannot stop the rhythm.
    params: {freeze: ports, target_size: 4, min_size: 2, max_size: 8, keep_best: 1, fitness_memory: 0.8,
             cost_neuron: 0, cost_synapse: 0, p_bias: 0.3, sigma_bias: 0.003, limit_bias: 0.01,
             p_weight: 0.5, sigma_weight: 0.003, limit_port_weight: 0.01}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: cpg, instance: cpg}
