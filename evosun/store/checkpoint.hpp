#pragma once
// EvolutionState <-> isee.run.v1.Checkpoint (proto/run.proto), lossless: a state encoded and
// decoded compares equal, so a resumed run continues bit-identically.
#include <string>

#include "evosun/core/evolution_state.hpp"

namespace evosun {

std::string encode_checkpoint(const EvolutionState& state);

// Throws isee::InputError naming what is wrong with a damaged or foreign checkpoint.
EvolutionState decode_checkpoint(const std::string& bytes);

}  // namespace evosun
