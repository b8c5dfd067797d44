#pragma once
// The ENS3 genome is a hinton::NetSpec (neurons with roles, biases, names; weighted synapses).
// Helpers shared by the variation operators, the start-network checks and the assembly.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "evosun/core/ens3_params.hpp"
#include "hinton/core/net_spec.hpp"

namespace evosun {

using Genome = hinton::NetSpec;

std::size_t count_hidden(const Genome& genome);

// A port (name starting with '@', see blueprint.hpp) connects modules. Variation never deletes a
// HIDDEN port neuron: the assembly of the controller depends on it.
bool is_port(const hinton::Neuron& neuron);

// Whether `wiring` lets variation add a synapse source -> target (PortWiring in ens3_params.hpp).
bool may_connect(const hinton::Neuron& source, const hinton::Neuron& target, PortWiring wiring);

// The bound on |weight| of a synapse from `source`: limit_weight, and for an input port (another
// module's neuron) also limit_port_weight.
double weight_limit(const hinton::Neuron& source, const Ens3Params& params);

// Id for a new neuron: max id + 1 (0 for an empty genome), hence unique within the genome.
std::uint32_t next_neuron_id(const Genome& genome);

// Removes the neuron with `id` and every synapse touching it. No-op for an unknown id.
void remove_neuron(Genome& genome, std::uint32_t id);

// Removes every HIDDEN non-port neuron that has no synapse from or to another neuron (a
// self-loop does not count; it is removed with the neuron).
void remove_isolated_hidden(Genome& genome);

// Structural problems that would break the ENS3 operators, one message each, empty = fine:
// unique neuron ids, valid roles, known synapse endpoints, no synapse into an INPUT neuron,
// at most one synapse per ordered pair, finite biases/weights, INPUT bias 0.
std::vector<std::string> genome_errors(const Genome& genome);

// genome_errors plus the population limits a start network must obey: max_hidden, max_synapses,
// |bias| <= limit_bias, |weight| <= weight_limit of its source.
std::vector<std::string> start_genome_errors(const Genome& genome, const Ens3Params& params);

}  // namespace evosun
