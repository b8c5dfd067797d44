# Thesis 3.3.3 with CMA-ES instead of ENS3 for the legs (beyond the thesis): as
# 3.3.3-no-contact-frozen-cpg.yaml (interneuron-only ports, the CPG frozen), but each leg
# population is a CMA-ES search (algorithm: cmaes, docs/ens3.md) over the weights and biases of
# its hand-made start network (Fig. 3.9), whose structure stays. The same evaluations, seeds and
# run database as the ENS3 variant, so the two compare at an equal budget (docs/results.md).
# Bred for the real world: 1% sensor noise, body masses +-10% and motor strength +-20% drawn per
# episode, two trials per generation.
# Fitness: eq. 3.1 (signed) with eq. 3.2's penalty on direction changes of the motor commands
# (against vibration "gaits"), penalties on sideways deviation (walk straight along +x) and on
# loaded paws sliding (push off instead of skating); a fall costs 100, and the trunk below 12 cm or
# tilted over 0.5 rad counts as fallen (without it, evolution found crawling on the shins).
# Short episodes (6 s) and early termination of fallen robots: about 3 s per generation on 2 cores.
#   build/bin/isee run experiments/3.3.3-no-contact-cmaes.yaml --run-dir runs/3.3.3-cmaes
#   scripts/pick-gait runs/3.3.3-cmaes --out gait.json && build/bin/isee speed --net gait.json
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
    # 20 candidates a generation, as ENS3's target_size; every weight and bias within +-0.5 of
    # its start value, the first step 0.2 of that width (0.2, as ENS3's sigma_weight).
    params: &leg {algorithm: cmaes, target_size: 20, cmaes_sigma: 0.2, cmaes_range: 0.5, fitness_memory: 0,
                  cost_neuron: 0, cost_synapse: 0}
  - name: hind_leg
    start: networks/leg-fig3.9-hind.json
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
