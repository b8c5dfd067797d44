#include "evosun/run/task_ledger.hpp"

namespace evosun {

TaskLedger::TaskLedger(LedgerOptions options, EventSink events) : options_(options), events_(std::move(events)) {}

void TaskLedger::event(std::string kind, std::string text) const {
  if (events_) events_(std::move(kind), std::move(text));
}

void TaskLedger::load(std::span<const std::uint64_t> task_ids) {
  entries_.assign(task_ids.size(), Entry{});
  by_task_.clear();
  pending_.clear();
  outstanding_.clear();
  done_ = 0;
  for (std::size_t i = 0; i < task_ids.size(); ++i) {
    entries_[i].task_id = task_ids[i];
    if (!by_task_.emplace(task_ids[i], i).second)
      throw std::invalid_argument("task " + std::to_string(task_ids[i]) + " appears twice in a generation");
    pending_.push_back(i);
  }
}

std::optional<std::size_t> TaskLedger::index_of(std::uint64_t task_id) const {
  const auto it = by_task_.find(task_id);
  if (it == by_task_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> TaskLedger::take_pending() {
  // A requeued task can be finished by a late result before its turn comes: skip it.
  while (!pending_.empty()) {
    const std::size_t i = pending_.front();
    pending_.pop_front();
    if (entries_[i].slot == Slot::Pending) return i;
  }
  return std::nullopt;
}

void TaskLedger::put_back(std::size_t index) { pending_.push_front(index); }

std::uint32_t TaskLedger::lease(std::size_t index, const std::string& worker, Time now) {
  Entry& e = entries_.at(index);
  if (e.slot != Slot::Pending) throw std::logic_error("lease of a task that is not pending");
  e.slot = Slot::Leased;
  e.holder = worker;
  e.deadline = now + options_.lease;
  outstanding_[worker].insert(index);
  return ++e.attempt;
}

void TaskLedger::forget(const std::string& worker, std::size_t index) {
  if (auto it = outstanding_.find(worker); it != outstanding_.end()) {
    it->second.erase(index);
    if (it->second.empty()) outstanding_.erase(it);
  }
}

void TaskLedger::requeue(std::size_t index, const std::string& why) {
  Entry& e = entries_[index];
  if (e.slot != Slot::Leased) return;
  forget(e.holder, index);
  e.slot = Slot::Pending;
  pending_.push_front(index);
  ++counters_.reissued;
  event("task_reissued", "task " + std::to_string(e.task_id) + " (attempt " + std::to_string(e.attempt) + ") " + why);
}

TaskLedger::Verdict TaskLedger::submit(const std::string& worker, hinton::EvalResult result, bool current) {
  const auto found = index_of(result.task_id);
  if (!found) {
    ++counters_.stale;
    return Verdict::Stale;
  }
  const std::size_t i = *found;
  Entry& e = entries_[i];
  if (current) forget(worker, i);  // whatever it says, the worker is done with this task
  if (e.slot == Slot::Done) {
    ++counters_.duplicates;
    return Verdict::Duplicate;
  }
  if (result.status == hinton::EvalStatus::Aborted || result.status == hinton::EvalStatus::Error) {
    if (result.status == hinton::EvalStatus::Error && ++e.failures >= options_.max_attempts)
      throw TaskFailed("task " + std::to_string(e.task_id) + " failed " + std::to_string(e.failures) +
                       " times, last on worker " + worker + ": " + result.error);
    if (e.slot == Slot::Leased && e.holder == worker)
      requeue(
          i, std::string("after status ") + std::string(hinton::eval_status_name(result.status)) + ": " + result.error);
    return Verdict::Refused;
  }
  e.slot = Slot::Done;
  e.outcome = TaskOutcome{std::move(result), worker};
  ++done_;
  ++counters_.results;
  return Verdict::Accepted;
}

void TaskLedger::reject(std::uint64_t task_id, const std::string& worker, const std::string& why, bool current) {
  const auto i = index_of(task_id);
  if (!i) return;
  if (current) forget(worker, *i);
  if (entries_[*i].slot == Slot::Leased && entries_[*i].holder == worker) requeue(*i, why);
}

void TaskLedger::release_worker(const std::string& worker, const std::string& why) {
  const auto it = outstanding_.find(worker);
  if (it == outstanding_.end()) return;
  const std::set<std::size_t> held = it->second;  // requeue() edits the map
  for (const std::size_t i : held)
    if (entries_[i].holder == worker) requeue(i, "of worker " + worker + " (" + why + ")");
  outstanding_.erase(worker);
}

void TaskLedger::expire(Time now) {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].slot == Slot::Leased && now > entries_[i].deadline) requeue(i, "lease expired");
}

void TaskLedger::clear_leases() {
  for (auto& e : entries_)
    if (e.slot == Slot::Leased) e.slot = Slot::Pending;
  outstanding_.clear();
}

std::size_t TaskLedger::leased_by(const std::string& worker) const {
  const auto it = outstanding_.find(worker);
  return it == outstanding_.end() ? 0 : it->second.size();
}

std::vector<TaskOutcome> TaskLedger::outcomes() const {
  if (!complete()) throw std::logic_error("outcomes of a generation with unfinished tasks");
  std::vector<TaskOutcome> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.outcome);
  return out;
}

}  // namespace evosun
