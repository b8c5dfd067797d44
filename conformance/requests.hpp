#pragma once
// Builders for the requests the cases send, and the motor pattern they drive episodes with.
#include <cmath>
#include <cstdint>
#include <vector>

#include "proto/sim.pb.h"

namespace conformance {

namespace pb = isee::sim::v1;

inline pb::Reset& add_reset(pb::Request& r, std::uint64_t episode_id, std::uint64_t seed, std::uint32_t max_steps = 0) {
  auto* reset = r.add_commands()->mutable_reset();
  reset->set_episode_id(episode_id);
  reset->set_seed(seed);
  reset->set_max_steps(max_steps);
  return *reset;
}

inline void add_step(pb::Request& r, std::uint64_t episode_id, std::uint64_t step, const std::vector<double>& motors) {
  auto* s = r.add_commands()->mutable_step();
  s->set_episode_id(episode_id);
  s->set_step(step);
  for (double m : motors) s->add_motors(m);
}

inline void add_close(pb::Request& r, std::uint64_t episode_id) {
  r.add_commands()->mutable_close()->set_episode_id(episode_id);
}

inline pb::Request reset_request(std::uint64_t episode_id, std::uint64_t seed, std::uint32_t max_steps = 0) {
  pb::Request r;
  add_reset(r, episode_id, seed, max_steps);
  return r;
}

inline pb::Request step_request(std::uint64_t episode_id, std::uint64_t step, const std::vector<double>& motors) {
  pb::Request r;
  add_step(r, episode_id, step, motors);
  return r;
}

inline pb::Request close_request(std::uint64_t episode_id) {
  pb::Request r;
  add_close(r, episode_id);
  return r;
}

// A smooth, deterministic motor vector for tick `tick` inside [-0.5, 0.5]; `phase` tells episodes apart.
inline std::vector<double> motor_pattern(std::size_t n_motors, std::uint64_t tick, double phase = 0.0) {
  std::vector<double> m(n_motors);
  for (std::size_t i = 0; i < n_motors; ++i)
    m[i] = 0.5 * std::sin(0.3 * static_cast<double>(tick) + 0.7 * static_cast<double>(i) + phase);
  return m;
}

}  // namespace conformance
