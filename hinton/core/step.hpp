#pragma once
// One synchronous update of every neuron, thesis eq. 2.1/2.2:
//   a_i(t+1) = theta_i + sum_j w_ij * o_j,   o_i(t+1) = tanh(a_i(t+1))   (HIDDEN, OUTPUT)
//   a_k(t+1) = o_k(t+1) = inputs[k]                                      (INPUT buffers)
// Order within a step: (1) the INPUT neurons take this step's sensor values; (2) every non-input
// neuron sums the outputs o_j of the presynaptic neurons, where o_j is the previous output o_j(t)
// for HIDDEN/OUTPUT neurons and the value just set in (1) for INPUT neurons; (3) all outputs of
// non-input neurons are replaced at once. Hence an input->output synapse acts within the same
// step, and each hidden neuron on the path adds one step of delay: after step k an output fed by
// input -> hidden -> output sees the input given at step k-1.
#include <span>

#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"

namespace hinton {

// `inputs` holds one value per INPUT neuron in input order (ascending id); non-finite inputs are
// propagated, not checked. Throws std::invalid_argument if the input count or the state's size
// does not match `net`. Allocates nothing.
void step(const CompiledNet& net, NetState& state, std::span<const double> inputs);

}  // namespace hinton
