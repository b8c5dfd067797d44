# Single pole balancing (the cart-pole of Barto, Sutton & Anderson 1983 in the double pole's
# equations): solved when a network keeps the pole within 12 degrees and the cart on the track for
# 100,000 steps. The easy member of the family, a check that a set-up works before the double pole.
# The robot: yars/robots/single-pole.yaml; the parameters: docs/ens3.md, "Presets"; run it over
# seeds with `isee solve`.
robot: single-pole
seed: 1
workers: 2
budget:
  generations: 1000
  fitness: 100000        # solved: an episode balanced to its end
pairing: best
evaluation:
  steps: 100000
  trials: 1
  fitness:
    - {kind: sum, channel: balanced, name: steps_balanced}
populations:
  - name: balancer
    empty:
      inputs: [cart.x, cart.v, pole1.angle, pole1.omega]
      outputs: [cart.cmd]
    params:
      target_size: 30
      min_size: 6
      max_size: 60
      keep_best: 1
      gamma: 0.55
      p_insert_neuron: 0.02
      connectivity: 0.5
      p_insert_synapse: 0.4
      p_delete_neuron: 0.01
      p_delete_synapse: 0.02
      max_hidden: 5
      p_bias: 0.3
      sigma_bias: 0.3
      p_weight: 0.8
      sigma_weight: 1.0
      limit_weight: 20
      cost_neuron: 0
      cost_synapse: 0
