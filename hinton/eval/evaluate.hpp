#pragma once
// The closed loop of hinton: every 8 ms tick, sensors -> input neurons, network update(s), output
// neurons -> motors, for many (task, trial) episodes at once so that each tick of all of them
// travels in one simulator batch.
//
// Timing (the one-tick sensor->motor delay): the observation of tick k feeds the network; the motor
// commands it computes act during the tick k -> k+1; their effect first shows in observation k+1.
// Fitness terms see observations 1..steps; the first `warmup_steps` of them are not counted.
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"
#include "hinton/eval/fitness.hpp"
#include "hinton/eval/sim_port.hpp"

namespace hinton {

enum class Combine : std::uint8_t { Mean, Sum };

struct EvalSpec {
  std::uint32_t steps = 1250;                 // ticks per trial (10 s at 125 Hz)
  std::uint32_t warmup_steps = 0;             // first ticks not counted
  std::vector<std::uint64_t> trial_seeds{0};  // one trial per seed
  Combine combine = Combine::Mean;
  std::vector<FitnessTerm> terms;  // empty = eq. 3.1 on "x"
  SimSettings sim;
  std::uint32_t net_updates_per_tick = 1;
  bool operator==(const EvalSpec&) const = default;
};

// The thesis's eq. 3.1, signed: sum_t x*|x|.
std::vector<FitnessTerm> default_terms();

// Empty if the spec is usable, else every problem, naming the field.
std::vector<std::string> validation_errors(const EvalSpec& spec);

struct EvalTask {
  std::uint64_t task_id = 0;
  NetSpec network;
  EvalSpec spec;
};

enum class EvalStatus : std::uint8_t { Ok, Fell, Aborted, Error };
std::string_view eval_status_name(EvalStatus status);  // "ok", "fell", "aborted", "error"

struct TermResult {
  std::string name;
  double value = 0.0;  // weighted, combined over trials like the fitness
  bool operator==(const TermResult&) const = default;
};

struct EvalResult {
  std::uint64_t task_id = 0;
  double fitness = 0.0;
  std::vector<TermResult> terms;
  EvalStatus status = EvalStatus::Ok;
  std::uint64_t ticks = 0;   // ticks simulated over all trials
  double wall_time_s = 0.0;  // only if EvaluateOptions::clock is given
  std::string error;         // status Error: why
  std::vector<double> trial_fitness;
};

// One traced tick (hinton eval --trace): the observation, the commands that led to it and the
// network's outputs after computing the next commands.
struct TraceTick {
  std::uint64_t task_id;
  std::size_t trial;
  const SimObservation& observation;
  std::span<const double> motors;  // commands that produced this observation
  std::span<const std::uint32_t> neuron_ids;
  std::span<const double> neuron_outputs;  // same order as neuron_ids
};

// Batches hinton keeps in flight on a port that overlaps (a wire to hide): while the simulator
// steps one, the others' replies travel and their networks compute. Four hide the ZeroMQ hand-offs
// of single-episode messages where two cannot, and cost nothing with large ones
// (docs/performance.md, bench_sim_transport).
inline constexpr std::size_t kDefaultInFlight = 4;

// Episodes in flight on a port at once, unless told otherwise.
inline constexpr std::size_t kDefaultMaxConcurrentEpisodes = 256;

// What reached a running evaluation since it last asked (continuous batching, EvaluateOptions::feed).
struct TaskFeed {
  std::vector<EvalTask> tasks;           // join the evaluation
  std::vector<std::uint64_t> cancelled;  // task ids: stop them, report nothing for them
};

struct EvaluateOptions {
  std::size_t max_concurrent_episodes = kDefaultMaxConcurrentEpisodes;  // episodes in flight on the port
  std::size_t in_flight = kDefaultInFlight;     // batches in flight on a port that overlaps; 1 = lockstep
  std::function<double()> clock;                // seconds; for wall_time_s (cores read no clock)
  std::function<void(const TraceTick&)> trace;  // called for every tick of every episode
  std::function<bool()> cancelled;              // polled every tick; true = stop, status Aborted
  // Continuous batching (hinton's farm worker): asked, with an empty feed, wherever new episodes
  // may start; the tasks it adds join the episodes already running instead of waiting for them to
  // end, so a worker never idles while tasks are queued. The evaluation ends when nothing runs and
  // the feed brings nothing.
  std::function<void(TaskFeed&)> feed;
  // Called once for each task as soon as its last trial has ended (or it could not be prepared),
  // not for a task cancelled through the feed nor for one the evaluation aborted.
  std::function<void(const EvalResult&)> on_result;
};

// Evaluates every task, and every task the feed adds; results in the order the tasks came (a task
// cancelled through the feed is Aborted). Never throws for a bad task (its result has status
// Error); rethrows transport failures of the port.
std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks, SimPort& port, const EvaluateOptions& options = {});

// The same on several ports at once, each a lane with a thread of its own: the tasks are dealt in
// turn and each lane evaluates its share as `evaluate` does, so every result is the one
// `evaluate` gives, in the order the tasks came. For ports in this process that step on the
// caller's thread (LocalSimPort with one thread each): faster than one port with a thread pool,
// which meets its threads every tick and computes all networks on one. on_result, trace and
// cancelled are called under one lock (a task's trace rows still come tick by tick, the tasks'
// interleaved); a feed needs a single lane (std::invalid_argument).
std::vector<EvalResult> evaluate_in_lanes(std::span<const EvalTask> tasks, std::span<SimPort* const> lanes,
                                          const EvaluateOptions& options = {});

}  // namespace hinton
