// Stage 1 of hinton::evaluate: make each task ready to run, queue its trials; and the tasks that
// join a running evaluation through its feed.
#include <algorithm>
#include <stdexcept>

#include "hinton/eval/episode_batch.hpp"

namespace hinton::detail {
namespace {

void prepare_task(EpisodeBatch& b, std::size_t i) {
  auto& p = b.prepared[i];
  const auto& task = b.tasks[i];
  auto& account = b.accounts[i];
  if (b.options.clock && b.options.on_result) account.joined_s = b.options.clock();
  try {
    if (auto errs = validation_errors(task.spec); !errs.empty()) {
      std::string msg = "bad evaluation spec:";
      for (auto& m : errs) msg += " " + m + ";";
      throw std::invalid_argument(msg);
    }
    p.net = compile(task.network);
    p.binding = bind_channels(*p.net, b.layout.sensors, b.layout.motors);
    ChannelSet channels{b.layout.observables, b.layout.motors, b.layout.sensors, {}, b.layout.control_period_s};
    for (std::size_t pos = 0; pos < p.net->n_neuron(); ++pos) channels.neurons.push_back(p.net->name_at(pos));
    const auto terms = task.spec.terms.empty() ? default_terms() : task.spec.terms;
    p.terms = bind_terms(terms, channels);
    for (auto pos : p.net->positions_by_id()) p.ids_by_id.push_back(p.net->id_at(pos));
  } catch (const std::exception& e) {
    p.net.reset();
    account.error = e.what();
    report_if_done(b, i);
    return;
  }
  const std::size_t trials = task.spec.trial_seeds.size();
  account.trial_fitness.assign(trials, 0.0);
  account.trial_terms.assign(trials, std::vector<double>(p.terms.size(), 0.0));
  account.trials_left = trials;
  for (std::size_t k = 0; k < trials; ++k) b.pending.emplace_back(i, k);
}

// Stops every unreported task with this id: its trials not started are dropped, its running
// episodes are closed uncounted at their next tick (end_tick).
void cancel_task(EpisodeBatch& b, std::uint64_t id) {
  for (std::size_t i = 0; i < b.tasks.size(); ++i) {
    auto& a = b.accounts[i];
    if (b.tasks[i].task_id != id || a.reported || a.cancelled) continue;
    a.cancelled = true;
    a.aborted = true;
    std::erase_if(b.pending, [&](const auto& p) { return p.first == i; });
  }
}

}  // namespace

EpisodeBatch::EpisodeBatch(std::span<const EvalTask> t, SimPort& p, const EvaluateOptions& o)
    : tasks(t.begin(), t.end()), port(p), options(o), layout(p.layout()), prepared(t.size()), accounts(t.size()) {}

void prepare_tasks(EpisodeBatch& b) {
  for (std::size_t i = 0; i < b.tasks.size(); ++i) prepare_task(b, i);
}

bool take_feed(EpisodeBatch& b) {
  if (!b.options.feed) return false;
  b.feed.tasks.clear();
  b.feed.cancelled.clear();
  b.options.feed(b.feed);
  for (auto& t : b.feed.tasks) {
    b.tasks.push_back(std::move(t));
    b.prepared.emplace_back();
    b.accounts.emplace_back();
    prepare_task(b, b.tasks.size() - 1);
  }
  for (auto id : b.feed.cancelled) cancel_task(b, id);
  return !b.feed.tasks.empty() || !b.feed.cancelled.empty();
}

}  // namespace hinton::detail
