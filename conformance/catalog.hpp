#pragma once
// Every conformance case, in the order they run; each group lives in its own cases_*.cpp.
#include <vector>

#include "conformance/case.hpp"

namespace conformance {

std::vector<Case> handshake_cases();  // Hello, version refusal, REQ envelope, description
std::vector<Case> episode_cases();    // reset, step, batch, retransmission, done, close
std::vector<Case> error_cases();      // every error reply for bad input, serving after errors
std::vector<Case> property_cases();   // determinism, concurrency, ownership, pipelining

// All of the above.
std::vector<Case> all_cases();

}  // namespace conformance
