// Variation operators 1-2: Gaussian changes of weights and biases (ISEE EvoObject).
#include <algorithm>
#include <cmath>

#include "evosun/core/variation.hpp"

namespace evosun {

double reflect_toward_zero(double value, double delta, double limit) {
  const double moved = value + delta;
  if (std::abs(moved) < limit) return moved;
  // The step would leave (-limit, limit): take it in the direction of zero instead, so the
  // search keeps its step size instead of sticking to the bound.
  const double reflected = moved > 0.0 ? value - std::abs(delta) : value + std::abs(delta);
  return std::clamp(reflected, -limit, limit);
}

void mutate_weights(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  for (auto& s : genome.synapses) {
    if (!rng.chance(params.p_weight)) continue;
    s.weight = reflect_toward_zero(s.weight, rng.normal(0.0, params.sigma_weight), params.limit_weight);
  }
}

void mutate_biases(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  for (auto& n : genome.neurons) {
    if (n.role == hinton::Role::Input) continue;
    if (!rng.chance(params.p_bias)) continue;
    n.bias = reflect_toward_zero(n.bias, rng.normal(0.0, params.sigma_bias), params.limit_bias);
  }
}

}  // namespace evosun
