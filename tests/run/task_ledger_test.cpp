// The farm's task ledger without sockets or a clock: lease expiry, reissue, late, duplicate,
// stale and failed results, decided by the times the test passes in.
#include "evosun/run/task_ledger.hpp"

#include <catch2/catch.hpp>

#include <vector>

namespace {

using namespace std::chrono_literals;
using evosun::TaskLedger;
using Verdict = TaskLedger::Verdict;

const TaskLedger::Time t0{};

hinton::EvalResult ok(std::uint64_t task, double fitness) {
  hinton::EvalResult r;
  r.task_id = task;
  r.fitness = fitness;
  return r;
}

hinton::EvalResult failed(std::uint64_t task, hinton::EvalStatus status) {
  hinton::EvalResult r;
  r.task_id = task;
  r.status = status;
  r.error = "simulator gone";
  return r;
}

struct Recorded {
  std::vector<evosun::RunEvent> events;
  TaskLedger ledger;
  explicit Recorded(evosun::LedgerOptions o = {10s, 3})
      : ledger(o, [this](std::string kind, std::string text) {
          events.push_back({kind, text});
        }) {}
};

// Takes the next pending task and leases it to `worker` at `now`; returns its index.
std::size_t lease_next(TaskLedger& l, const std::string& worker, TaskLedger::Time now) {
  const auto i = l.take_pending();
  REQUIRE(i.has_value());
  l.lease(*i, worker, now);
  return *i;
}

}  // namespace

TEST_CASE("ledger: tasks are handed out in order, each once, and done when every result is in", "[run][ledger]") {
  Recorded r;
  const std::vector<std::uint64_t> ids{10, 11, 12};
  r.ledger.load(ids);
  CHECK(r.ledger.size() == 3);
  CHECK(r.ledger.next_attempt(0) == 1);
  CHECK(lease_next(r.ledger, "a", t0) == 0);
  CHECK(lease_next(r.ledger, "b", t0) == 1);
  CHECK(lease_next(r.ledger, "a", t0) == 2);
  CHECK_FALSE(r.ledger.take_pending());
  CHECK(r.ledger.leased_by("a") == 2);
  CHECK(r.ledger.leased_by("b") == 1);
  CHECK(r.ledger.submit("b", ok(11, 1.5)) == Verdict::Accepted);
  CHECK(r.ledger.submit("a", ok(12, 2.5)) == Verdict::Accepted);
  CHECK_FALSE(r.ledger.complete());
  CHECK_THROWS_AS(r.ledger.outcomes(), std::logic_error);
  CHECK(r.ledger.submit("a", ok(10, 0.5)) == Verdict::Accepted);
  REQUIRE(r.ledger.complete());
  CHECK(r.ledger.leased_by("a") == 0);
  const auto out = r.ledger.outcomes();
  REQUIRE(out.size() == 3);
  CHECK(out[0].result.fitness == 0.5);  // task order, not arrival order
  CHECK(out[0].worker == "a");
  CHECK(out[1].worker == "b");
  CHECK(r.ledger.counters().results == 3);
  CHECK(r.ledger.counters().reissued == 0);
  CHECK(r.events.empty());
}

TEST_CASE("ledger: an expired lease is reissued, and the late first result still wins", "[run][ledger]") {
  Recorded r;
  const std::vector<std::uint64_t> ids{7};
  r.ledger.load(ids);
  lease_next(r.ledger, "slow", t0);
  r.ledger.expire(t0 + 10s);  // the deadline itself: not yet expired
  CHECK_FALSE(r.ledger.take_pending());
  r.ledger.expire(t0 + 10s + 1ms);
  CHECK(r.ledger.counters().reissued == 1);
  CHECK(r.ledger.leased_by("slow") == 0);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == "task_reissued");
  CHECK(r.events[0].text == "task 7 (attempt 1) lease expired");
  const auto again = r.ledger.take_pending();
  REQUIRE(again == 0u);
  CHECK(r.ledger.next_attempt(0) == 2);
  CHECK(r.ledger.lease(0, "fast", t0 + 11s) == 2);
  // The slow worker answers after all: first valid result wins, the fast one is a duplicate. The
  // fast worker is still busy with the task until it answers: it counts against its capacity.
  CHECK(r.ledger.submit("slow", ok(7, 3.0)) == Verdict::Accepted);
  CHECK(r.ledger.leased_by("fast") == 1);
  CHECK(r.ledger.submit("fast", ok(7, 3.0)) == Verdict::Duplicate);
  CHECK(r.ledger.leased_by("fast") == 0);
  CHECK(r.ledger.counters().duplicates == 1);
  CHECK(r.ledger.outcomes()[0].worker == "slow");
  // Nothing is leased any more, so nothing expires.
  r.ledger.expire(t0 + 1h);
  CHECK(r.ledger.counters().reissued == 1);
}

