#pragma once
// FakeSim: a SimPort over a trivial world, so the closed loop can be tested exactly. Each episode is
// a point on a line: the motor "v.cmd" sets its velocity, x(k+1) = x(k) + v·dt with dt = 1; the
// sensor "x.sense" reads x (plus 0.5·seed so seeds matter), observables are "x" and "v". An
// episode falls ("fell") when x exceeds fall_x.
#include <map>
#include <stdexcept>

#include "hinton/eval/sim_port.hpp"

namespace evaltest {

class FakeSim final : public hinton::SimPort {
 public:
  double fall_x = 1e9;
  std::size_t max_in_flight = 0;  // largest number of episodes stepped in one batch
  std::size_t resets = 0, steps = 0, closes = 0;
  bool overlapping = false;                  // claim a wire to hide: evaluate keeps batches in flight
  std::size_t tickets = 0, max_tickets = 0;  // batches started and not finished, and the most at once

  FakeSim() {
    layout_.robot = "point";
    layout_.sensors = {"x.sense"};
    layout_.motors = {"v.cmd", "unused.cmd"};
    layout_.observables = {"x", "v"};
  }
  const hinton::SimLayout& layout() const override { return layout_; }
  void reset(std::span<const hinton::SimReset> r, std::span<hinton::SimObservation> out) override {
    for (std::size_t i = 0; i < r.size(); ++i) {
      ++resets;
      Ep e{0.0, 0.0, 0, r[i].max_steps, 0.5 * static_cast<double>(r[i].seed)};
      eps_[r[i].episode_id] = e;
      fill(eps_[r[i].episode_id], out[i]);
    }
  }
  void step(std::span<const hinton::SimStep> s, std::span<hinton::SimObservation> out) override {
    max_in_flight = std::max(max_in_flight, s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      ++steps;
      auto it = eps_.find(s[i].episode_id);
      if (it == eps_.end() || it->second.k != s[i].step) {
        out[i] = {};
        out[i].status = hinton::SimStatus::Error;
        out[i].done = true;
        out[i].error = "bad episode or step";
        continue;
      }
      auto& e = it->second;
      e.v = std::clamp(s[i].motors[0], -1.0, 1.0);
      e.x += e.v;
      ++e.k;
      fill(e, out[i]);
    }
  }
  void close(std::span<const std::uint64_t> ids) override {
    for (auto id : ids) closes += eps_.erase(id);
  }
  std::uint64_t new_episode_id() override { return next_++; }
  bool overlaps() const override { return overlapping; }
  std::uint64_t start_step(std::span<const hinton::SimStep> s) override {
    max_tickets = std::max(max_tickets, ++tickets);
    return SimPort::start_step(s);
  }
  void finish_step(std::uint64_t ticket, std::span<hinton::SimObservation> out) override {
    --tickets;
    SimPort::finish_step(ticket, out);
  }
  std::size_t open() const { return eps_.size(); }

 private:
  struct Ep {
    double x, v;
    std::uint64_t k;
    std::uint32_t max_steps;
    double offset;
  };
  void fill(const Ep& e, hinton::SimObservation& o) const {
    o = {};
    o.step = e.k;
    o.t = static_cast<double>(e.k);
    o.sensors = {e.x + e.offset};
    o.observables = {e.x, e.v};
    if (e.x > fall_x) {
      o.done = true;
      o.status = hinton::SimStatus::Fell;
    } else if (e.max_steps > 0 && e.k >= e.max_steps) {
      o.done = true;
      o.status = hinton::SimStatus::StepLimit;
    }
  }
  hinton::SimLayout layout_;
  std::map<std::uint64_t, Ep> eps_;
  std::uint64_t next_ = 1;
};

// A network with one output "v.cmd" = tanh(bias) constant, optionally reading "x.sense".
inline hinton::NetSpec constant_speed_net(double bias) {
  hinton::NetSpec n;
  n.neurons.push_back({1, hinton::Role::Output, bias, "v.cmd", ""});
  return n;
}

}  // namespace evaltest
