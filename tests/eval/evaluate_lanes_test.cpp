// hinton::evaluate_in_lanes: several closed loops on ports of their own, one thread each, give
// what one loop gives, in the tasks' order.
#include <catch2/catch.hpp>

#include <atomic>
#include <map>
#include <set>

#include "hinton/eval/evaluate.hpp"
#include "tests/eval/fake_sim.hpp"

using namespace hinton;
using evaltest::constant_speed_net;
using evaltest::FakeSim;

namespace {

// x.sense -> v.cmd with weight w, output bias b; trials and lengths differ from task to task.
std::vector<EvalTask> mixed_tasks(int n) {
  std::vector<EvalTask> tasks;
  for (int i = 0; i < n; ++i) {
    EvalTask t;
    t.task_id = 100 + static_cast<std::uint64_t>(i);
    t.network.neurons.push_back({1, Role::Input, 0.0, "x.sense", ""});
    t.network.neurons.push_back({2, Role::Output, 0.05 * i, "v.cmd", ""});
    t.network.synapses.push_back({1, 2, -0.1 * i});
    t.spec.steps = 4 + static_cast<std::uint32_t>(i % 5);
    t.spec.trial_seeds = {static_cast<std::uint64_t>(i), 7};
    tasks.push_back(t);
  }
  return tasks;
}

std::vector<SimPort*> ports_of(std::vector<FakeSim>& sims) {
  std::vector<SimPort*> out;
  for (auto& s : sims) out.push_back(&s);
  return out;
}

}  // namespace

TEST_CASE("lanes give every task the result one loop gives, in the tasks' order", "[eval][lanes]") {
  const auto tasks = mixed_tasks(11);
  FakeSim one;
  const auto reference = evaluate(tasks, one);
  for (std::size_t n : {1u, 2u, 3u, 16u}) {
    INFO(n << " lane(s)");
    std::vector<FakeSim> sims(n);
    const auto r = evaluate_in_lanes(tasks, ports_of(sims));
    REQUIRE(r.size() == tasks.size());
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      CHECK(r[i].task_id == tasks[i].task_id);
      CHECK(r[i].status == reference[i].status);
      CHECK(r[i].fitness == reference[i].fitness);
      CHECK(r[i].ticks == reference[i].ticks);
      CHECK(r[i].trial_fitness == reference[i].trial_fitness);
    }
    // Each lane ran a share: dealt in turn, at most one task apart, every episode closed.
    std::size_t busy = 0;
    for (const auto& s : sims) {
      CHECK(s.open() == 0);
      busy += s.max_in_flight > 0;
    }
    CHECK(busy == std::min(n, tasks.size()));
  }
}

TEST_CASE("lanes report each result once and trace each task's ticks in order", "[eval][lanes]") {
  const auto tasks = mixed_tasks(7);
  std::vector<FakeSim> sims(3);
  EvaluateOptions opt;
  std::multiset<std::uint64_t> reported;
  std::map<std::uint64_t, std::vector<std::uint64_t>> steps;  // per task and trial 0: the ticks seen
  opt.on_result = [&](const EvalResult& r) { reported.insert(r.task_id); };
  opt.trace = [&](const TraceTick& t) {
    if (t.trial == 0) steps[t.task_id].push_back(t.observation.step);
  };
  const auto r = evaluate_in_lanes(tasks, ports_of(sims), opt);
  REQUIRE(reported.size() == tasks.size());
  for (const auto& t : tasks) {
    CHECK(reported.count(t.task_id) == 1);
    const auto& s = steps[t.task_id];
    REQUIRE(s.size() == t.spec.steps + 1);  // the reset's observation, then every tick
    for (std::size_t k = 0; k < s.size(); ++k) CHECK(s[k] == k);
  }
}

TEST_CASE("a cancelled evaluation in lanes aborts every lane's unfinished tasks", "[eval][lanes]") {
  std::vector<EvalTask> tasks;
  for (std::uint64_t i = 1; i <= 4; ++i) {
    EvalTask t;
    t.task_id = i;
    t.network = constant_speed_net(0.1);
    t.spec.steps = 100;
    tasks.push_back(t);
  }
  std::vector<FakeSim> sims(2);
  std::atomic<int> polls{0};
  EvaluateOptions opt;
  opt.cancelled = [&] { return ++polls > 10; };
  const auto r = evaluate_in_lanes(tasks, ports_of(sims), opt);
  for (const auto& x : r) CHECK(x.status == EvalStatus::Aborted);
  for (const auto& s : sims) CHECK(s.open() == 0);
}

TEST_CASE("lanes refuse what they cannot honour, naming it", "[eval][lanes]") {
  const auto tasks = mixed_tasks(3);
  std::vector<FakeSim> sims(2);
  CHECK_THROWS_WITH(evaluate_in_lanes(tasks, std::vector<SimPort*>{}), Catch::Contains("no lane"));
  CHECK_THROWS_WITH(evaluate_in_lanes(tasks, std::vector<SimPort*>{&sims[0], nullptr}),
                    Catch::Contains("without a port"));
  EvaluateOptions fed;
  fed.feed = [](TaskFeed&) {};
  CHECK_THROWS_WITH(evaluate_in_lanes(tasks, ports_of(sims), fed), Catch::Contains("feed"));
}
