// The closed loop against FakeSim: timing contract, warm-up, trials, statuses, batching limits.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>

#include "hinton/eval/evaluate.hpp"
#include "tests/eval/fake_sim.hpp"

using namespace hinton;
using evaltest::constant_speed_net;
using evaltest::FakeSim;

namespace {

EvalTask task(std::uint64_t id, NetSpec net, std::uint32_t steps = 10) {
  EvalTask t;
  t.task_id = id;
  t.network = std::move(net);
  t.spec.steps = steps;
  return t;
}

// x.sense -> v.cmd with weight w, output bias b: v_k = tanh(b + w * sense_k).
NetSpec feedback_net(double w, double b) {
  NetSpec n;
  n.neurons.push_back({1, Role::Input, 0.0, "x.sense", ""});
  n.neurons.push_back({2, Role::Output, b, "v.cmd", ""});
  n.synapses.push_back({1, 2, w});
  return n;
}

}  // namespace

TEST_CASE("default fitness is eq. 3.1 signed: sum of x*|x| over the counted ticks", "[eval][loop]") {
  FakeSim sim;
  const double v = std::tanh(0.5);
  std::vector<EvalTask> tasks{task(1, constant_speed_net(0.5)), task(2, constant_speed_net(-0.5))};
  tasks[1].spec.warmup_steps = 3;
  const auto r = evaluate(tasks, sim);
  REQUIRE(r.size() == 2);
  CHECK(r[0].status == EvalStatus::Ok);
  CHECK(r[0].ticks == 10);
  // x_k = k*v for k = 1..10 (the first command acts during tick 0 -> 1).
  CHECK(r[0].fitness == Approx(v * v * 385.0).epsilon(1e-12));
  REQUIRE(r[0].terms.size() == 1);
  CHECK(r[0].terms[0].name == "signed_square_sum(x)");
  // Backwards: negative; warm-up excludes observations 1..3: sum k^2 for k = 4..10 = 371.
  CHECK(r[1].fitness == Approx(-v * v * 371.0).epsilon(1e-12));
  CHECK(sim.open() == 0);  // every episode closed
}

TEST_CASE("one-tick sensor->motor delay: commands from observation k act during tick k -> k+1", "[eval][loop]") {
  FakeSim sim;
  std::vector<double> xs;
  std::vector<double> cmds;
  EvaluateOptions opt;
  opt.trace = [&](const TraceTick& t) {
    xs.push_back(t.observation.observables[0]);
    cmds.push_back(t.motors[0]);
  };
  std::vector<EvalTask> tasks{task(1, feedback_net(-0.8, 0.3), 6)};
  evaluate(tasks, sim, opt);
  // Reference loop of the same contract.
  std::vector<double> ref_x{0.0};
  std::vector<double> ref_cmd{0.0};
  double x = 0.0;
  for (int k = 0; k < 6; ++k) {
    const double v = std::tanh(0.3 - 0.8 * x);
    x += v;
    ref_x.push_back(x);
    ref_cmd.push_back(v);
  }
  REQUIRE(xs.size() == 7);  // observations 0..6
  for (std::size_t k = 0; k < xs.size(); ++k) {
    CHECK(xs[k] == Approx(ref_x[k]).epsilon(1e-14));
    CHECK(cmds[k] == Approx(ref_cmd[k]).epsilon(1e-14));
  }
}

TEST_CASE("trials are combined by mean or sum - each trial has its own seed", "[eval][loop]") {
  FakeSim sim;
  auto t = task(1, feedback_net(0.5, 0.1), 8);
  t.spec.trial_seeds = {0, 2, 4};
  auto mean_task = t;
  auto sum_task = t;
  sum_task.task_id = 2;
  sum_task.spec.combine = Combine::Sum;
  std::vector<EvalTask> tasks{mean_task, sum_task};
  const auto r = evaluate(tasks, sim);
  REQUIRE(r[0].trial_fitness.size() == 3);
  CHECK(r[0].trial_fitness[0] != r[0].trial_fitness[1]);  // seeds matter
  const double s = r[0].trial_fitness[0] + r[0].trial_fitness[1] + r[0].trial_fitness[2];
  CHECK(r[0].fitness == Approx(s / 3));
  CHECK(r[1].fitness == Approx(s));
  CHECK(r[0].ticks == 24);
}

TEST_CASE("a fall ends the trial early and marks the result", "[eval][loop]") {
  FakeSim sim;
  sim.fall_x = 2.5;
  std::vector<EvalTask> tasks{task(1, constant_speed_net(3.0), 50)};
  const auto r = evaluate(tasks, sim);
  CHECK(r[0].status == EvalStatus::Fell);
  CHECK(r[0].ticks == 3);  // x = 0.995, 1.99, 2.985 > 2.5
  CHECK(r[0].fitness > 0);
}

