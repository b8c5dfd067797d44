#pragma once
// Finds and loads robots: by name from <data_dir>/yars/robots/<name>.yaml (e.g. "aibo",
// "aibo-nopaws", "arm"), or from a path to a .yaml side file (whose `urdf:` names the URDF) or to a
// .urdf file (with <stem>.yaml beside it if present, else all defaults).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "yars/core/robot_model.hpp"

namespace yars {

// Throws isee::InputError naming the file and element on any problem.
std::shared_ptr<const RobotModel> load_robot(const std::string& name_or_path);

// Robots shipped in <data_dir>/yars/robots (names of the .yaml files).
std::vector<std::string> known_robots();

}  // namespace yars
