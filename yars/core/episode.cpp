// The order of a control tick: per physics substep actuate -> collide -> dWorldStep -> feedback;
// then sense once. Everything else lives in the stage files.
#include "yars/core/episode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "yars/core/episode_state.hpp"
#include "yars/core/joint_mapping.hpp"

namespace yars {
namespace {

void check_spec(const EpisodeSpec& spec) {
  const auto bad = [](const std::string& what) { throw std::invalid_argument("episode spec: " + what); };
  const Randomization& r = spec.randomization;
  const auto fraction = [&](const char* name, double v, double max) {
    if (!std::isfinite(v) || v < 0.0 || v > max)
      bad(std::string("randomization.") + name + " = " + std::to_string(v) + " is outside [0, " + std::to_string(max) +
          "]");
  };
  fraction("body_mass", r.body_mass, 0.99);
  fraction("motor_strength", r.motor_strength, 0.99);
  fraction("ground_friction", r.ground_friction, 0.99);
  fraction("start_position_m", r.start_position_m, 1e3);
  fraction("start_yaw_rad", r.start_yaw_rad, M_PI);
  fraction("start_joint_rad", r.start_joint_rad, 2 * M_PI);
  if (spec.sensor_noise && !(std::isfinite(*spec.sensor_noise) && *spec.sensor_noise >= 0.0))
    bad("sensor_noise must be a finite value >= 0");
  if (spec.fall_min_height_m && !(*spec.fall_min_height_m >= 0.0 && *spec.fall_min_height_m <= 10.0))
    bad("fall_min_height_m must be in [0, 10]");
  if (spec.fall_max_tilt_rad && !(*spec.fall_max_tilt_rad > 0.0 && *spec.fall_max_tilt_rad <= M_PI))
    bad("fall_max_tilt_rad must be in (0, pi]");
  if (spec.substeps && (*spec.substeps < 1 || *spec.substeps > 1000)) bad("substeps must be in [1, 1000]");
  if (spec.environment.terrain == Terrain::Barriers) {
    const BarrierSpec& b = spec.environment.barriers;
    const auto positive = [&](const char* name, double v) {
      if (!std::isfinite(v) || v <= 0.0) bad(std::string("barriers.") + name + " must be > 0");
    };
    positive("height_m", b.height_m);
    positive("depth_m", b.depth_m);
    positive("spacing_m", b.spacing_m);
    if (b.count < 0 || b.count > 10000) bad("barriers.count must be in [0, 10000]");
    if (!std::isfinite(b.first_x_m)) bad("barriers.first_x_m must be finite");
  }
}

}  // namespace

std::string_view to_string(EpisodeStatus status) {
  switch (status) {
    case EpisodeStatus::Running: return "running";
    case EpisodeStatus::StepLimit: return "step_limit";
    case EpisodeStatus::Fell: return "fell";
    case EpisodeStatus::Diverged: return "diverged";
  }
  return "unknown";
}

Episode::Episode(std::shared_ptr<const RobotModel> model, const EpisodeSpec& spec) {
  if (!model) throw std::invalid_argument("episode: no robot model");
  validate(*model);
  check_spec(spec);
  state_ = std::make_unique<EpisodeState>();
  EpisodeState& s = *state_;
  s.model = std::move(model);
  s.spec = spec;
  const RobotModel& m = *s.model;
  s.substeps = spec.substeps.value_or(m.substeps);
  s.dt = m.control_period_s / s.substeps;
  s.sensor_noise = spec.sensor_noise.value_or(m.sensor_noise);
  s.contact_sensors = spec.contact_sensors.value_or(m.contact_sensors_enabled);
  s.fall_min_height_m = spec.fall_min_height_m.value_or(m.fall.min_height_m);
  s.fall_max_tilt_rad = spec.fall_max_tilt_rad.value_or(m.fall.max_tilt_rad);
  s.noise_rng.reseed(isee::derive_seed(spec.seed, {static_cast<std::uint64_t>(isee::Stream::SensorNoise)}));
  s.target.assign(m.dofs.size(), 0.0);
  s.target_rate.assign(m.dofs.size(), 0.0);
  s.paw_force.assign(m.contact_sensors.size(), 0.0);
  s.joint_torque.assign(m.dofs.size(), 0.0);
  build_world(s);
  for (int i = 0; i < m.n_dof(); ++i) s.target[i] = dof_angle(s, i);  // hold the start pose
  s.obs.step = 0;
  sense(s);
}

Episode::~Episode() = default;
Episode::Episode(Episode&&) noexcept = default;
Episode& Episode::operator=(Episode&&) noexcept = default;

const Observation& Episode::observation() const { return state_->obs; }
const RobotModel& Episode::model() const { return *state_->model; }

std::vector<BodyPose> Episode::body_poses() const {
  std::vector<BodyPose> out(state_->bodies.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const dReal* p = dBodyGetPosition(state_->bodies[i]);
    const dReal* q = dBodyGetQuaternion(state_->bodies[i]);  // w, x, y, z
    out[i].pos = {p[0], p[1], p[2]};
    out[i].quat = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  }
  return out;
}
const EpisodeSpec& Episode::spec() const { return state_->spec; }

const Observation& Episode::step(std::span<const double> motor_commands) {
  EpisodeState& s = *state_;
  const RobotModel& m = *s.model;
  if (s.obs.done) throw std::logic_error("episode is done (" + std::string(to_string(s.obs.status)) + ")");
  if (motor_commands.size() != m.dofs.size())
    throw std::invalid_argument("expected " + std::to_string(m.dofs.size()) + " motor commands, got " +
                                std::to_string(motor_commands.size()));
  for (std::size_t i = 0; i < motor_commands.size(); ++i)
    if (!std::isfinite(motor_commands[i]))
      throw std::invalid_argument("motor command '" + m.dofs[i].name + ".cmd' is not finite");
  for (std::size_t i = 0; i < motor_commands.size(); ++i) {
    const double target = to_angle(m.dofs[i], motor_commands[i]);
    s.target_rate[i] = (target - s.target[i]) / m.control_period_s;
    s.target[i] = target;
  }

  std::fill(s.paw_force.begin(), s.paw_force.end(), 0.0);
  std::fill(s.joint_torque.begin(), s.joint_torque.end(), 0.0);
  for (int k = 0; k < s.substeps; ++k) {
    actuate(s);
    collide(s);
    dWorldStep(s.ode.world(), s.dt);
    accumulate_feedback(s);
  }
  ++s.obs.step;
  sense(s);
  return s.obs;
}

}  // namespace yars