TEST_CASE("a bad task fails alone with a reason - the others are evaluated", "[eval][loop]") {
  FakeSim sim;
  NetSpec unbound;
  unbound.neurons.push_back({1, Role::Output, 0.1, "nope.cmd", ""});
  NetSpec invalid = constant_speed_net(0.2);
  invalid.synapses.push_back({1, 99, 1.0});
  auto bad_spec = task(4, constant_speed_net(0.2));
  bad_spec.spec.steps = 0;
  auto bad_term = task(5, constant_speed_net(0.2));
  bad_term.spec.terms = {{TermKind::Sum, "speed", 1, "", 0}};
  std::vector<EvalTask> tasks{task(1, unbound), task(2, constant_speed_net(0.2)), task(3, invalid), bad_spec, bad_term};
  const auto r = evaluate(tasks, sim);
  CHECK(r[0].status == EvalStatus::Error);
  CHECK_THAT(r[0].error, Catch::Contains("nope.cmd"));
  CHECK(r[1].status == EvalStatus::Ok);
  CHECK(r[1].fitness > 0);
  CHECK(r[2].status == EvalStatus::Error);
  CHECK_THAT(r[2].error, Catch::Contains("99"));
  CHECK(r[3].status == EvalStatus::Error);
  CHECK_THAT(r[3].error, Catch::Contains("steps"));
  CHECK(r[4].status == EvalStatus::Error);
  CHECK_THAT(r[4].error, Catch::Contains("speed"));
}

TEST_CASE("results do not depend on how many episodes run at once", "[eval][loop]") {
  std::vector<EvalTask> tasks;
  for (int i = 0; i < 12; ++i) {
    auto t = task(static_cast<std::uint64_t>(i), feedback_net(-0.1 * i, 0.05 * i), 5 + static_cast<std::uint32_t>(i));
    t.spec.trial_seeds = {static_cast<std::uint64_t>(i), 7};
    tasks.push_back(t);
  }
  FakeSim all;
  const auto wide = evaluate(tasks, all);
  FakeSim narrow;
  EvaluateOptions opt;
  opt.max_concurrent_episodes = 3;
  const auto r = evaluate(tasks, narrow, opt);
  CHECK(narrow.max_in_flight <= 3);
  CHECK(all.max_in_flight == 24);  // every episode's tick in one batch
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    CHECK(r[i].fitness == wide[i].fitness);
    CHECK(r[i].ticks == wide[i].ticks);
  }
}

TEST_CASE("batches in flight give the results of lockstep, with any depth and concurrency limit", "[eval][loop]") {
  std::vector<EvalTask> tasks;
  for (int i = 0; i < 9; ++i) {
    auto t = task(static_cast<std::uint64_t>(i), feedback_net(-0.1 * i, 0.05 * i), 3 + static_cast<std::uint32_t>(i));
    t.spec.trial_seeds = {static_cast<std::uint64_t>(i), 7, 9};
    tasks.push_back(t);
  }
  tasks[4].spec.warmup_steps = 2;
  FakeSim lockstep;
  const auto want = evaluate(tasks, lockstep);
  CHECK(lockstep.max_tickets == 1);
  for (std::size_t depth : {2, 3, 4})
    for (std::size_t limit : {std::size_t{1}, std::size_t{2}, std::size_t{5}, std::size_t{256}}) {
      INFO(depth << " in flight, at most " << limit << " episodes at once");
      FakeSim sim;
      sim.overlapping = true;
      EvaluateOptions opt;
      opt.max_concurrent_episodes = limit;
      opt.in_flight = depth;
      const auto r = evaluate(tasks, sim, opt);
      CHECK(sim.max_tickets == std::min(depth, limit));
      CHECK(sim.max_in_flight <= (limit + depth - 1) / depth);  // each batch holds its share of the running episodes
      CHECK(sim.open() == 0);
      CHECK(sim.tickets == 0);
      REQUIRE(r.size() == want.size());
      for (std::size_t i = 0; i < r.size(); ++i) {
        CHECK(r[i].fitness == want[i].fitness);
        CHECK(r[i].trial_fitness == want[i].trial_fitness);
        CHECK(r[i].ticks == want[i].ticks);
        CHECK(r[i].status == want[i].status);
      }
    }
  // A trace keeps lockstep, so its rows come tick by tick.
  FakeSim traced;
  traced.overlapping = true;
  EvaluateOptions opt;
  opt.trace = [](const TraceTick&) {};
  evaluate(tasks, traced, opt);
  CHECK(traced.max_tickets == 1);
}

