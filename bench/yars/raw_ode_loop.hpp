#pragma once
// The baseline of the physics benchmark: the same bodies, joints, geometry, servo law, contacts and
// step size as yars builds from a RobotModel, written directly against ODE with nothing else (no
// sensing, no feedback, no observation, no checks).
#include <cstdint>

#include "yars/core/robot_model.hpp"

namespace yars::bench {

// Runs `ticks` control ticks of the sine gait with `substeps` dWorldStep calls each; returns the
// final x of the root body (so the work cannot be optimised away and can be compared with yars).
double run_raw_ode(const RobotModel& model, std::uint32_t ticks, int substeps);

}  // namespace yars::bench
