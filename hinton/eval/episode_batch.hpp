#pragma once
// The stages of hinton::evaluate (evaluate.cpp drives them), one function each:
//   prepare_tasks   compile, bind channels and terms; queue every (task, trial) episode
//   take_feed       tasks that arrived meanwhile join (prepared and queued), cancelled ones stop
//   start_episodes  reset new episodes up to the concurrency limit, first motor commands
//   retire_ended    episodes that ended at reset leave before stepping
//   step_episodes   one tick of every running episode in one simulator batch, fitness, next motors
//                   (begin_tick + end_tick over a group of episodes)
//   run_overlapped  the whole evaluation with several groups in flight, on a port that overlaps
//   abort_running   a cancelled evaluation closes what still runs
//   combine_trials  trial fitness and terms -> one EvalResult per task (combine_task: one task,
//                   reported through on_result as soon as its last trial ends)
// Internal to hinton_eval: the header is not part of its interface.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hinton/core/binding.hpp"
#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"
#include "hinton/eval/evaluate.hpp"

namespace hinton::detail {

// A task made ready to run: compiled, bound to the simulator's channels, terms resolved.
struct PreparedTask {
  std::optional<CompiledNet> net;  // empty: the task could not be prepared (TaskAccount::error)
  ChannelBinding binding;
  std::vector<BoundTerm> terms;
  std::vector<std::uint32_t> ids_by_id;  // neuron ids ascending (trace order)
};

// What a task's finished trials add up to.
struct TaskAccount {
  std::vector<double> trial_fitness;
  std::vector<std::vector<double>> trial_terms;
  std::uint64_t ticks = 0;
  bool fell = false;
  bool aborted = false;
  bool cancelled = false;       // through the feed: its episodes stop, nothing is reported
  bool reported = false;        // on_result has had it
  std::size_t trials_left = 0;  // trials not ended yet
  double joined_s = 0.0;        // options.clock when the task joined
  std::string error;
};

// One (task, trial) episode in flight.
struct RunningEpisode {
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

// Everything one evaluate() call works on. Deques: tasks join while episodes hold references into
// them (a NetState keeps its CompiledNet).
struct EpisodeBatch {
  std::deque<EvalTask> tasks;
  SimPort& port;
  const EvaluateOptions& options;
  const SimLayout& layout;
  std::deque<PreparedTask> prepared;
  std::deque<TaskAccount> accounts;
  TaskFeed feed;                                            // reused from call to call
  std::deque<std::pair<std::size_t, std::size_t>> pending;  // (task, trial) not started, in order
  std::vector<std::unique_ptr<RunningEpisode>> active;
  std::size_t elsewhere = 0;  // running episodes held outside `active` (run_overlapped's groups)
  // Scratch buffers reused from tick to tick.
  std::vector<SimReset> resets;
  std::vector<SimStep> steps;
  std::vector<SimObservation> out;
  std::vector<std::uint64_t> to_close;
  std::vector<std::unique_ptr<RunningEpisode>> kept;

  EpisodeBatch(std::span<const EvalTask> tasks, SimPort& port, const EvaluateOptions& options);
};

void prepare_tasks(EpisodeBatch& batch);
// Asks options.feed (if any); false when it brought nothing.
bool take_feed(EpisodeBatch& batch);
// Starts pending episodes while the concurrency limit allows, at most `most` of them.
void start_episodes(EpisodeBatch& batch, std::size_t most = SIZE_MAX);
void retire_ended(EpisodeBatch& batch);
using Group = std::vector<std::unique_ptr<RunningEpisode>>;
std::uint64_t begin_tick(EpisodeBatch& batch, const Group& group);
void end_tick(EpisodeBatch& batch, Group& group, std::uint64_t ticket);
void step_episodes(EpisodeBatch& batch);
// Runs every pending and running episode to its end; true when cancelled (the episodes still
// running are back in `active` for abort_running).
bool run_overlapped(EpisodeBatch& batch, std::size_t groups);
void abort_running(EpisodeBatch& batch);
EvalResult combine_task(const EpisodeBatch& batch, std::size_t task, double wall_time_s);
std::vector<EvalResult> combine_trials(const EpisodeBatch& batch, double wall_time_s);
// A task's last trial has ended (or it has none to run): on_result hears of it.
void report_if_done(EpisodeBatch& batch, std::size_t task);

}  // namespace hinton::detail
