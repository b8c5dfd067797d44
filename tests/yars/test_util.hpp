#pragma once
// Shared helpers of the yars tests: run scripted episodes, hash trajectories, read observables by
// name.
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "yars/core/episode.hpp"
#include "yars/core/sine_gait.hpp"
#include "yars/load/robot_loader.hpp"

namespace yars::test {

inline std::shared_ptr<const RobotModel> aibo() {
  static const auto model = load_robot("aibo");
  return model;
}

inline int index_of(const std::vector<ChannelInfo>& channels, const std::string& name) {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].name == name) return static_cast<int>(i);
  throw std::out_of_range("no channel '" + name + "'");
}

// FNV-1a over the bytes of every sensor and observable value of every step.
struct TrajectoryHash {
  std::uint64_t h = 1469598103934665603ull;
  void add(const Observation& o) {
    for (const auto* v : {&o.sensors, &o.observables})
      for (double x : *v) {
        unsigned char b[sizeof(double)];
        std::memcpy(b, &x, sizeof x);
        for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
      }
  }
};

using Script = std::function<std::vector<double>(const Observation&)>;

inline Script sine_script(const RobotModel& m, SineGait g = {}) {
  return [&m, g](const Observation& o) { return sine_gait_commands(m, o.t, g); };
}

inline Script zero_script(const RobotModel& m) {
  const std::size_t n = m.dofs.size();
  return [n](const Observation&) { return std::vector<double>(n, 0.0); };
}

struct RunResult {
  std::uint64_t hash = 0;
  Observation last;
  std::vector<Observation> trace;  // only if keep_trace
};

inline RunResult run(std::shared_ptr<const RobotModel> m, EpisodeSpec spec, std::uint32_t steps, const Script& script,
                     bool keep_trace = false) {
  spec.max_steps = steps;
  Episode e(m, spec);
  TrajectoryHash h;
  RunResult r;
  h.add(e.observation());
  if (keep_trace) r.trace.push_back(e.observation());
  while (!e.observation().done) {
    const Observation& o = e.step(script(e.observation()));
    h.add(o);
    if (keep_trace) r.trace.push_back(o);
  }
  r.hash = h.h;
  r.last = e.observation();
  return r;
}

// Mean forward speed (m/s) of the sine gait between t = 2 s and the end (flying start).
inline double gait_speed(std::shared_ptr<const RobotModel> m, EpisodeSpec spec, double seconds = 10.0) {
  const auto steps = static_cast<std::uint32_t>(seconds / m->control_period_s + 0.5);
  const auto r = run(m, spec, steps, sine_script(*m), true);
  if (r.last.status != EpisodeStatus::StepLimit) return -1.0;
  const auto start = static_cast<std::size_t>(2.0 / m->control_period_s + 0.5);
  return (r.last.observables[0] - r.trace.at(start).observables[0]) / (r.last.t - r.trace.at(start).t);
}

}  // namespace yars::test
