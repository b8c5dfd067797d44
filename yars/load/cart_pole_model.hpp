#pragma once
// The RobotModel of a cart-pole side file (`cart_pole:`, docs/robot.md): the side file's scalar
// parameters, the plant, and bodies and geometries for viewers (a cart and upright capsules).
#include "yars/core/robot_model.hpp"
#include "yars/load/side_file.hpp"

namespace yars {

// Throws isee::InputError naming the file when the model is inconsistent.
RobotModel cart_pole_model(const SideFile& side);

}  // namespace yars
