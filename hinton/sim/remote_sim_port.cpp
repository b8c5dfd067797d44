#include "hinton/sim/remote_sim_port.hpp"

#include "proto/settings_codec.hpp"

#include <algorithm>

namespace hinton {
namespace {

namespace pb = isee::sim::v1;

SimStatus status_of(pb::EpisodeStatus s) {
  switch (s) {
    case pb::RUNNING: return SimStatus::Running;
    case pb::STEP_LIMIT: return SimStatus::StepLimit;
    case pb::FELL: return SimStatus::Fell;
    case pb::DIVERGED: return SimStatus::Diverged;
    default: return SimStatus::Error;
  }
}

void decode(const pb::Result& r, SimObservation& out) {
  out = SimObservation{};
  if (r.has_error()) {
    out.done = true;
    out.status = SimStatus::Error;
    out.error = pb::ErrorCode_Name(r.error().code()) + ": " + r.error().text();
    return;
  }
  const auto& o = r.observation();
  out.step = o.step();
  out.t = o.t();
  out.sensors.assign(o.sensors().begin(), o.sensors().end());
  out.observables.assign(o.observables().begin(), o.observables().end());
  out.done = o.done();
  out.status = status_of(o.status());
  if (out.status == SimStatus::Error) out.error = "unknown episode status " + std::to_string(o.status());
}

void encode(const SimReset& r, pb::Reset& out) {
  out.set_episode_id(r.episode_id);
  out.set_seed(r.seed);
  out.set_max_steps(r.max_steps);
  if (r.settings == nullptr) return;
  isee::encode_settings(*r.settings, out);
}

}  // namespace

RemoteSimPort::RemoteSimPort(const std::string& endpoint, std::chrono::milliseconds timeout, const std::string& peer,
                             const isee::curve::ClientSecurity& security)
    : client_(endpoint, timeout, peer, security) {
  const auto& robot = client_.welcome().robot();
  layout_.robot = robot.robot();
  layout_.control_period_s = robot.control_period_s();
  for (const auto& c : robot.sensors()) layout_.sensors.push_back(c.name());
  for (const auto& c : robot.motors()) layout_.motors.push_back(c.name());
  for (const auto& c : robot.observables()) layout_.observables.push_back(c.name());
  max_commands_ = std::max<std::size_t>(1, client_.welcome().max_commands());
}

void RemoteSimPort::reset(std::span<const SimReset> resets, std::span<SimObservation> out) {
  // A simulator ignores fields newer than its minor version: refuse what it would silently drop
  // (the episode's status Error), and send the rest.
  const auto minor = client_.welcome().minor();
  std::vector<std::size_t> sent;
  for (std::size_t i = 0; i < resets.size(); ++i) {
    const auto newer = resets[i].settings
                           ? isee::field_newer_than(*resets[i].settings, minor, isee::SettingsProtocol::Sim)
                           : std::nullopt;
    if (newer) {
      out[i] = SimObservation{};
      out[i].done = true;
      out[i].status = SimStatus::Error;
      out[i].error = *newer + " needs a newer simulator: this one speaks isee.sim 1." + std::to_string(minor);
    } else {
      sent.push_back(i);
    }
  }
  for (std::size_t begin = 0; begin < sent.size(); begin += max_commands_) {
    const std::size_t end = std::min(sent.size(), begin + max_commands_);
    pb::Request req;
    for (std::size_t k = begin; k < end; ++k) encode(resets[sent[k]], *req.add_commands()->mutable_reset());
    const auto reply = client_.call(req);
    for (std::size_t k = begin; k < end; ++k) decode(reply.results(static_cast<int>(k - begin)), out[sent[k]]);
  }
}

void RemoteSimPort::step(std::span<const SimStep> steps, std::span<SimObservation> out) {
  finish_step(start_step(steps), out);
}

std::uint64_t RemoteSimPort::start_step(std::span<const SimStep> steps) {
  auto& sent = tickets_[next_ticket_];
  for (std::size_t begin = 0; begin < steps.size(); begin += max_commands_) {
    const std::size_t end = std::min(steps.size(), begin + max_commands_);
    pb::Request req;
    for (std::size_t i = begin; i < end; ++i) {
      auto* s = req.add_commands()->mutable_step();
      s->set_episode_id(steps[i].episode_id);
      s->set_step(steps[i].step);
      s->mutable_motors()->Assign(steps[i].motors.begin(), steps[i].motors.end());
    }
    sent.emplace_back(client_.send(req), end - begin);
  }
  return next_ticket_++;
}

void RemoteSimPort::finish_step(std::uint64_t ticket, std::span<SimObservation> out) {
  const auto it = tickets_.find(ticket);
  if (it == tickets_.end())
    throw std::logic_error("finish_step: ticket " + std::to_string(ticket) + " was not started");
  const auto sent = std::move(it->second);
  tickets_.erase(it);
  std::size_t at = 0;
  for (const auto& [id, count] : sent) {
    const auto reply = client_.receive(id);
    for (std::size_t i = 0; i < count; ++i) decode(reply.results(static_cast<int>(i)), out[at + i]);
    at += count;
  }
}

void RemoteSimPort::close(std::span<const std::uint64_t> ids) {
  for (std::size_t begin = 0; begin < ids.size(); begin += max_commands_) {
    const std::size_t end = std::min(ids.size(), begin + max_commands_);
    pb::Request req;
    for (std::size_t i = begin; i < end; ++i) req.add_commands()->mutable_close()->set_episode_id(ids[i]);
    client_.call(req);  // per-episode errors (already gone) are harmless here
  }
}

}  // namespace hinton
