// Stage 1 of hinton::evaluate: make each task ready to run, queue its trials.
#include <stdexcept>

#include "hinton/eval/episode_batch.hpp"

namespace hinton::detail {

EpisodeBatch::EpisodeBatch(std::span<const EvalTask> t, SimPort& p, const EvaluateOptions& o)
    : tasks(t), port(p), options(o), layout(p.layout()), prepared(t.size()), accounts(t.size()) {}

void prepare_tasks(EpisodeBatch& b) {
  ChannelSet channels{b.layout.observables, b.layout.motors, b.layout.sensors, {}, b.layout.control_period_s};
  for (std::size_t i = 0; i < b.tasks.size(); ++i) {
    auto& p = b.prepared[i];
    const auto& task = b.tasks[i];
    try {
      if (auto errs = validation_errors(task.spec); !errs.empty()) {
        std::string msg = "bad evaluation spec:";
        for (auto& m : errs) msg += " " + m + ";";
        throw std::invalid_argument(msg);
      }
      p.net = compile(task.network);
      p.binding = bind_channels(*p.net, b.layout.sensors, b.layout.motors);
      channels.neurons.clear();
      for (std::size_t pos = 0; pos < p.net->n_neuron(); ++pos) channels.neurons.push_back(p.net->name_at(pos));
      const auto terms = task.spec.terms.empty() ? default_terms() : task.spec.terms;
      p.terms = bind_terms(terms, channels);
      for (auto pos : p.net->positions_by_id()) p.ids_by_id.push_back(p.net->id_at(pos));
    } catch (const std::exception& e) {
      p.net.reset();
      b.accounts[i].error = e.what();
      continue;
    }
    b.accounts[i].trial_fitness.assign(task.spec.trial_seeds.size(), 0.0);
    b.accounts[i].trial_terms.assign(task.spec.trial_seeds.size(), std::vector<double>(p.terms.size(), 0.0));
    for (std::size_t k = 0; k < task.spec.trial_seeds.size(); ++k) b.pending.emplace_back(i, k);
  }
}

}  // namespace hinton::detail
