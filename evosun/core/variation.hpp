#pragma once
// ENS3 variation operators V (thesis eq. 2.3), applied to an offspring in ISEE EvoSun's order
// (docs/ens3.md "Variation"). Every operator is independent, draws only from the Rng it is given
// and respects the population limits: insertions stop at max_hidden / max_synapses, INPUT and
// OUTPUT neurons and HIDDEN port neurons ("@...") are never added or removed, no synapse ever
// targets an INPUT neuron.
#include "common/rng.hpp"
#include "evosun/core/ens3_params.hpp"
#include "evosun/core/genome.hpp"

namespace evosun {

// value + delta, unless |value + delta| >= limit: then the step is reflected toward zero,
// value - |delta| (value > 0 side) or value + |delta| (value < 0 side), clamped to [-limit, limit].
// Symmetric for both signs (ISEE's bias code sent a negative overflow to +limit; not copied).
double reflect_toward_zero(double value, double delta, double limit);

// 1. Each synapse with prob p_weight: w += N(0, sigma_weight), reflected at limit_weight.
void mutate_weights(Genome& genome, const Ens3Params& params, isee::Rng& rng);

// 2. Each non-INPUT neuron with prob p_bias: bias += N(0, sigma_bias), reflected at limit_bias.
void mutate_biases(Genome& genome, const Ens3Params& params, isee::Rng& rng);

// 3. Each ordered pair (source, target) without a synapse, target not an INPUT (so inputs get no
// self-connection), in neuron order, with prob p_insert_synapse: new synapse with weight
// N(0, sigma_weight) clamped to +-limit_weight. Stops once max_synapses is reached.
void insert_synapses(Genome& genome, const Ens3Params& params, isee::Rng& rng);

// 4. As many trials as there are neurons when the operator starts; each, while the genome has
// fewer than max_hidden hidden neurons, with prob p_insert_neuron adds a HIDDEN neuron
// (id = max id + 1, bias 0, no name) and, each with prob `connectivity` (weight N(0, sigma_weight)
// clamped): a synapse from every other neuron, a self-loop, and a synapse to every other
// non-INPUT neuron, in that order, while below max_synapses. The new neuron is removed again
// unless it got at least one synapse from another neuron AND at least one to another neuron.
void insert_neurons(Genome& genome, const Ens3Params& params, isee::Rng& rng);

// 5. Each synapse with prob p_delete_synapse is removed; then isolated HIDDEN neurons (no
// synapse from or to another neuron) that are not ports are removed.
void delete_synapses(Genome& genome, const Ens3Params& params, isee::Rng& rng);

// 6. Each HIDDEN neuron except ports (names "@...") with prob p_delete_neuron is removed with all
// its synapses. (The port test draws no random number, so ports do not shift the stream.)
void delete_neurons(Genome& genome, const Ens3Params& params, isee::Rng& rng);

// The whole chain 1-6 as selected by params.freeze: None = all, Structure = 1-2, Full = nothing.
void vary(Genome& genome, const Ens3Params& params, isee::Rng& rng);

}  // namespace evosun
