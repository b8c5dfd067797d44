#pragma once
// Converts between isee.sim.v1 messages and yars core structs, and validates everything a peer
// sends before it reaches the core (field ranges, finiteness, counts).
#include <optional>
#include <span>
#include <string>

#include "proto/sim.pb.h"
#include "yars/core/episode.hpp"

namespace yars::wire {

namespace pb = isee::sim::v1;

inline constexpr const char* kSimProtocol = "isee.sim";
inline constexpr unsigned kSimMajor = 1;
// 1.1: Reset.fall_*; 1.2: gravity_scale; 1.3: Reset.settings; 1.4: settings.scale
inline constexpr unsigned kSimMinor = 5;

// A validation failure: the error code and a text naming the offending field.
struct WireError {
  pb::ErrorCode code;
  std::string text;
};

pb::RobotDescription to_wire(const RobotDescription& d);

// Reset -> EpisodeSpec, or the reason it is unacceptable (BAD_PARAMETER / NON_FINITE).
std::optional<WireError> from_wire(const pb::Reset& reset, EpisodeSpec& spec);

// Checks a Step's motor vector against the robot's motor count (BAD_MOTOR_COUNT / NON_FINITE).
std::optional<WireError> check_motors(const pb::Step& step, const RobotDescription& robot);

void to_wire(const Observation& obs, std::uint64_t episode_id, pb::Observation& out);

pb::EpisodeStatus to_wire(EpisodeStatus status);

// Checks a Hello: protocol name and major version (VERSION_MISMATCH).
std::optional<WireError> check_hello(const pb::Hello& hello);

}  // namespace yars::wire
