#include "hinton/eval/evaluate.hpp"

#include <cmath>
#include <deque>
#include <memory>
#include <optional>
#include <stdexcept>

#include "hinton/core/binding.hpp"
#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"
#include "hinton/core/step.hpp"

namespace hinton {
namespace {

// A task made ready to run: compiled, bound to the simulator's channels, terms resolved.
struct Prepared {
  std::string error;
  std::optional<CompiledNet> net;
  ChannelBinding binding;
  std::vector<BoundTerm> terms;
  std::vector<std::uint32_t> ids_by_id;  // neuron ids ascending (trace order)
};

// One (task, trial) episode in flight.
struct Running {
  std::size_t task;
  std::size_t trial;
  std::uint64_t episode_id;
  NetState state;
  TrialFitness fitness;
  std::vector<double> inputs;
  std::vector<double> motors;
  std::vector<double> outputs_by_id;
  SimObservation obs;
};

struct TaskAcc {
  std::vector<double> trial_fitness;
  std::vector<std::vector<double>> trial_terms;
  std::uint64_t ticks = 0;
  bool fell = false;
  bool aborted = false;
  std::string error;
};

void compute_motors(const Prepared& p, Running& r, std::uint32_t updates) {
  gather_inputs(p.binding, r.obs.sensors, r.inputs);
  for (std::uint32_t u = 0; u < updates; ++u) step(*p.net, r.state, r.inputs);
  scatter_outputs(p.binding, *p.net, r.state, r.motors);
}

void fill_trace_outputs(const Prepared& p, Running& r) {
  const auto& order = p.net->positions_by_id();
  for (std::size_t i = 0; i < order.size(); ++i)
    r.outputs_by_id[i] = r.state.outputs()[static_cast<Eigen::Index>(order[i])];
}

}  // namespace

std::vector<FitnessTerm> default_terms() { return {FitnessTerm{TermKind::SignedSquareSum, "x", 1.0, "", 0.0}}; }

std::string_view eval_status_name(EvalStatus status) {
  switch (status) {
    case EvalStatus::Ok: return "ok";
    case EvalStatus::Fell: return "fell";
    case EvalStatus::Aborted: return "aborted";
    case EvalStatus::Error: return "error";
  }
  return "?";
}

std::vector<std::string> validation_errors(const EvalSpec& s) {
  std::vector<std::string> e;
  if (s.steps == 0) e.push_back("steps must be at least 1");
  if (s.warmup_steps >= s.steps && s.steps > 0)
    e.push_back("warmup_steps (" + std::to_string(s.warmup_steps) + ") must be below steps (" +
                std::to_string(s.steps) + ")");
  if (s.trial_seeds.empty()) e.push_back("trial_seeds must hold at least one seed");
  if (s.net_updates_per_tick < 1 || s.net_updates_per_tick > 100)
    e.push_back("net_updates_per_tick must be in [1, 100]");
  for (std::size_t i = 0; i < s.terms.size(); ++i) {
    if (!std::isfinite(s.terms[i].weight)) e.push_back("terms[" + std::to_string(i) + "].weight is not finite");
    if (s.terms[i].channel.empty()) e.push_back("terms[" + std::to_string(i) + "].channel is empty");
  }
  for (const auto& p : isee::settings_problems(s.sim)) e.push_back(p.message);
  return e;
}

std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks, SimPort& port, const EvaluateOptions& options) {
  const double t0 = options.clock ? options.clock() : 0.0;
  const SimLayout& layout = port.layout();
  const ChannelSet channels{layout.observables, layout.motors, layout.sensors};

  std::vector<Prepared> prepared(tasks.size());
  std::vector<TaskAcc> acc(tasks.size());
  std::deque<std::pair<std::size_t, std::size_t>> pending;  // (task, trial) in order
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    auto& p = prepared[i];
    const auto& task = tasks[i];
    try {
      if (auto errs = validation_errors(task.spec); !errs.empty()) {
        std::string msg = "bad evaluation spec:";
        for (auto& m : errs) msg += " " + m + ";";
        throw std::invalid_argument(msg);
      }
      p.net = compile(task.network);
      p.binding = bind_channels(*p.net, layout.sensors, layout.motors);
      const auto terms = task.spec.terms.empty() ? default_terms() : task.spec.terms;
      p.terms = bind_terms(terms, channels);
      for (auto pos : p.net->positions_by_id()) p.ids_by_id.push_back(p.net->id_at(pos));
    } catch (const std::exception& e) {
      p.error = e.what();
      p.net.reset();
      acc[i].error = p.error;
      continue;
    }
    acc[i].trial_fitness.assign(task.spec.trial_seeds.size(), 0.0);
    acc[i].trial_terms.assign(task.spec.trial_seeds.size(), std::vector<double>(p.terms.size(), 0.0));
    for (std::size_t k = 0; k < task.spec.trial_seeds.size(); ++k) pending.emplace_back(i, k);
  }

  std::vector<std::unique_ptr<Running>> active;
  std::vector<SimReset> resets;
  std::vector<SimStep> steps;
  std::vector<SimObservation> out;
  std::vector<std::uint64_t> to_close;
  bool cancelled = false;

  auto finish = [&](Running& r, bool counted) {
    auto& a = acc[r.task];
    a.ticks += r.obs.step;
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
    to_close.push_back(r.episode_id);
  };

  auto trace_tick = [&](Running& r, std::span<const double> motors_sent) {
    if (!options.trace) return;
    const Prepared& p = prepared[r.task];
    fill_trace_outputs(p, r);
    options.trace(TraceTick{tasks[r.task].task_id, r.trial, r.obs, motors_sent, p.ids_by_id, r.outputs_by_id});
  };

  while (!pending.empty() || !active.empty()) {
    if (options.cancelled && options.cancelled()) {
      cancelled = true;
      break;
    }
    // Start episodes up to the concurrency limit.
    const std::size_t first_new = active.size();
    resets.clear();
    while (!pending.empty() && active.size() < options.max_concurrent_episodes) {
      auto [ti, trial] = pending.front();
      pending.pop_front();
      const Prepared& p = prepared[ti];
      const auto& spec = tasks[ti].spec;
      auto r = std::unique_ptr<Running>(new Running{ti,
                                                    trial,
                                                    port.new_episode_id(),
                                                    NetState(*p.net),
                                                    TrialFitness(p.terms),
                                                    std::vector<double>(p.net->n_input()),
                                                    std::vector<double>(layout.motors.size(), 0.0),
                                                    std::vector<double>(p.net->n_neuron()),
                                                    {}});
      resets.push_back(SimReset{r->episode_id, spec.trial_seeds[trial], spec.steps, &spec.sim});
      active.push_back(std::move(r));
    }
    if (!resets.empty()) {
      out.assign(resets.size(), {});
      port.reset(resets, out);
      for (std::size_t i = 0; i < resets.size(); ++i) {
        Running& r = *active[first_new + i];
        r.obs = std::move(out[i]);
        if (r.obs.status == SimStatus::Error || r.obs.done) continue;  // handled below
        if (r.obs.sensors.size() != layout.sensors.size()) {
          r.obs.status = SimStatus::Error;
          r.obs.error = "observation has " + std::to_string(r.obs.sensors.size()) + " sensors, expected " +
                        std::to_string(layout.sensors.size());
          continue;
        }
        trace_tick(r, r.motors);
        compute_motors(prepared[r.task], r, tasks[r.task].spec.net_updates_per_tick);
      }
    }
    // Episodes that ended at reset (error) leave before stepping.
    to_close.clear();
    std::vector<std::unique_ptr<Running>> still;
    for (auto& r : active) {
      if (r->obs.status == SimStatus::Error || r->obs.done)
        finish(*r, r->obs.status != SimStatus::Error);
      else
        still.push_back(std::move(r));
    }
    active.swap(still);
    if (!to_close.empty()) port.close(to_close);
    if (active.empty()) continue;

    // One tick of every active episode in one batch.
    steps.clear();
    for (auto& r : active) steps.push_back(SimStep{r->episode_id, r->obs.step, r->motors});
    out.assign(steps.size(), {});
    port.step(steps, out);
    to_close.clear();
    still.clear();
    for (std::size_t i = 0; i < active.size(); ++i) {
      Running& r = *active[i];
      r.obs = std::move(out[i]);
      const auto& spec = tasks[r.task].spec;
      if (r.obs.status == SimStatus::Error) {
        finish(r, false);
        continue;
      }
      if (r.obs.sensors.size() != layout.sensors.size() || r.obs.observables.size() != layout.observables.size()) {
        r.obs.status = SimStatus::Error;
        r.obs.error = "observation does not match the simulator's layout";
        finish(r, false);
        continue;
      }
      if (r.obs.step > spec.warmup_steps) r.fitness.add_tick(r.obs.observables, r.motors, r.obs.sensors);
      trace_tick(r, r.motors);
      if (r.obs.done || r.obs.step >= spec.steps) {
        finish(r, true);
        continue;
      }
      compute_motors(prepared[r.task], r, spec.net_updates_per_tick);
      still.push_back(std::move(active[i]));
    }
    active.swap(still);
    if (!to_close.empty()) port.close(to_close);
  }

  if (cancelled) {
    to_close.clear();
    for (auto& r : active) {
      acc[r->task].aborted = true;
      to_close.push_back(r->episode_id);
    }
    for (auto& [ti, trial] : pending) acc[ti].aborted = true;
    if (!to_close.empty()) port.close(to_close);
  }

  const double wall = options.clock ? options.clock() - t0 : 0.0;
  std::vector<EvalResult> results(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    auto& res = results[i];
    const auto& a = acc[i];
    res.task_id = tasks[i].task_id;
    res.ticks = a.ticks;
    res.wall_time_s = wall;
    if (!a.error.empty()) {
      res.status = EvalStatus::Error;
      res.error = a.error;
      continue;
    }
    if (a.aborted) {
      res.status = EvalStatus::Aborted;
      continue;
    }
    res.status = a.fell ? EvalStatus::Fell : EvalStatus::Ok;
    const double n = static_cast<double>(a.trial_fitness.size());
    const bool mean = tasks[i].spec.combine == Combine::Mean;
    double total = 0.0;
    for (double f : a.trial_fitness) total += f;
    res.fitness = mean ? total / n : total;
    res.trial_fitness = a.trial_fitness;
    for (std::size_t t = 0; t < prepared[i].terms.size(); ++t) {
      double v = 0.0;
      for (const auto& tt : a.trial_terms) v += tt[t];
      res.terms.push_back(TermResult{term_label(prepared[i].terms[t].term), mean ? v / n : v});
    }
  }
  return results;
}

}  // namespace hinton
