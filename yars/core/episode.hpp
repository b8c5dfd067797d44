#pragma once
// One simulated episode of a robot: owns its ODE world (or, for a cart-pole robot, the analytic
// cart-pole of cart_pole.hpp), advances it one control tick at a time.
// Episodes share nothing mutable, so several can run in parallel threads (each used by one thread
// at a time) and give bit-identical results regardless of threads: one world per episode with its
// own threading implementation, dWorldStep (QuickStep draws from ODE's process-global RNG), and
// every random number from isee::Rng streams derived from EpisodeSpec::seed.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <vector>

#include "yars/core/episode_spec.hpp"
#include "yars/core/ode_thread.hpp"
#include "yars/core/robot_description.hpp"
#include "yars/core/robot_model.hpp"

namespace yars {

struct EpisodeState;
struct CartPoleRun;

// Where a rigid body is: its frame origin (= centre of mass, RobotModel::Body) in the world (m) and
// its orientation. For the root body, pos is the x, y, z of the observation.
struct BodyPose {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
};

class Episode {
 public:
  // Builds the world and places the robot; observation() is step 0. Throws std::invalid_argument
  // for an inconsistent model or spec (names the field).
  Episode(std::shared_ptr<const RobotModel> model, const EpisodeSpec& spec);
  ~Episode();
  Episode(Episode&&) noexcept;
  Episode& operator=(Episode&&) noexcept;
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  const Observation& observation() const;

  // One control tick: commands in [-1, 1] (clamped) in describe() motor order. Throws
  // std::invalid_argument on a wrong count or a non-finite value (naming the channel) and
  // std::logic_error once the episode is done.
  const Observation& step(std::span<const double> motor_commands);

  // Every body's pose now, in RobotModel::bodies order (for viewers; the observation carries what a
  // controller may see).
  std::vector<BodyPose> body_poses() const;

  const RobotModel& model() const;
  const EpisodeSpec& spec() const;

 private:
  std::unique_ptr<EpisodeState> state_;     // a robot of rigid bodies in ODE
  std::unique_ptr<CartPoleRun> cart_pole_;  // or the cart-pole (RobotModel::cart_pole)
};

}  // namespace yars
