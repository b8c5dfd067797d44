// hinton::evaluate_in_lanes: several closed loops side by side in one process.
//
// A port's own thread pool steps a tick's episodes in parallel, but it meets its threads at a
// barrier every tick and leaves the networks of all episodes to one thread between ticks. A lane
// is a whole closed loop (network, fitness and physics) on a port and a thread of its own, like a
// farm worker in lockstep without the wire: nothing is shared between lanes while they run.
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "hinton/eval/evaluate.hpp"

namespace hinton {

std::vector<EvalResult> evaluate_in_lanes(std::span<const EvalTask> tasks, std::span<SimPort* const> lanes,
                                          const EvaluateOptions& options) {
  if (lanes.empty()) throw std::invalid_argument("evaluate_in_lanes: no lane");
  for (const auto* lane : lanes)
    if (lane == nullptr) throw std::invalid_argument("evaluate_in_lanes: a lane without a port");
  if (lanes.size() == 1 || tasks.size() <= 1) return evaluate(tasks, *lanes[0], options);
  if (options.feed) throw std::invalid_argument("evaluate_in_lanes: a feed needs a single lane");

  // Dealt in turn, as the farm's ledger deals to its workers: lane k holds tasks k, k + n, ...
  const std::size_t n = std::min(lanes.size(), tasks.size());
  std::vector<std::vector<EvalTask>> shares(n);
  for (std::size_t i = 0; i < tasks.size(); ++i) shares[i % n].push_back(tasks[i]);

  EvaluateOptions lane_options = options;
  std::mutex reporting;
  if (options.on_result)
    lane_options.on_result = [&](const EvalResult& r) {
      const std::lock_guard lock(reporting);
      options.on_result(r);
    };
  if (options.trace)  // a task's ticks still come in order: each task runs in one lane
    lane_options.trace = [&](const TraceTick& tick) {
      const std::lock_guard lock(reporting);
      options.trace(tick);
    };
  if (options.cancelled)
    lane_options.cancelled = [&] {
      const std::lock_guard lock(reporting);
      return options.cancelled();
    };

  std::vector<std::vector<EvalResult>> results(n);
  std::vector<std::exception_ptr> failures(n);
  {
    std::vector<std::jthread> threads;
    threads.reserve(n);
    for (std::size_t k = 0; k < n; ++k)
      threads.emplace_back([&, k] {
        try {
          results[k] = evaluate(shares[k], *lanes[k], lane_options);
        } catch (...) {
          failures[k] = std::current_exception();
        }
      });
  }
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);

  std::vector<EvalResult> out;
  out.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) out.push_back(std::move(results[i % n][i / n]));
  return out;
}

}  // namespace hinton