TEST_CASE("cancellation with batches in flight waits for all of them, then aborts and closes", "[eval][loop]") {
  FakeSim sim;
  sim.overlapping = true;
  int polls = 0;
  EvaluateOptions opt;
  opt.cancelled = [&] { return ++polls > 6; };
  std::vector<EvalTask> tasks{task(1, constant_speed_net(0.1), 100), task(2, constant_speed_net(0.1), 100),
                              task(3, constant_speed_net(0.1), 100)};
  const auto r = evaluate(tasks, sim, opt);
  for (const auto& x : r) CHECK(x.status == EvalStatus::Aborted);
  CHECK(sim.max_tickets == 3);  // three episodes: one batch each
  CHECK(sim.tickets == 0);
  CHECK(sim.open() == 0);
}

TEST_CASE("cancellation aborts every unfinished task and closes its episodes", "[eval][loop]") {
  FakeSim sim;
  int polls = 0;
  EvaluateOptions opt;
  opt.cancelled = [&] { return ++polls > 4; };
  std::vector<EvalTask> tasks{task(1, constant_speed_net(0.1), 100), task(2, constant_speed_net(0.1), 100)};
  const auto r = evaluate(tasks, sim, opt);
  CHECK(r[0].status == EvalStatus::Aborted);
  CHECK(r[1].status == EvalStatus::Aborted);
  CHECK(sim.open() == 0);
}

TEST_CASE("several network updates per tick let a hidden chain act within the first tick", "[eval][loop]") {
  NetSpec chain;
  chain.neurons.push_back({1, Role::Hidden, 1.0, "", ""});
  chain.neurons.push_back({2, Role::Output, 0.0, "v.cmd", ""});
  chain.synapses.push_back({1, 2, 1.0});
  FakeSim sim;
  std::vector<EvalTask> one{task(1, chain, 1)};
  one[0].spec.terms = {{TermKind::Final, "x", 1, "", 0}};
  auto two = one;
  two[0].spec.net_updates_per_tick = 2;
  CHECK(evaluate(one, sim)[0].fitness == 0.0);
  CHECK(evaluate(two, sim)[0].fitness == Approx(std::tanh(std::tanh(1.0))).epsilon(1e-14));
}

TEST_CASE("the wall time is measured only with a clock", "[eval][loop]") {
  FakeSim sim;
  double now = 10.0;
  EvaluateOptions opt;
  opt.clock = [&] { return now += 0.25; };
  std::vector<EvalTask> tasks{task(1, constant_speed_net(0.1), 3)};
  CHECK(evaluate(tasks, sim, opt)[0].wall_time_s == 0.25);
  CHECK(evaluate(tasks, sim)[0].wall_time_s == 0.0);
}

TEST_CASE("a fitness term reads a named neuron of the controller, as computed for the tick's commands",
          "[eval][loop][fitness]") {
  // @osc: h_k = tanh(0.5 - 2 h_{k-1}), a period-2 flip-flop, computed once per tick.
  NetSpec net = constant_speed_net(0.5);
  net.neurons.push_back({7, Role::Hidden, 0.5, "@osc", ""});
  net.synapses.push_back({7, 7, -2.0});
  std::vector<EvalTask> tasks{task(1, net, 10)};
  tasks[0].spec.terms = {{TermKind::Sum, "@osc", 1.0, "", 0.0}, {TermKind::DirectionChanges, "@o*", -1.0, "", 0.0}};
  FakeSim sim;
  const auto r = evaluate(tasks, sim);
  REQUIRE(r[0].status == EvalStatus::Ok);
  // Observation k (1..10) is scored with the outputs after k network steps, which made its commands.
  double h = 0.0, sum = 0.0, prev = 0.0;
  int changes = 0, prev_sign = 0;
  for (int k = 1; k <= 10; ++k) {
    h = std::tanh(0.5 - 2.0 * h);
    sum += h;
    if (k > 1) {
      const int sign = h > prev ? 1 : -1;
      if (prev_sign != 0 && sign != prev_sign) ++changes;
      prev_sign = sign;
    }
    prev = h;
  }
  REQUIRE(r[0].terms.size() == 2);
  CHECK(r[0].terms[0].value == Approx(sum).epsilon(1e-12));
  CHECK(changes == 8);
  CHECK(r[0].terms[1].value == -8.0);
  // A pattern that matches nothing names the controller too.
  tasks[0].spec.terms = {{TermKind::Sum, "@nothing", 1.0, "", 0.0}};
  const auto bad = evaluate(tasks, sim);
  CHECK(bad[0].status == EvalStatus::Error);
  CHECK_THAT(bad[0].error, Catch::Contains("@nothing") && Catch::Contains("no neuron of the controller"));
}

