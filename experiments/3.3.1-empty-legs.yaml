# Thesis 3.3.1: empty leg networks and a CPG. Three populations co-evolve (fore leg, hind leg,
# coordination module; the contralateral legs share one network, thesis 3.2). The legs start
# with only their inputs, outputs and interneuron (leg-empty-ports.json), and each hears the CPG
# only through its interneuron @leg_<leg> (port_wiring: interneuron, thesis 3.2). The coordination
# module is the SO(2) CPG adapting as in 3.3.3. The thesis saw no usable gait from this setup in
# days; it is the baseline the imposed leg networks of 3.3.2/3.3.3 improve on. The fitness is the
# thesis's eq. 3.1 with eq. 3.2's cost on direction changes (the thesis's own countermeasure
# against the vibration it met next, in 3.3.2), charged beyond a 4 Hz rhythm only, and nothing
# else: with 3.3.3's extra terms (a fall charge, paw slip, sideways) seed 1 stood still for 150
# generations, and with eq. 3.2's cost on every change (-0.02) it vibrated (docs/results.md). A
# fall still ends the trial (3.3.3's thresholds), which costs the distance not walked. Pairing and
# selection memory are 3.3.3's (docs/results.md, "Deviations from the thesis").
#   build/bin/isee run experiments/3.3.1-empty-legs.yaml --run-dir runs/3.3.1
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
    - {kind: direction_changes, channel: "*.cmd", weight: -0.1, deadband: 0.02, free_hz: 4}  # eq. 3.2 beyond a 4 Hz rhythm
  sensor_noise: 0.01
  contact_sensors: false
  randomization: {body_mass: 0.1, motor_strength: 0.2}
  fall: {min_height_m: 0.12, max_tilt_rad: 0.5}   # a walking posture: crawling on the shins is a fall
populations:
  - name: fore_leg
    start: networks/leg-empty-ports.json
    params: &leg {port_wiring: interneuron, target_size: 20, min_size: 6, max_size: 60, keep_best: 1, cost_neuron: 0, cost_synapse: 0,
                  p_insert_neuron: 0.05, connectivity: 0.5, p_insert_synapse: 0.05, p_delete_neuron: 0.05,
                  p_delete_synapse: 0.05, max_hidden: 8, fitness_memory: 0.8, p_bias: 0.3, sigma_bias: 0.2, p_weight: 0.5,
                  sigma_weight: 0.5}
  - name: hind_leg
    start: networks/leg-empty-ports.json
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
