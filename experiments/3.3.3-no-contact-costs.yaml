# Thesis 3.3.3, continued: "because small networks were preferred, evolution was continued and
# costs for neurons and synapses were introduced" (thesis 3.3.3, section 2.3.1). Same evaluation
# as experiments/3.3.3-no-contact.yaml; the legs start from the evolved ones of examples/gaits/
# (written by `isee best --genomes`), selection uses the system fitness = fitness - 2.5 per hidden
# neuron - 4.5 per synapse (ENS3's defaults), and deletions are more likely than insertions.
#   build/bin/isee run experiments/3.3.3-no-contact-costs.yaml --run-dir runs/3.3.3-costs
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
    start: ../examples/gaits/evolved-fore_leg.json
    params: &leg {target_size: 20, min_size: 6, max_size: 60, keep_best: 1, cost_neuron: 2.5, cost_synapse: 4.5,
                  p_insert_neuron: 0.005, connectivity: 0.3, p_insert_synapse: 0.002, p_delete_neuron: 0.05,
                  p_delete_synapse: 0.03, max_hidden: 8, fitness_memory: 0.8, p_bias: 0.3, sigma_bias: 0.05, p_weight: 0.3,
                  sigma_weight: 0.1}
  - name: hind_leg
    start: ../examples/gaits/evolved-hind_leg.json
    params: *leg
  - name: cpg
    start: networks/cpg-so2-ports.json
    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2, keep_best: 1}
blueprint:
  - {population: fore_leg, instance: rf, substitutions: {leg: rf}}
  - {population: fore_leg, instance: lf, substitutions: {leg: lf}}
  - {population: hind_leg, instance: rh, substitutions: {leg: rh}}
  - {population: hind_leg, instance: lh, substitutions: {leg: lh}}
  - {population: cpg, instance: cpg}
