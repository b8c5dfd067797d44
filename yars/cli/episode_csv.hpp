#pragma once
// CSV of a scripted episode: one row per observation, columns
// step,t,x,y,z,roll,pitch,yaw,<sensors...>,<motor commands...> (a cart-pole, without a pose:
// step,<every observable, t among them>,<sensors...>,<motor commands...>); numbers as %.17g so that
// runs can be compared byte for byte.
#include <cstdio>
#include <span>

#include "yars/core/episode_spec.hpp"
#include "yars/core/robot_description.hpp"

namespace yars {

void write_csv_header(std::FILE* out, const RobotDescription& d, bool cart_pole = false);
void write_csv_row(std::FILE* out, const Observation& obs, std::span<const double> commands, bool cart_pole = false);

}  // namespace yars