TEST_CASE("ledger: a late result for a requeued task finishes it before its turn comes", "[run][ledger]") {
  Recorded r;
  const std::vector<std::uint64_t> ids{1, 2};
  r.ledger.load(ids);
  lease_next(r.ledger, "dead", t0);
  r.ledger.release_worker("dead", "silent for 3000 ms");
  CHECK(r.events.at(0).text == "task 1 (attempt 1) of worker dead (silent for 3000 ms)");
  CHECK(r.ledger.submit("dead", ok(1, 1.0)) == Verdict::Accepted);  // its result arrives after all
  // Task 1 was first in line again; done now, so the next one handed out is task 2.
  CHECK(r.ledger.take_pending() == 1u);
  CHECK_FALSE(r.ledger.take_pending());
}

TEST_CASE("ledger: a worker that dies or reconnects gives back every lease it holds", "[run][ledger]") {
  Recorded r;
  const std::vector<std::uint64_t> ids{1, 2, 3, 4};
  r.ledger.load(ids);
  lease_next(r.ledger, "a", t0);
  lease_next(r.ledger, "b", t0);
  lease_next(r.ledger, "a", t0);
  r.ledger.release_worker("a", "reconnected");
  CHECK(r.ledger.counters().reissued == 2);
  CHECK(r.ledger.leased_by("a") == 0);
  CHECK(r.ledger.leased_by("b") == 1);
  r.ledger.release_worker("nobody", "goodbye");  // nothing held: nothing happens
  CHECK(r.ledger.counters().reissued == 2);
  // Requeued tasks go first (each to the front of the line: the last requeued first), then the
  // ones never handed out.
  std::vector<std::size_t> order;
  while (const auto i = r.ledger.take_pending()) order.push_back(*i);
  CHECK(order == std::vector<std::size_t>{2, 0, 3});
}

TEST_CASE("ledger: a failed result is reissued only when its sender held the lease", "[run][ledger]") {
  Recorded r;
  const std::vector<std::uint64_t> ids{5};
  r.ledger.load(ids);
  lease_next(r.ledger, "a", t0);
  // From someone else: counted against the task, but a's lease stands.
  CHECK(r.ledger.submit("b", failed(5, hinton::EvalStatus::Aborted)) == Verdict::Refused);
  CHECK(r.ledger.leased_by("a") == 1);
  CHECK(r.ledger.submit("a", failed(5, hinton::EvalStatus::Aborted)) == Verdict::Refused);
  CHECK(r.ledger.leased_by("a") == 0);
  CHECK(r.events.back().text == "task 5 (attempt 1) after status aborted: simulator gone");
  CHECK_FALSE(r.ledger.complete());
}

