// The variation chain V of ENS3 in ISEE EvoSun's order (docs/ens3.md "Variation").
#include "evosun/core/variation.hpp"

namespace evosun {

void vary(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  if (params.freeze == Freeze::Full) return;
  mutate_weights(genome, params, rng);
  mutate_biases(genome, params, rng);
  if (params.freeze == Freeze::Structure || params.freeze == Freeze::Ports) return;
  insert_synapses(genome, params, rng);
  insert_neurons(genome, params, rng);
  delete_synapses(genome, params, rng);
  delete_neurons(genome, params, rng);
}

}  // namespace evosun
