#pragma once
// The rules a Welcome's RobotDescription must follow (sim.md 3.2, sim.proto Channel), as a list of
// problems so a failing case can name every one of them.
#include <string>
#include <vector>

#include "proto/sim.pb.h"

namespace conformance {

// Empty when the description is valid: a robot name, a finite control period > 0, at least one
// motor, unique non-empty channel names per list, ranges with min < max and a unit, sensor and
// motor ranges inside [-1, 1] (observables may be unbounded), motor joint ranges
// min_rad <= 0 <= max_rad with min_rad < max_rad.
std::vector<std::string> description_problems(const isee::sim::v1::RobotDescription& robot);

}  // namespace conformance