TEST_CASE("ledger: a task that keeps failing stops the run after max_attempts errors", "[run][ledger][errors]") {
  Recorded r({10s, 3});
  const std::vector<std::uint64_t> ids{9};
  r.ledger.load(ids);
  for (int attempt = 1; attempt <= 2; ++attempt) {
    lease_next(r.ledger, "w", t0);
    CHECK(r.ledger.submit("w", failed(9, hinton::EvalStatus::Error)) == Verdict::Refused);
  }
  lease_next(r.ledger, "w", t0);
  CHECK_THROWS_AS(r.ledger.submit("w", failed(9, hinton::EvalStatus::Error)), evosun::TaskFailed);
  Recorded again({10s, 3});
  again.ledger.load(ids);
  for (int attempt = 1; attempt <= 2; ++attempt) {
    lease_next(again.ledger, "w", t0);
    again.ledger.submit("w", failed(9, hinton::EvalStatus::Error));
  }
  lease_next(again.ledger, "w", t0);
  CHECK_THROWS_WITH(again.ledger.submit("w", failed(9, hinton::EvalStatus::Error)),
                    "task 9 failed 3 times, last on worker w: simulator gone");
  // Aborted results (a worker stopping) never count as failures.
  Recorded aborted({10s, 1});
  aborted.ledger.load(ids);
  for (int attempt = 0; attempt < 5; ++attempt) {
    lease_next(aborted.ledger, "w", t0);
    CHECK(aborted.ledger.submit("w", failed(9, hinton::EvalStatus::Aborted)) == Verdict::Refused);
  }
}

TEST_CASE("ledger: stale results, bad results, put_back and a new generation", "[run][ledger]") {
  Recorded r;
  const std::vector<std::uint64_t> gen0{1, 2};
  r.ledger.load(gen0);
  CHECK(r.ledger.submit("w", ok(99, 1)) == Verdict::Stale);
  CHECK(r.ledger.counters().stale == 1);
  // A task that could not be sent is first in line again, its attempt unchanged.
  const auto i = r.ledger.take_pending();
  r.ledger.put_back(*i);
  CHECK(r.ledger.next_attempt(*i) == 1);
  CHECK(r.ledger.take_pending() == i);
  r.ledger.lease(*i, "w", t0);
  // An undecodable result from another worker does not touch w's lease; from w it does.
  r.ledger.reject(1, "other", "after a bad result");
  CHECK(r.ledger.leased_by("w") == 1);
  r.ledger.reject(1, "w", "after a bad result");
  CHECK(r.ledger.leased_by("w") == 0);
  CHECK(r.events.back().text == "task 1 (attempt 1) after a bad result");
  r.ledger.reject(12345, "w", "unknown task");  // ignored
  // Leasing a task that is not pending is the caller's bug.
  lease_next(r.ledger, "w", t0);
  CHECK_THROWS_AS(r.ledger.lease(0, "x", t0), std::logic_error);
  // clear_leases (a cancelled generation): nobody holds anything, nothing expires later.
  r.ledger.clear_leases();
  CHECK(r.ledger.leased_by("w") == 0);
  const auto reissued = r.ledger.counters().reissued;
  r.ledger.expire(t0 + 1h);
  CHECK(r.ledger.counters().reissued == reissued);
  // The next generation starts from scratch: results of the old one are stale.
  const std::vector<std::uint64_t> gen1{3};
  r.ledger.load(gen1);
  CHECK(r.ledger.submit("w", ok(1, 1)) == Verdict::Stale);
  CHECK(r.ledger.size() == 1);
  CHECK(r.ledger.done() == 0);
  const std::vector<std::uint64_t> twice{4, 4};
  CHECK_THROWS_AS(r.ledger.load(twice), std::invalid_argument);
}

TEST_CASE("ledger: a result on a worker's old connection is judged but frees none of its capacity", "[run][ledger]") {
  Recorded r;
  const std::vector<std::uint64_t> ids{1, 2};
  r.ledger.load(ids);
  lease_next(r.ledger, "w", t0);
  r.ledger.release_worker("w", "reconnected");  // its new connection takes the task again
  lease_next(r.ledger, "w", t0);
  CHECK(r.ledger.submit("w", ok(1, 1.0), /*current=*/false) == Verdict::Accepted);
  CHECK(r.ledger.leased_by("w") == 1);  // the new connection is still evaluating it
  CHECK(r.ledger.submit("w", ok(1, 1.0)) == Verdict::Duplicate);
  CHECK(r.ledger.leased_by("w") == 0);
}
