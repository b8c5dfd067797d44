#pragma once
// TaskLedger: the farm's account of one generation's tasks, without sockets or a clock (the
// caller passes `now`), so lease expiry, reissue and late or duplicate results are tested
// deterministically. FarmEvaluator is the socket adapter around it.
//
//   pending --lease--> leased --result--> done
//      ^                 |
//      +--- reissue -----+  (lease expired, worker dead or reconnected, ERROR/ABORTED/bad result)
//
// The first valid result of a task wins; later ones are counted as duplicates, results for
// tasks not of this generation as stale. Which worker evaluated a task never changes its result,
// so a run is the same with 1 or N workers and whatever order results arrive in.
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "evosun/run/run_evaluator.hpp"

namespace evosun {

struct LedgerOptions {
  std::chrono::milliseconds lease{600000};  // a leased task is reissued after this
  unsigned max_attempts = 5;                // a task failing (status ERROR) this often stops the run
};

struct LedgerCounters {
  std::uint64_t results = 0, duplicates = 0, stale = 0, reissued = 0;
};

// Thrown when a task failed max_attempts times: the run cannot go on without it.
struct TaskFailed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class TaskLedger {
 public:
  using Time = std::chrono::steady_clock::time_point;
  using EventSink = std::function<void(std::string kind, std::string text)>;

  explicit TaskLedger(LedgerOptions options = {}, EventSink events = {});

  // A generation: every task pending, handed out in this order. Forgets the previous one.
  void load(std::span<const std::uint64_t> task_ids);
  std::size_t size() const { return entries_.size(); }
  std::size_t done() const { return done_; }
  bool complete() const { return done_ == entries_.size(); }
  std::uint64_t task_id(std::size_t index) const { return entries_.at(index).task_id; }
  std::optional<std::size_t> index_of(std::uint64_t task_id) const;

  // The next pending task (nullopt: none). It stays pending until lease() or put_back().
  std::optional<std::size_t> take_pending();
  // A taken task that could not be sent: first in line again.
  void put_back(std::size_t index);
  // The attempt number the next lease of `index` will carry (1 for the first).
  std::uint32_t next_attempt(std::size_t index) const { return entries_.at(index).attempt + 1; }
  // Leases a taken task to `worker` until now + lease; returns the attempt number.
  std::uint32_t lease(std::size_t index, const std::string& worker, Time now);

  // A result from `worker`. Accepted (first valid result), Duplicate (task already done), Stale
  // (not a task of this generation) or Refused (ERROR/ABORTED: reissued if `worker` held the
  // lease). Throws TaskFailed when a task has failed max_attempts times. A result that arrives on
  // an old connection of the worker (`current` false: it was declared dead and its connection
  // survived, or it reconnected) is judged the same, but frees nothing of the worker's capacity:
  // the worker on its new connection may be evaluating the task again.
  enum class Verdict { Accepted, Duplicate, Stale, Refused };
  Verdict submit(const std::string& worker, hinton::EvalResult result, bool current = true);
  // A result from `worker` for `task_id` that could not be decoded: reissued if it held the lease.
  void reject(std::uint64_t task_id, const std::string& worker, const std::string& why, bool current = true);

  // Every lease `worker` holds goes back to pending (it died, left or reconnected), and it has
  // nothing outstanding any more.
  void release_worker(const std::string& worker, const std::string& why);
  // Leases past their deadline go back to pending.
  void expire(Time now);
  // Forgets every lease (the generation ended or was cancelled); results stay.
  void clear_leases();

  // Tasks handed to `worker` and not answered by it yet (its share of its capacity).
  std::size_t leased_by(const std::string& worker) const;
  const LedgerCounters& counters() const { return counters_; }
  // The outcome of every task, in task order; only meaningful once complete().
  std::vector<TaskOutcome> outcomes() const;

 private:
  enum class Slot : std::uint8_t { Pending, Leased, Done };
  struct Entry {
    std::uint64_t task_id = 0;
    Slot slot = Slot::Pending;
    std::uint32_t attempt = 0;   // leases issued so far
    std::uint32_t failures = 0;  // ERROR results
    std::string holder;          // lease holder
    Time deadline{};
    TaskOutcome outcome;
  };

  void requeue(std::size_t index, const std::string& why);
  void forget(const std::string& worker, std::size_t index);  // from its outstanding tasks
  void event(std::string kind, std::string text) const;

  LedgerOptions options_;
  EventSink events_;
  std::vector<Entry> entries_;
  std::unordered_map<std::uint64_t, std::size_t> by_task_;
  std::deque<std::size_t> pending_;
  // Worker -> the tasks handed to it that it has not answered yet and that were not taken back:
  // what counts against its capacity. A task another worker finished first stays here until this
  // worker answers it too (it is still evaluating it).
  std::map<std::string, std::set<std::size_t>> outstanding_;
  std::size_t done_ = 0;
  LedgerCounters counters_;
};

}  // namespace evosun
