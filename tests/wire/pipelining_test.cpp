// Several requests in flight on one connection: the client matches replies by id whichever comes
// first, the simulator answers each group of requests as soon as it is stepped, and hinton's two
// batches in flight give the results of lockstep and of the in-process simulator, bit for bit.
#include <catch2/catch.hpp>

#include "hinton/eval/evaluate.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "hinton/sim/remote_sim_port.hpp"
#include "tests/wire/sim_fixture.hpp"
#include "yars/wire/sim_client.hpp"
#include "yars/wire/sim_service.hpp"

using namespace simtest;
using yars::wire::SimClient;
using yars::wire::SimClientError;

TEST_CASE("a client keeps requests in flight, replies matched by id in any order", "[wire][pipeline]") {
  ServerThread server;
  SimClient client(server.endpoint());
  const auto n = static_cast<std::size_t>(client.welcome().robot().motors_size());
  pb::Request a, b;
  add_reset(a, 1, 11);
  add_reset(b, 2, 22);
  const auto ia = client.send(a), ib = client.send(b);
  CHECK(client.in_flight() == 2);
  const auto rb = client.receive(ib);  // the later one first: the earlier reply waits for its receive
  const auto ra = client.receive(ia);
  CHECK(client.in_flight() == 0);
  CHECK(ra.results(0).observation().episode_id() == 1);
  CHECK(rb.results(0).observation().episode_id() == 2);
  CHECK_THROWS_WITH(client.receive(ia), Catch::Matchers::Contains("is not in flight"));

  // Two episodes a tick apart, two requests in flight, against one client in lockstep.
  SimClient lockstep(server.endpoint());
  pb::Request resets;
  add_reset(resets, 1, 11);
  add_reset(resets, 2, 22);
  lockstep.call(resets);
  std::uint64_t sent[2];
  auto step = [&](std::uint64_t e, std::uint64_t k) {
    pb::Request r;
    add_step(r, e, k, pattern(n, k, static_cast<double>(e)));
    return client.send(r);
  };
  sent[0] = step(1, 0);
  sent[1] = step(2, 0);
  for (std::uint64_t k = 0; k < 30; ++k)
    for (std::uint64_t e = 1; e <= 2; ++e) {
      const auto got = client.receive(sent[e - 1]);
      pb::Request r;
      add_step(r, e, k, pattern(n, k, static_cast<double>(e)));
      const auto want = lockstep.call(r);
      REQUIRE(got.results(0).observation().step() == k + 1);
      const auto& g = got.results(0).observation().observables();
      const auto& w = want.results(0).observation().observables();
      CHECK(std::vector<double>(g.begin(), g.end()) == std::vector<double>(w.begin(), w.end()));
      if (k + 1 < 30) sent[e - 1] = step(e, k + 1);
    }
}

TEST_CASE("the simulator answers each request once it is stepped, not after the whole batch", "[wire][pipeline]") {
  yars::wire::SimService service(aibo(), 1);
  const auto n = static_cast<std::size_t>(yars::describe(*aibo()).motors.size());
  auto incoming = [](const pb::Request& r) { return yars::wire::SimService::Incoming{"c", r.SerializeAsString(), ""}; };
  pb::Request hello = hello_request(), resets;
  add_reset(resets, 1, 1);
  add_reset(resets, 2, 2);
  service.handle({incoming(hello), incoming(resets)});
  pb::Request s1, s2;
  add_step(s1, 1, 0, pattern(n, 0));
  add_step(s2, 2, 0, pattern(n, 0));
  std::vector<std::pair<std::size_t, std::uint64_t>> answers;  // (request, steps done when answered)
  service.handle_each({incoming(s1), {"c", "not a request", ""}, incoming(s2)},
                      [&](std::size_t i, const std::string&) { answers.emplace_back(i, service.stats().steps); });
  REQUIRE(answers.size() == 3);
  // One thread: request 0 is answered when only its own step is done, the malformed one at once.
  CHECK(answers[0] == std::pair<std::size_t, std::uint64_t>{0, 1});
  CHECK(answers[1].first == 1);
  CHECK(answers[2] == std::pair<std::size_t, std::uint64_t>{2, 2});
}

namespace {

std::vector<hinton::EvalTask> walking_tasks() {
  const auto net = hinton::load_net_file(std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json");
  std::vector<hinton::EvalTask> tasks;
  for (std::uint64_t i = 0; i < 5; ++i) {
    hinton::EvalTask t;
    t.task_id = i;
    t.network = net;
    t.spec.steps = 60 + 10 * static_cast<std::uint32_t>(i);  // episodes end at different ticks
    t.spec.trial_seeds = {i + 1, i + 100};
    t.spec.sim.sensor_noise = 0.01;
    t.spec.sim.rand_body_mass = 0.1;
    tasks.push_back(t);
  }
  return tasks;
}

void check_same(const std::vector<hinton::EvalResult>& a, const std::vector<hinton::EvalResult>& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("task " << i);
    CHECK(a[i].status == b[i].status);
    CHECK(a[i].fitness == b[i].fitness);
    CHECK(a[i].trial_fitness == b[i].trial_fitness);
    CHECK(a[i].ticks == b[i].ticks);
  }
}

}  // namespace

TEST_CASE("hinton with batches in flight equals lockstep and the in-process simulator", "[wire][pipeline]") {
  const auto tasks = walking_tasks();
  hinton::LocalSimPort local(aibo());
  const auto want = hinton::evaluate(tasks, local);
  CHECK(want[0].status == hinton::EvalStatus::Ok);
  for (unsigned threads : {1u, 2u}) {
    yars::wire::ServerOptions options;
    options.threads = threads;
    ServerThread server(options);
    hinton::RemoteSimPort port(server.endpoint());
    REQUIRE(port.overlaps());
    hinton::EvaluateOptions lockstep;
    lockstep.in_flight = 1;
    check_same(hinton::evaluate(tasks, port, lockstep), want);
    check_same(hinton::evaluate(tasks, port), want);
    for (std::size_t depth : {2, 3, 7}) {
      hinton::EvaluateOptions deep;
      deep.in_flight = depth;
      check_same(hinton::evaluate(tasks, port, deep), want);
    }
    hinton::EvaluateOptions narrow;
    narrow.max_concurrent_episodes = 3;  // episodes join the groups as others end
    check_same(hinton::evaluate(tasks, port, narrow), want);
    // Cancelled with batches in flight: every reply is collected, so the port goes on working.
    hinton::EvaluateOptions cancel;
    int polls = 0;
    cancel.cancelled = [&] { return ++polls > 9; };
    for (const auto& r : hinton::evaluate(tasks, port, cancel)) CHECK(r.status == hinton::EvalStatus::Aborted);
    check_same(hinton::evaluate(tasks, port), want);
  }
}
