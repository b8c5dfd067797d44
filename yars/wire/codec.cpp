#include "yars/wire/codec.hpp"

#include <fmt/format.h>
#include <cmath>

namespace yars::wire {
namespace {

std::optional<WireError> check_fraction(const char* field, double v, double max) {
  if (!std::isfinite(v)) return WireError{pb::NON_FINITE, fmt::format("{} is not finite", field)};
  if (v < 0.0 || v > max) return WireError{pb::BAD_PARAMETER, fmt::format("{} = {} is outside [0, {}]", field, v, max)};
  return std::nullopt;
}

std::optional<WireError> check_positive(const char* field, double v, double max) {
  if (!std::isfinite(v)) return WireError{pb::NON_FINITE, fmt::format("{} is not finite", field)};
  if (v <= 0.0 || v > max)
    return WireError{pb::BAD_PARAMETER, fmt::format("{} = {} is outside (0, {}]", field, v, max)};
  return std::nullopt;
}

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
  spec = EpisodeSpec{};
  spec.seed = r.seed();
  spec.max_steps = r.max_steps();

  const auto& env = r.environment();
  switch (env.terrain()) {
    case pb::Environment::TERRAIN_UNSPECIFIED:
    case pb::Environment::FLAT: spec.environment.terrain = Terrain::Flat; break;
    case pb::Environment::BARRIERS: spec.environment.terrain = Terrain::Barriers; break;
    default:
      return WireError{pb::BAD_PARAMETER,
                       fmt::format("environment.terrain = {} is unknown", static_cast<int>(env.terrain()))};
  }
  auto& b = spec.environment.barriers;
  if (env.has_barrier_height_m()) {
    if (auto e = check_positive("environment.barrier_height_m", env.barrier_height_m(), 1.0)) return e;
    b.height_m = env.barrier_height_m();
  }
  if (env.has_barrier_depth_m()) {
    if (auto e = check_positive("environment.barrier_depth_m", env.barrier_depth_m(), 10.0)) return e;
    b.depth_m = env.barrier_depth_m();
  }
  if (env.has_barrier_spacing_m()) {
    if (auto e = check_positive("environment.barrier_spacing_m", env.barrier_spacing_m(), 100.0)) return e;
    b.spacing_m = env.barrier_spacing_m();
  }
  if (env.has_barrier_count()) {
    if (env.barrier_count() > 1000)
      return WireError{pb::BAD_PARAMETER,
                       fmt::format("environment.barrier_count = {} is above 1000", env.barrier_count())};
    b.count = static_cast<int>(env.barrier_count());
  }
  if (env.has_barrier_first_x_m()) {
    const double x = env.barrier_first_x_m();
    if (!std::isfinite(x)) return WireError{pb::NON_FINITE, "environment.barrier_first_x_m is not finite"};
    if (std::abs(x) > 1000.0)
      return WireError{pb::BAD_PARAMETER, fmt::format("environment.barrier_first_x_m = {} is out of range", x)};
    b.first_x_m = x;
  }

  const auto& rnd = r.randomization();
  auto& out = spec.randomization;
  if (auto e = check_fraction("randomization.body_mass", rnd.body_mass(), 0.9)) return e;
  if (auto e = check_fraction("randomization.motor_strength", rnd.motor_strength(), 0.9)) return e;
  if (auto e = check_fraction("randomization.ground_friction", rnd.ground_friction(), 0.9)) return e;
  if (auto e = check_fraction("randomization.start_position_m", rnd.start_position_m(), 10.0)) return e;
  if (auto e = check_fraction("randomization.start_yaw_rad", rnd.start_yaw_rad(), 3.14159266)) return e;
  if (auto e = check_fraction("randomization.start_joint_rad", rnd.start_joint_rad(), 1.0)) return e;
  out.body_mass = rnd.body_mass();
  out.motor_strength = rnd.motor_strength();
  out.ground_friction = rnd.ground_friction();
  out.start_position_m = rnd.start_position_m();
  out.start_yaw_rad = rnd.start_yaw_rad();
  out.start_joint_rad = rnd.start_joint_rad();

  if (r.has_sensor_noise()) {
    if (auto e = check_fraction("sensor_noise", r.sensor_noise(), 1.0)) return e;
    spec.sensor_noise = r.sensor_noise();
  }
  if (r.has_contact_sensors()) spec.contact_sensors = r.contact_sensors();
  if (r.has_substeps()) {
    if (r.substeps() < 1 || r.substeps() > 1000)
      return WireError{pb::BAD_PARAMETER, fmt::format("substeps = {} is outside [1, 1000]", r.substeps())};
    spec.substeps = static_cast<int>(r.substeps());
  }
  if (r.has_fall_min_height_m()) {
    if (!(r.fall_min_height_m() >= 0.0 && r.fall_min_height_m() <= 10.0))
      return WireError{pb::BAD_PARAMETER,
                       fmt::format("fall_min_height_m = {} is outside [0, 10]", r.fall_min_height_m())};
    spec.fall_min_height_m = r.fall_min_height_m();
  }
  if (r.has_fall_max_tilt_rad()) {
    if (!(r.fall_max_tilt_rad() > 0.0 && r.fall_max_tilt_rad() <= 3.14159266))
      return WireError{pb::BAD_PARAMETER,
                       fmt::format("fall_max_tilt_rad = {} is outside (0, pi]", r.fall_max_tilt_rad())};
    spec.fall_max_tilt_rad = r.fall_max_tilt_rad();
  }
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
