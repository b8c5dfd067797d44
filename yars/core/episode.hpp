#pragma once
// One simulated episode of a robot: owns its ODE world, advances it one control tick at a time.
// Episodes share nothing mutable, so several can run in parallel threads (each used by one thread
// at a time) and give bit-identical results regardless of threads: one world per episode with its
// own threading implementation, dWorldStep (QuickStep draws from ODE's process-global RNG), and
// every random number from isee::Rng streams derived from EpisodeSpec::seed.
#include <memory>
#include <span>

#include "yars/core/episode_spec.hpp"
#include "yars/core/ode_thread.hpp"
#include "yars/core/robot_description.hpp"
#include "yars/core/robot_model.hpp"

namespace yars {

struct EpisodeState;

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

  const RobotModel& model() const;
  const EpisodeSpec& spec() const;

 private:
  std::unique_ptr<EpisodeState> state_;
};

}  // namespace yars
