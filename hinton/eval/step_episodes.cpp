// Stages 2-5 of hinton::evaluate: episodes start, tick and end.
//
// Timing (the one-tick sensor->motor delay): the observation of tick k feeds the network; the
// motor commands it computes act during the tick k -> k+1; their effect first shows in
// observation k+1.
#include <array>
#include <optional>

#include "hinton/core/step.hpp"
#include "hinton/eval/episode_batch.hpp"

namespace hinton::detail {
namespace {

void compute_motors(const PreparedTask& p, RunningEpisode& r, std::uint32_t updates) {
  gather_inputs(p.binding, r.obs.sensors, r.inputs);
  for (std::uint32_t u = 0; u < updates; ++u) step(*p.net, r.state, r.inputs);
  scatter_outputs(p.binding, *p.net, r.state, r.motors);
}

void trace_tick(const EpisodeBatch& b, RunningEpisode& r, std::span<const double> motors_sent) {
  if (!b.options.trace) return;
  const PreparedTask& p = b.prepared[r.task];
  const auto& order = p.net->positions_by_id();
  for (std::size_t i = 0; i < order.size(); ++i)
    r.outputs_by_id[i] = r.state.outputs()[static_cast<Eigen::Index>(order[i])];
  b.options.trace(TraceTick{b.tasks[r.task].task_id, r.trial, r.obs, motors_sent, p.ids_by_id, r.outputs_by_id});
}

// An episode ends: its trial counts (unless it failed) and its simulator episode is closed.
void finish(EpisodeBatch& b, RunningEpisode& r, bool counted) {
  auto& a = b.accounts[r.task];
  a.ticks += r.obs.step;
  if (a.cancelled) counted = false;
  if (counted) {
    a.trial_fitness[r.trial] = r.fitness.total();
    a.trial_terms[r.trial] = r.fitness.term_values();
  }
  if (r.obs.status == SimStatus::Fell) a.fell = true;
  if (r.obs.status == SimStatus::Error && a.error.empty())
    a.error = "simulator error in trial " + std::to_string(r.trial) + ": " + r.obs.error;
  // A diverged simulation ends the trial like a fall: the controller drove the physics out of its
  // valid range, which must cost fitness but must not stop a long run.
  if (r.obs.status == SimStatus::Diverged) a.fell = true;
  b.to_close.push_back(r.episode_id);
  --a.trials_left;
  report_if_done(b, r.task);
}

}  // namespace

void start_episodes(EpisodeBatch& b, std::size_t most) {
  const std::size_t first_new = b.active.size();
  b.resets.clear();
  while (!b.pending.empty() && b.active.size() + b.elsewhere < b.options.max_concurrent_episodes &&
         b.resets.size() < most) {
    auto [ti, trial] = b.pending.front();
    b.pending.pop_front();
    const PreparedTask& p = b.prepared[ti];
    const auto& spec = b.tasks[ti].spec;
    auto r = std::unique_ptr<RunningEpisode>(new RunningEpisode{ti,
                                                                trial,
                                                                b.port.new_episode_id(),
                                                                NetState(*p.net),
                                                                TrialFitness(p.terms),
                                                                std::vector<double>(p.net->n_input()),
                                                                std::vector<double>(b.layout.motors.size(), 0.0),
                                                                std::vector<double>(p.net->n_neuron()),
                                                                {}});
    b.resets.push_back(SimReset{r->episode_id, spec.trial_seeds[trial], spec.steps, &spec.sim});
    b.active.push_back(std::move(r));
  }
  if (b.resets.empty()) return;
  b.out.assign(b.resets.size(), {});
  b.port.reset(b.resets, b.out);
  for (std::size_t i = 0; i < b.resets.size(); ++i) {
    RunningEpisode& r = *b.active[first_new + i];
    r.obs = std::move(b.out[i]);
    if (r.obs.status == SimStatus::Error || r.obs.done) continue;  // retire_ended
    if (r.obs.sensors.size() != b.layout.sensors.size()) {
      r.obs.status = SimStatus::Error;
      r.obs.error = "observation has " + std::to_string(r.obs.sensors.size()) + " sensors, expected " +
                    std::to_string(b.layout.sensors.size());
      continue;
    }
    trace_tick(b, r, r.motors);
    compute_motors(b.prepared[r.task], r, b.tasks[r.task].spec.net_updates_per_tick);
  }
}

void retire_ended(EpisodeBatch& b) {
  b.to_close.clear();
  b.kept.clear();
  for (auto& r : b.active) {
    if (r->obs.status == SimStatus::Error || r->obs.done)
      finish(b, *r, r->obs.status != SimStatus::Error);
    else
      b.kept.push_back(std::move(r));
  }
  b.active.swap(b.kept);
  if (!b.to_close.empty()) b.port.close(b.to_close);
}

std::uint64_t begin_tick(EpisodeBatch& b, const Group& group) {
  b.steps.clear();
  for (const auto& r : group) b.steps.push_back(SimStep{r->episode_id, r->obs.step, r->motors});
  return b.port.start_step(b.steps);
}

void end_tick(EpisodeBatch& b, Group& group, std::uint64_t ticket) {
  b.out.assign(group.size(), {});
  b.port.finish_step(ticket, b.out);
  b.to_close.clear();
  b.kept.clear();
  for (std::size_t i = 0; i < group.size(); ++i) {
    RunningEpisode& r = *group[i];
    r.obs = std::move(b.out[i]);
    const auto& spec = b.tasks[r.task].spec;
    if (r.obs.status == SimStatus::Error || b.accounts[r.task].cancelled) {
      finish(b, r, false);
      continue;
    }
    if (r.obs.sensors.size() != b.layout.sensors.size() || r.obs.observables.size() != b.layout.observables.size()) {
      r.obs.status = SimStatus::Error;
      r.obs.error = "observation does not match the simulator's layout";
      finish(b, r, false);
      continue;
    }
    if (r.obs.step > spec.warmup_steps)
      r.fitness.add_tick(r.obs.observables, r.motors, r.obs.sensors,
                         std::span<const double>(r.state.outputs().data(), r.state.outputs().size()));
    trace_tick(b, r, r.motors);
    if (r.obs.done || r.obs.step >= spec.steps) {
      finish(b, r, true);
      continue;
    }
    compute_motors(b.prepared[r.task], r, spec.net_updates_per_tick);
    b.kept.push_back(std::move(group[i]));
  }
  group.swap(b.kept);
  if (!b.to_close.empty()) b.port.close(b.to_close);
}

void step_episodes(EpisodeBatch& b) { end_tick(b, b.active, begin_tick(b, b.active)); }

// `n` groups, each a tick ahead of the next: while the simulator steps one, the others' replies
// travel or their networks compute the next motors. An episode's ticks are the same as in
// lockstep, so are its results; only the order of the calls differs.
bool run_overlapped(EpisodeBatch& b, std::size_t n) {
  std::vector<Group> groups(n);
  std::vector<std::optional<std::uint64_t>> tickets(n);
  const auto held = [&] {
    std::size_t count = 0;
    for (const auto& g : groups) count += g.size();
    return count;
  };
  // New episodes join the group whose turn it is, up to its even share of what runs and may start
  // (the first groups take the remainder), so that tasks arriving later through the feed spread
  // over the groups too.
  auto refill = [&](std::size_t g) {  // (b.active is where they start)
    take_feed(b);
    b.elsewhere = held();
    const std::size_t limit = b.options.max_concurrent_episodes;
    const std::size_t total = b.elsewhere + std::min(b.pending.size(), limit - std::min(b.elsewhere, limit));
    const std::size_t share = total / n + (g < total % n ? 1 : 0);
    start_episodes(b, share > groups[g].size() ? share - groups[g].size() : 0);
    retire_ended(b);
    for (auto& r : b.active) groups[g].push_back(std::move(r));
    b.active.clear();
  };
  bool cancelled = false;
  const auto waiting = [&] {
    for (const auto& t : tickets)
      if (t) return true;
    return false;
  };
  while ((take_feed(b), held() > 0 || !b.pending.empty())) {
    for (std::size_t g = 0; g < n; ++g) {
      if (tickets[g]) {
        end_tick(b, groups[g], *tickets[g]);
        tickets[g].reset();
      }
      if (b.options.cancelled && b.options.cancelled()) cancelled = true;
      if (cancelled) continue;
      refill(g);
      if (!groups[g].empty()) tickets[g] = begin_tick(b, groups[g]);
    }
    if (cancelled && !waiting()) break;
  }
  b.elsewhere = 0;
  for (auto& g : groups)
    for (auto& r : g) b.active.push_back(std::move(r));
  return cancelled;
}

void abort_running(EpisodeBatch& b) {
  b.to_close.clear();
  for (auto& r : b.active) {
    b.accounts[r->task].aborted = true;
    b.to_close.push_back(r->episode_id);
  }
  for (auto& [ti, trial] : b.pending) b.accounts[ti].aborted = true;
  if (!b.to_close.empty()) b.port.close(b.to_close);
}

}  // namespace hinton::detail
