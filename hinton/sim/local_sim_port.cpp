#include "hinton/sim/local_sim_port.hpp"

#include <algorithm>
#include <stdexcept>

namespace hinton {
namespace {

SimStatus status_of(yars::EpisodeStatus s) {
  switch (s) {
    case yars::EpisodeStatus::Running: return SimStatus::Running;
    case yars::EpisodeStatus::StepLimit: return SimStatus::StepLimit;
    case yars::EpisodeStatus::Fell: return SimStatus::Fell;
    case yars::EpisodeStatus::Diverged: return SimStatus::Diverged;
  }
  return SimStatus::Error;
}

void copy(const yars::Observation& o, SimObservation& out) {
  out.step = o.step;
  out.t = o.t;
  out.sensors = o.sensors;
  out.observables = o.observables;
  out.done = o.done;
  out.status = status_of(o.status);
  out.error.clear();
}

void fail(SimObservation& out, std::string text) {
  out = SimObservation{};
  out.done = true;
  out.status = SimStatus::Error;
  out.error = std::move(text);
}

}  // namespace

yars::EpisodeSpec to_episode_spec(const SimReset& r) {
  return yars::episode_spec(r.settings ? *r.settings : SimSettings{}, r.seed, r.max_steps);
}

LocalSimPort::LocalSimPort(std::shared_ptr<const yars::RobotModel> model, unsigned threads)
    : model_(std::move(model)), pool_(threads) {
  const auto d = yars::describe(*model_);
  layout_.robot = d.robot;
  layout_.control_period_s = d.control_period_s;
  for (const auto& c : d.sensors) layout_.sensors.push_back(c.name);
  for (const auto& c : d.motors) layout_.motors.push_back(c.name);
  for (const auto& c : d.observables) layout_.observables.push_back(c.name);
}

void LocalSimPort::reset(std::span<const SimReset> resets, std::span<SimObservation> out) {
  std::vector<std::unique_ptr<yars::Episode>> made(resets.size());
  pool_.parallel_for(resets.size(), [&](std::size_t i) {
    try {
      made[i] = std::make_unique<yars::Episode>(model_, to_episode_spec(resets[i]));
      copy(made[i]->observation(), out[i]);
    } catch (const std::exception& e) {
      fail(out[i], std::string("reset failed: ") + e.what());
    }
  });
  for (std::size_t i = 0; i < resets.size(); ++i)
    if (made[i]) {
      if (observer_) observer_(resets[i].episode_id, *made[i]);
      episodes_[resets[i].episode_id] = std::move(made[i]);
    }
}

void LocalSimPort::step(std::span<const SimStep> steps, std::span<SimObservation> out) {
  std::vector<yars::Episode*> eps(steps.size(), nullptr);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    auto it = episodes_.find(steps[i].episode_id);
    if (it != episodes_.end()) eps[i] = it->second.get();
  }
  pool_.parallel_for(steps.size(), [&](std::size_t i) {
    if (eps[i] == nullptr) return fail(out[i], "unknown episode " + std::to_string(steps[i].episode_id));
    try {
      copy(eps[i]->step(steps[i].motors), out[i]);
    } catch (const std::exception& e) {
      fail(out[i], e.what());
    }
  });
  if (observer_)
    for (std::size_t i = 0; i < steps.size(); ++i)
      if (eps[i] != nullptr) observer_(steps[i].episode_id, *eps[i]);
}

void LocalSimPort::close(std::span<const std::uint64_t> ids) {
  for (auto id : ids) episodes_.erase(id);
}

LocalLanes::LocalLanes(const std::shared_ptr<const yars::RobotModel>& model, unsigned lanes) {
  for (unsigned i = 0; i < std::max(1u, lanes); ++i) ports_.push_back(std::make_unique<LocalSimPort>(model, 1));
}

std::vector<SimPort*> LocalLanes::ports() const {
  std::vector<SimPort*> out;
  for (const auto& p : ports_) out.push_back(p.get());
  return out;
}

}  // namespace hinton
