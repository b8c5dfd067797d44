#include "conformance/observation_check.hpp"

#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "conformance/connection.hpp"

namespace conformance {
namespace {

namespace pb = isee::sim::v1;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_values(const google::protobuf::RepeatedField<double>& a, const google::protobuf::RepeatedField<double>& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i)
    if (!same_bits(a.Get(i), b.Get(i))) return false;
  return true;
}

}  // namespace

void check_observation(const pb::Observation& obs, std::uint64_t episode_id, std::uint64_t step,
                       const pb::RobotDescription& robot, const std::string& what) {
  auto fail = [&](const std::string& why) { throw CaseFailure(what + ": " + why); };
  if (obs.episode_id() != episode_id)
    fail(fmt::format("observation for episode {}, expected {}", obs.episode_id(), episode_id));
  if (obs.step() != step) fail(fmt::format("observation step {}, expected {}", obs.step(), step));
  const double t = static_cast<double>(step) * robot.control_period_s();
  // t = step * period; a summed clock may differ in the last bits, nothing more.
  if (!(std::abs(obs.t() - t) <= 1e-9 * std::max(1.0, t)))
    fail(fmt::format("t = {:.17g}, expected step * control_period_s = {:.17g}", obs.t(), t));
  if (obs.sensors_size() != robot.sensors_size())
    fail(fmt::format("{} sensor values, the robot describes {} sensors", obs.sensors_size(), robot.sensors_size()));
  if (obs.observables_size() != robot.observables_size())
    fail(fmt::format("{} observable values, the robot describes {} observables", obs.observables_size(),
                     robot.observables_size()));
  for (int i = 0; i < obs.sensors_size(); ++i) {
    const auto& c = robot.sensors(i);
    const double v = obs.sensors(i);
    if (!std::isfinite(v)) fail(fmt::format("sensor '{}' = {} is not finite", c.name(), v));
    if (v < c.min() || v > c.max())
      fail(fmt::format("sensor '{}' = {} is outside its declared range [{}, {}]", c.name(), v, c.min(), c.max()));
  }
  for (int i = 0; i < obs.observables_size(); ++i)
    if (!std::isfinite(obs.observables(i)))
      fail(fmt::format("observable '{}' = {} is not finite", robot.observables(i).name(), obs.observables(i)));
}

bool same_observation(const pb::Observation& a, const pb::Observation& b) {
  return a.step() == b.step() && same_bits(a.t(), b.t()) && same_values(a.sensors(), b.sensors()) &&
         same_values(a.observables(), b.observables()) && a.done() == b.done() && a.status() == b.status();
}

std::string first_difference(const pb::Observation& a, const pb::Observation& b, const pb::RobotDescription& robot) {
  if (a.step() != b.step()) return fmt::format("step {} vs {}", a.step(), b.step());
  if (!same_bits(a.t(), b.t())) return fmt::format("t differs at step {}: {:.17g} vs {:.17g}", a.step(), a.t(), b.t());
  auto list = [&](const char* kind, const auto& x, const auto& y, const auto& channels) -> std::string {
    if (x.size() != y.size()) return fmt::format("{} count {} vs {}", kind, x.size(), y.size());
    for (int i = 0; i < x.size(); ++i)
      if (!same_bits(x.Get(i), y.Get(i)))
        return fmt::format("{} '{}' differs at step {}: {:.17g} vs {:.17g}", kind,
                           i < channels.size() ? channels.Get(i).name() : "?", a.step(), x.Get(i), y.Get(i));
    return {};
  };
  if (auto d = list("sensor", a.sensors(), b.sensors(), robot.sensors()); !d.empty()) return d;
  if (auto d = list("observable", a.observables(), b.observables(), robot.observables()); !d.empty()) return d;
  if (a.done() != b.done() || a.status() != b.status())
    return fmt::format("status differs at step {}: {} vs {}", a.step(), pb::EpisodeStatus_Name(a.status()),
                       pb::EpisodeStatus_Name(b.status()));
  return "no difference";
}

}  // namespace conformance
