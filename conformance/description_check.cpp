#include "conformance/description_check.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

namespace conformance {
namespace {

namespace pb = isee::sim::v1;

void check_channels(const char* list, const google::protobuf::RepeatedPtrField<pb::Channel>& channels, bool normalised,
                    std::vector<std::string>& problems) {
  std::set<std::string> seen;
  for (int i = 0; i < channels.size(); ++i) {
    const auto& c = channels.Get(i);
    const std::string where = fmt::format("{}[{}] '{}'", list, i, c.name());
    if (c.name().empty())
      problems.push_back(fmt::format("{}[{}] has no name", list, i));
    else if (!seen.insert(c.name()).second)
      problems.push_back(fmt::format("{} is a duplicate name", where));
    if (c.unit().empty()) problems.push_back(fmt::format("{} has no unit", where));
    // World observables may be unbounded (+-inf); normalised channels have finite ranges in [-1, 1].
    if (std::isnan(c.min()) || std::isnan(c.max()) || !(c.min() < c.max()))
      problems.push_back(fmt::format("{} range [{}, {}] is not an interval with min < max", where, c.min(), c.max()));
    else if (normalised && (c.min() < -1.0 || c.max() > 1.0))
      problems.push_back(
          fmt::format("{} range [{}, {}] is not inside the normalised [-1, 1]", where, c.min(), c.max()));
  }
}

}  // namespace

std::vector<std::string> description_problems(const pb::RobotDescription& robot) {
  std::vector<std::string> problems;
  if (robot.robot().empty()) problems.push_back("robot has no name");
  if (!std::isfinite(robot.control_period_s()) || robot.control_period_s() <= 0.0)
    problems.push_back(fmt::format("control_period_s = {} is not > 0", robot.control_period_s()));
  if (robot.motors_size() == 0) problems.push_back("robot has no motors");
  check_channels("sensors", robot.sensors(), true, problems);
  check_channels("motors", robot.motors(), true, problems);
  check_channels("observables", robot.observables(), false, problems);
  for (int i = 0; i < robot.motors_size(); ++i) {
    const auto& m = robot.motors(i);
    if (!std::isfinite(m.min_rad()) || !std::isfinite(m.max_rad()) || m.min_rad() > 0.0 || m.max_rad() < 0.0 ||
        !(m.min_rad() < m.max_rad()))
      problems.push_back(
          fmt::format("motors[{}] '{}' joint range min_rad = {}, max_rad = {} is not "
                      "min_rad <= 0 <= max_rad with min_rad < max_rad",
                      i, m.name(), m.min_rad(), m.max_rad()));
  }
  return problems;
}

}  // namespace conformance
