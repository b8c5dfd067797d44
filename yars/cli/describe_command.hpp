#pragma once
// `yars describe --robot NAME [--json]`: the robot's channels (sensors, motors, observables).
#include <string>

#include "common/app.hpp"
#include "yars/core/robot_description.hpp"

namespace yars {

void add_describe_command(isee::Program& program);

// The description as JSON (format in docs/robot.md) and as a human-readable table.
std::string description_json(const RobotDescription& d);
std::string description_table(const RobotDescription& d);

}  // namespace yars
