// Variation operators 1-2: Gaussian changes of weights and biases (ISEE EvoObject).
#include <algorithm>
#include <cmath>
#include <unordered_set>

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
  std::unordered_set<std::uint32_t> input_ports;  // Freeze::Ports: only their synapses change
  for (const auto& n : genome.neurons)
    if (n.role == hinton::Role::Input && is_port(n)) input_ports.insert(n.id);
  const double port_limit = std::min(params.limit_weight, params.limit_port_weight);
  for (auto& s : genome.synapses) {
    const bool from_port = input_ports.contains(s.source);
    if (params.freeze == Freeze::Ports && !from_port) continue;
    if (!rng.chance(params.p_weight)) continue;
    s.weight = reflect_toward_zero(s.weight, rng.normal(0.0, params.sigma_weight),
                                   from_port ? port_limit : params.limit_weight);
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
