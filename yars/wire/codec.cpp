#include "yars/wire/codec.hpp"

#include <fmt/format.h>
#include <cmath>

#include "proto/settings_codec.hpp"

namespace yars::wire {
namespace {

pb::Channel channel(const ChannelInfo& c) {
  pb::Channel out;
  out.set_name(c.name);
  out.set_min(c.min);
  out.set_max(c.max);
  out.set_unit(c.unit);
  return out;
}

}  // namespace

pb::RobotDescription to_wire(const RobotDescription& d) {
  pb::RobotDescription out;
  out.set_robot(d.robot);
  out.set_mass_kg(d.mass_kg);
  out.set_control_period_s(d.control_period_s);
  for (const auto& c : d.sensors) *out.add_sensors() = channel(c);
  for (const auto& c : d.motors) {
    auto* m = out.add_motors();
    *m = channel(c);
    m->set_min_rad(c.min_rad);
    m->set_max_rad(c.max_rad);
  }
  for (const auto& c : d.observables) *out.add_observables() = channel(c);
  return out;
}

std::optional<WireError> from_wire(const pb::Reset& r, EpisodeSpec& spec) {
  isee::EpisodeSettings settings;
  if (const auto problems = isee::decode_settings(r, settings); !problems.empty()) {
    const auto& p = problems.front();
    return WireError{p.non_finite ? pb::NON_FINITE : pb::BAD_PARAMETER, p.message};
  }
  spec = episode_spec(settings, r.seed(), r.max_steps());
  return std::nullopt;
}

std::optional<WireError> check_motors(const pb::Step& step, const RobotDescription& robot) {
  if (static_cast<std::size_t>(step.motors_size()) != robot.motors.size())
    return WireError{pb::BAD_MOTOR_COUNT, fmt::format("step has {} motor values, robot '{}' has {} motors",
                                                      step.motors_size(), robot.robot, robot.motors.size())};
  for (int i = 0; i < step.motors_size(); ++i)
    if (!std::isfinite(step.motors(i)))
      return WireError{pb::NON_FINITE,
                       fmt::format("motor '{}' value is not finite", robot.motors[static_cast<std::size_t>(i)].name)};
  return std::nullopt;
}

pb::EpisodeStatus to_wire(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::Running: return pb::RUNNING;
    case EpisodeStatus::StepLimit: return pb::STEP_LIMIT;
    case EpisodeStatus::Fell: return pb::FELL;
    case EpisodeStatus::Diverged: return pb::DIVERGED;
  }
  return pb::EPISODE_STATUS_UNSPECIFIED;
}

void to_wire(const Observation& obs, std::uint64_t episode_id, pb::Observation& out) {
  out.set_episode_id(episode_id);
  out.set_step(obs.step);
  out.set_t(obs.t);
  out.mutable_sensors()->Assign(obs.sensors.begin(), obs.sensors.end());
  out.mutable_observables()->Assign(obs.observables.begin(), obs.observables.end());
  out.set_done(obs.done);
  out.set_status(to_wire(obs.status));
}

std::optional<WireError> check_hello(const pb::Hello& hello) {
  if (hello.protocol() != kSimProtocol)
    return WireError{pb::VERSION_MISMATCH, fmt::format("protocol '{}' is not '{}'", hello.protocol(), kSimProtocol)};
  if (hello.major() != kSimMajor)
    return WireError{pb::VERSION_MISMATCH, fmt::format("protocol {} major version {} is not supported (this "
                                                       "simulator speaks {}.{})",
                                                       kSimProtocol, hello.major(), kSimMajor, kSimMinor)};
  return std::nullopt;
}

}  // namespace yars::wire
