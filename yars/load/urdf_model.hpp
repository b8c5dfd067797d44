#pragma once
// URDF -> RobotModel: reads a URDF file with urdfdom, merges every fixed link into its parent
// body, turns each revolute/continuous joint into a servo DOF, fuses two revolute joints through
// a massless link with a common pivot and perpendicular axes into one universal joint, and applies
// the side file. Throws isee::InputError naming the file and the link or joint at fault.
#include <filesystem>
#include <string>

#include "yars/core/robot_model.hpp"
#include "yars/load/side_file.hpp"

namespace yars {

RobotModel build_robot_model(const std::string& urdf_xml, const std::filesystem::path& urdf_path, const SideFile& side);

}  // namespace yars