// Continuous batching: the farm worker feeds tasks leased while others run.
namespace {

// Options with `depth` batches in flight (on a FakeSim that claims a wire) whose feed is `feed`,
// called with the number of the call.
EvaluateOptions fed(std::size_t depth, std::function<void(int, TaskFeed&)> feed) {
  EvaluateOptions opt;
  opt.in_flight = depth;
  opt.feed = [feed = std::move(feed), calls = 0](TaskFeed& f) mutable { feed(++calls, f); };
  return opt;
}

}  // namespace

TEST_CASE("tasks fed to a running evaluation join its episodes and give the results they give alone", "[eval][feed]") {
  std::vector<EvalTask> first{task(1, feedback_net(-0.2, 0.1), 60), task(2, feedback_net(0.1, 0.05), 60)};
  std::vector<EvalTask> later{task(3, feedback_net(-0.1, 0.2), 8), task(4, constant_speed_net(0.3), 12)};
  later[0].spec.trial_seeds = {3, 4};
  later[1].network.neurons.push_back({9, Role::Output, 0.0, "no.such.cmd", ""});  // fails alone
  FakeSim alone;
  auto all = first;
  all.insert(all.end(), later.begin(), later.end());
  const auto want = evaluate(all, alone);
  REQUIRE(want[3].status == EvalStatus::Error);
  for (std::size_t depth : {1, 4}) {
    INFO(depth << " batch(es) in flight");
    FakeSim sim;
    sim.overlapping = true;
    auto opt = fed(depth, [&](int call, TaskFeed& f) {
      if (call == 5) f.tasks = later;  // the first tasks are running by now
    });
    std::vector<EvalResult> reported;
    std::vector<double> reported_at;  // the clock when each was reported
    double now = 0.0;
    opt.clock = [&] { return now += 1.0; };  // a tick of the clock per reading
    opt.on_result = [&](const EvalResult& r) {
      reported.push_back(r);
      reported_at.push_back(now);
    };
    const auto r = evaluate(first, sim, opt);
    REQUIRE(r.size() == 4);
    for (std::size_t i = 0; i < r.size(); ++i) {
      CHECK(r[i].task_id == want[i].task_id);
      CHECK(r[i].fitness == want[i].fitness);
      CHECK(r[i].trial_fitness == want[i].trial_fitness);
      CHECK(r[i].ticks == want[i].ticks);
      CHECK(r[i].status == want[i].status);
    }
    // Each task reported once, as soon as it was done: the short fed ones before the long first
    // ones, which they did not wait for.
    REQUIRE(reported.size() == 4);
    CHECK(reported[0].task_id == 4);  // could not be prepared: at once
    CHECK(reported[1].task_id == 3);
    for (std::size_t i = 0; i < reported.size(); ++i) {
      CHECK(reported[i].fitness == want[reported[i].task_id - 1].fitness);
      // From joining the evaluation to its last trial, not since the clock's zero.
      CHECK(reported[i].wall_time_s > 0.0);
      CHECK(reported[i].wall_time_s < reported_at[i]);
    }
    if (depth == 1) CHECK(sim.max_in_flight >= 3);  // a fed episode stepped in one batch with the first ones
    CHECK(sim.open() == 0);
  }
}

TEST_CASE("a task cancelled through the feed stops at once, reports nothing and spares the others", "[eval][feed]") {
  for (std::size_t depth : {1, 3}) {
    INFO(depth << " batch(es) in flight");
    FakeSim sim;
    sim.overlapping = true;
    auto opt = fed(depth, [&](int call, TaskFeed& f) {
      if (call == 4) f.cancelled = {2, 99};  // task 2 runs; 99 is not held and is ignored
      if (call == 5) f.tasks = {task(3, constant_speed_net(0.1), 500)};
      if (call == 6) f.cancelled = {3};  // queued or just started
    });
    std::vector<std::uint64_t> reported;
    opt.on_result = [&](const EvalResult& r) { reported.push_back(r.task_id); };
    std::vector<EvalTask> tasks{task(1, constant_speed_net(0.1), 50), task(2, constant_speed_net(0.1), 500)};
    const auto r = evaluate(tasks, sim, opt);
    REQUIRE(r.size() == 3);
    CHECK(r[0].status == EvalStatus::Ok);
    CHECK(r[1].status == EvalStatus::Aborted);
    CHECK(r[2].status == EvalStatus::Aborted);
    CHECK(r[1].ticks < 50);  // stopped at its next tick, not run to its end
    CHECK(reported == std::vector<std::uint64_t>{1});
    CHECK(sim.open() == 0);
  }
}
