#pragma once
// Filling an isee.sim Error, shared by the stages of SimService.
#include <cstdint>
#include <string>

#include "proto/sim.pb.h"

namespace yars::wire {

inline void set_error(isee::sim::v1::Error& e, isee::sim::v1::ErrorCode code, std::string text,
                      std::uint64_t episode = 0, std::uint64_t step = 0) {
  e.set_code(code);
  e.set_text(std::move(text));
  e.set_episode_id(episode);
  e.set_step(step);
}

}  // namespace yars::wire
