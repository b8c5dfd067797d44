#pragma once
// `isee export`: a dependency-free C header that runs a controller on a robot's own motion module
// (as the thesis moved its controller into the German Team code): the network of eq. 2.1/2.2 as
// constant arrays, plus the pre-processing (joint angle in rad -> [-1, 1]) and post-processing
// ([-1, 1] -> joint angle in rad) of thesis 2.5.2, for the robot's channels in its own order.
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"

namespace isee::analysis {

struct JointRange {
  std::string sensor;   // e.g. "rf1.angle" (empty: no angle sensor for this motor)
  std::string motor;    // e.g. "rf1.cmd"
  double min_rad = -1;  // angle at -1
  double max_rad = 1;   // angle at +1
};

struct ExportTarget {
  std::string robot;
  std::vector<std::string> sensors;  // the robot's sensor channels, in the order the caller passes them
  std::vector<std::string> motors;   // the robot's motor channels
  std::vector<JointRange> joints;    // ranges for the angle sensors and motors that have one
};

// The header text. `prefix` names the generated symbols (e.g. "gait"). Throws
// std::invalid_argument if the network does not bind to the target's channels.
std::string export_c_header(const hinton::NetSpec& net, const ExportTarget& target, const std::string& prefix);

}  // namespace isee::analysis
