#pragma once
// SimPort: what the closed loop needs of a simulator, batched. LocalSimPort (yars in process) and
// RemoteSimPort (isee.sim over ZeroMQ) implement it in hinton/sim; tests use fakes. The layout of
// sensors, motors and observables comes from the simulator, so hinton works with any robot.
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/episode_settings.hpp"
#include "common/input_error.hpp"

namespace hinton {

// Episode settings: the one struct of common/episode_settings.hpp (validated by
// isee::settings_problems; ranges in proto/sim.proto).
using SimSettings = isee::EpisodeSettings;

struct SimLayout {
  std::string robot;
  double control_period_s = 0.008;
  std::vector<std::string> sensors, motors, observables;
};

// Position of a channel in one of the layout's lists; isee::InputError naming it when the
// simulator has none (e.g. a robot without the Aibo's legs).
inline std::size_t observable_index(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  throw isee::InputError("the simulator has no observable '" + name + "'");
}

enum class SimStatus : std::uint8_t { Running, StepLimit, Fell, Diverged, Error };

struct SimObservation {
  std::uint64_t step = 0;
  double t = 0.0;
  std::vector<double> sensors;
  std::vector<double> observables;
  bool done = false;
  SimStatus status = SimStatus::Running;
  std::string error;  // status Error: the simulator's text
};

struct SimReset {
  std::uint64_t episode_id = 0;
  std::uint64_t seed = 0;
  std::uint32_t max_steps = 0;
  const SimSettings* settings = nullptr;
};

struct SimStep {
  std::uint64_t episode_id = 0;
  std::uint64_t step = 0;
  std::span<const double> motors;
};

class SimPort {
 public:
  virtual ~SimPort() = default;
  virtual const SimLayout& layout() const = 0;
  // Starts (or restarts) episodes; out[i] receives the step-0 observation of resets[i].
  virtual void reset(std::span<const SimReset> resets, std::span<SimObservation> out) = 0;
  // Advances episodes by one tick; out[i] answers steps[i]. Per-episode failures come back as
  // status Error; transport failures throw.
  virtual void step(std::span<const SimStep> steps, std::span<SimObservation> out) = 0;
  virtual void close(std::span<const std::uint64_t> episode_ids) = 0;
  // A fresh episode id, unique for this port.
  virtual std::uint64_t new_episode_id() = 0;

  // Batches in flight: start_step sends a tick of some episodes and returns a ticket at once,
  // finish_step(ticket, out) waits for it. Between the two the caller may start another batch
  // (other episodes) and work on the last one's results, so the network and the controller
  // overlap the physics. The motor spans must stay valid until finish_step. A port that cannot
  // overlap (in process: there is no wire to hide) steps in finish_step; overlaps() says which.
  virtual bool overlaps() const { return false; }
  virtual std::uint64_t start_step(std::span<const SimStep> steps) {
    started_.emplace_back(next_ticket_, std::vector<SimStep>(steps.begin(), steps.end()));
    return next_ticket_++;
  }
  virtual void finish_step(std::uint64_t ticket, std::span<SimObservation> out) {
    for (auto it = started_.begin(); it != started_.end(); ++it)
      if (it->first == ticket) {
        const auto steps = std::move(it->second);
        started_.erase(it);
        step(steps, out);
        return;
      }
    throw std::logic_error("finish_step: ticket " + std::to_string(ticket) + " was not started");
  }

 private:
  std::vector<std::pair<std::uint64_t, std::vector<SimStep>>> started_;
  std::uint64_t next_ticket_ = 1;
};

}  // namespace hinton
