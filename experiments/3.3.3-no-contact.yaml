# Thesis 3.3.3: imposed leg networks without contact sensors (Fig. 3.9) on the CPG with the
# thesis's initial weights (2.55 Hz): the experiment that produced the thesis's walking gait. As in
# the thesis, the CPG's own weights stay while its biases and the synapses from the legs'
# interneurons adapt (freeze: ports; thesis 4.2.3, Fig. 4.5), bounded so the legs can shift the
# rhythm but not stop it.
# Three populations co-evolve (fore leg, hind leg, coordination module; the contralateral legs
# share one network, thesis 3.2); each leg module hears the CPG only through its interneuron
# @leg_<leg> (port_wiring: interneuron, thesis 3.2 and Fig. 3.3; 3.3.3-no-contact-open.yaml is the
# variant without that rule and with a fully frozen CPG, which produced
# examples/gaits/evolved.json); only one population changes partner per generation (pairing:
# alternating), and parents are ranked by the running mix of their measurements
# (fitness_memory: 0.8), so one hard draw does not erase a good gait.
# Bred for the real world: 1% sensor noise, body masses +-10% and motor strength +-20% drawn per
# episode, two trials per generation.
# Fitness: eq. 3.1 (signed) with eq. 3.2's penalty on direction changes of the motor commands
# (against vibration "gaits"), penalties on sideways deviation (walk straight along +x) and on
# loaded paws sliding (push off instead of skating); a fall costs 100, and the trunk below 12 cm or
# tilted over 0.5 rad counts as fallen (without it, evolution found crawling on the shins).
# Short episodes (6 s) and early termination of fallen robots: about 3 s per generation on 2 cores.
#   build/bin/isee run experiments/3.3.3-no-contact.yaml --run-dir runs/3.3.3
#   scripts/pick-gait runs/3.3.3 --out gait.json && build/bin/isee speed --net gait.json
robot: aibo
seed: 1
workers: 2
budget:
  generations: 400     # about 20 minutes on 2 cores
pairing: alternating   # one leg population changes partner per generation: no untested teams
evaluation:
  steps: 750            # 6 s at 125 Hz
  trials: 2
  seeding: shared
  fitness:
    - {kind: signed_square_sum, channel: x, weight: 1}                           # eq. 3.1
    - {kind: final, channel: fell, weight: -100}                                 # a fall costs, so dying early never pays
    - {kind: sum_of_squares, channel: y, weight: -10}                            # straight along +x
    - {kind: direction_changes, channel: "*.cmd", weight: -0.02, deadband: 0.02}  # eq. 3.2's c(t), against vibration
    - {kind: sum, channel: "*.paw_slip", weight: -1}                             # push off, do not skate
  sensor_noise: 0.01
  contact_sensors: false
  randomization: {body_mass: 0.1, motor_strength: 0.2}
  fall: {min_height_m: 0.12, max_tilt_rad: 0.5}   # a walking posture: crawling on the shins is a fall
populations:
  - name: fore_leg
    start: networks/leg-fig3.9-fore.json
    params: &leg {port_wiring: interneuron, target_size: 20, min_size: 6, max_size: 60, keep_best: 1, cost_neuron: 0, cost_synapse: 0,
                  p_insert_neuron: 0.02, connectivity: 0.3, p_insert_synapse: 0.01, p_delete_neuron: 0.02,
                  p_delete_synapse: 0.01, max_hidden: 8, fitness_memory: 0.8, p_bias: 0.4, sigma_bias: 0.1, p_weight: 0.5,
                  sigma_weight: 0.2}
  - name: hind_leg
    start: networks/leg-fig3.9-hind.json
    params: *leg
  - name: cpg
    start: networks/cpg-so2-ports-adapting.json
    # The CPG adapts (thesis 4.2.3): its oscillator weights stay, its biases and the return
    # synapses from the legs' interneurons (start 0.005) evolve, in small steps and within bounds
    # (|bias| + |port weight| <= 0.02) under which no input from the legs can stop the rhythm, even
    # from rest (tests/run/port_wiring_test.cpp). Unbounded, the legs learned to switch it off and
    # the robot stood still (docs/results.md).
    params: {freeze: ports, target_size: 4, min_size: 2, max_size: 8, keep_best: 1, fitness_memory: 0.8,
             cost_neuron: 0, cost_synapse: 0, p_bias: 0.3, sigma_bias: 0.003, limit_bias: 0.01,
             p_weight: 0.5, sigma_weight: 0.003, limit_port_weight: 0.01}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: cpg, instance: cpg}
