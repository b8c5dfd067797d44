// The farm in one process: results equal the inline evaluation whatever the number of workers,
// and a worker that dies mid-generation changes nothing but the ledger's counters.
#include <catch2/catch.hpp>

#include <map>
#include <zmq.hpp>

#include "evosun/core/evolution.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "tests/farm/farm_fixture.hpp"
#include "tests/wait_until.hpp"

using namespace farmtest;

namespace {

// Runs `generations` generations with `evaluator`; returns the final state.
evosun::EvolutionState evolve(evosun::RunEvaluator& evaluator, int generations) {
  evosun::Evolution evo(point_config(), 77);
  for (int g = 0; g < generations; ++g) evosun::run_generation(evo, evaluator, {});
  return evo.state();
}

evosun::EvolutionState inline_reference(int generations) {
  evaltest::FakeSim sim;
  evosun::InlineEvaluator inline_eval(sim, point_spec());
  return evolve(inline_eval, generations);
}

}  // namespace

TEST_CASE("a farm of 1 or 3 workers gives the inline result bit for bit", "[farm]") {
  const auto reference = inline_reference(4);
  for (int n_workers : {1, 3}) {
    evosun::FarmEvaluator farm(fast_options(), point_spec());
    std::vector<std::unique_ptr<WorkerThread>> workers;
    for (int w = 0; w < n_workers; ++w)
      workers.push_back(std::make_unique<WorkerThread>(farm.endpoint(), "w" + std::to_string(w), 5));
    const auto state = evolve(farm, 4);
    CHECK(state == reference);
    CHECK(farm.counters().results >= 4 * 12);
    CHECK(farm.workers().size() == static_cast<std::size_t>(n_workers));
    // Every worker took part (the ledger deals tasks out in turn).
    for (const auto& w : farm.workers()) CHECK(w.results > 0);
  }
}

TEST_CASE("the first generation waits for min_workers, so a farm started together shares it", "[farm]") {
  auto options = fast_options();
  options.min_workers = 2;
  evosun::FarmEvaluator farm(options, point_spec());
  // The first worker has joined and could take the whole generation (capacity 100) ...
  WorkerThread first(farm.endpoint(), "first", 100);
  REQUIRE(testwait::wait_until([&] {
    farm.serve_idle(std::chrono::milliseconds(20));
    return farm.workers().size() == 1;
  }));
  // ... but the second is expected: the generation is dealt out once it is there.
  WorkerThread second(farm.endpoint(), "second", 100);
  evosun::Evolution evo(point_config(), 77);
  const auto tasks = evo.tasks();
  const auto outcomes = farm.evaluate(tasks);
  std::map<std::string, int> by_worker;
  for (const auto& o : outcomes) ++by_worker[o.worker];
  CHECK(by_worker.size() == 2);
  CHECK(by_worker["first"] > 0);
  CHECK(by_worker["second"] > 0);

  SECTION("fewer workers than expected: after the wait the run goes on with those there are") {
    auto three = fast_options();
    three.min_workers = 3;
    three.min_workers_wait = std::chrono::milliseconds(200);
    evosun::FarmEvaluator small(three, point_spec());
    WorkerThread only(small.endpoint(), "only", 100);
    const auto done = small.evaluate(tasks);
    REQUIRE(done.size() == tasks.size());
    for (const auto& o : done) CHECK(o.worker == "only");
  }
}

TEST_CASE("a worker that goes silent mid-generation has its tasks reissued", "[farm]") {
  const auto reference = inline_reference(2);
  // Dead after 2 s of silence: long enough that a live worker starved by a loaded machine is not
  // taken for dead too, short enough for the zombie.
  auto options = fast_options();
  options.liveness = 20;
  evosun::FarmEvaluator farm(options, point_spec());
  // A zombie: says hello with a large capacity, takes tasks, then never answers or heartbeats.
  zmq::context_t ctx;
  zmq::socket_t zombie(ctx, zmq::socket_type::dealer);
  zombie.set(zmq::sockopt::linger, 0);
  zombie.connect(farm.endpoint());
  isee::farm::v1::WorkerMessage hello;
  *hello.mutable_hello() = hinton::wire::make_farm_hello("zombie", 1000, "point");
  zombie.send(zmq::buffer(hello.SerializeAsString()), zmq::send_flags::none);
  farm.serve_idle(std::chrono::milliseconds(100));  // the zombie joins before any real worker
  REQUIRE(farm.workers().size() == 1);
  WorkerThread live(farm.endpoint(), "live", 4);
  const auto state = evolve(farm, 2);
  CHECK(state == reference);
  CHECK(farm.counters().worker_deaths == 1);
  CHECK(farm.counters().reissued > 0);
  bool saw_reissue = false, zombie_left = false, live_left = false;
  for (const auto& e : farm.drain_events()) {
    saw_reissue = saw_reissue || e.kind == "task_reissued";
    zombie_left = zombie_left || (e.kind == "worker_left" && e.text.rfind("zombie:", 0) == 0);
    live_left = live_left || (e.kind == "worker_left" && e.text.rfind("live:", 0) == 0);
  }
  CHECK(saw_reissue);
  CHECK(zombie_left);
  CHECK_FALSE(live_left);
}

TEST_CASE("an expired lease is reissued and the first result wins", "[farm]") {
  auto options = fast_options();
  options.lease = std::chrono::milliseconds(300);
  options.liveness = 50;  // 5 s: the slow worker's heartbeat thread may be starved, the lease expires first
  evosun::FarmEvaluator farm(options, point_spec());
  // A slow worker that heartbeats (so it is alive) but never returns results.
  zmq::context_t ctx;
  zmq::socket_t slow(ctx, zmq::socket_type::dealer);
  slow.set(zmq::sockopt::linger, 0);
  slow.connect(farm.endpoint());
  isee::farm::v1::WorkerMessage hello;
  *hello.mutable_hello() = hinton::wire::make_farm_hello("slow", 1000, "point");
  slow.send(zmq::buffer(hello.SerializeAsString()), zmq::send_flags::none);
  std::atomic<bool> stop{false};
  std::thread beat([&] {
    isee::farm::v1::WorkerMessage hb;
    hb.mutable_heartbeat();
    while (!stop.load()) {
      slow.send(zmq::buffer(hb.SerializeAsString()), zmq::send_flags::dontwait);
      zmq::message_t m;
      while (slow.recv(m, zmq::recv_flags::dontwait)) {}
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
  });
  farm.serve_idle(std::chrono::milliseconds(100));
  WorkerThread live(farm.endpoint(), "live", 4);
  const auto state = evolve(farm, 1);
  stop.store(true);
  beat.join();
  CHECK(state == inline_reference(1));
  CHECK(farm.counters().worker_deaths == 0);
  CHECK(farm.counters().reissued > 0);
}

TEST_CASE("a farm keeps serving its workers while its caller works in process (while_idle)", "[farm]") {
  const auto options = fast_options();
  evosun::FarmEvaluator farm(options, point_spec());
  WorkerThread live(farm.endpoint(), "live", 4);
  REQUIRE(testwait::wait_until([&] {
    farm.serve_idle(std::chrono::milliseconds(20));
    return farm.workers().size() == 1;
  }));
  // The in-process work (isee tune's gait checks) lasts until a worker of its own has heard
  // twice as many of the server's heartbeats as the silence a worker tolerates: it can end only
  // if the farm serves its workers meanwhile (the deadline, if not).
  bool heard_enough = false;
  farm.while_idle([&] {
    zmq::context_t ctx;
    zmq::socket_t probe(ctx, zmq::socket_type::dealer);
    probe.set(zmq::sockopt::linger, 0);
    probe.connect(farm.endpoint());
    auto send = [&](const isee::farm::v1::WorkerMessage& m) {
      probe.send(zmq::buffer(m.SerializeAsString()), zmq::send_flags::none);
    };
    isee::farm::v1::WorkerMessage hello, beat, bye;
    *hello.mutable_hello() = hinton::wire::make_farm_hello("probe", 1, "point");
    beat.mutable_heartbeat();
    bye.mutable_goodbye()->set_reason("done");
    send(hello);
    unsigned heartbeats = 0;
    heard_enough = testwait::wait_until(
        [&] { return heartbeats >= 2 * options.liveness; }, std::chrono::seconds(30),
        [&] {
          send(beat);
          zmq::pollitem_t item{probe.handle(), 0, ZMQ_POLLIN, 0};
          zmq::poll(&item, 1, std::chrono::milliseconds(20));
          for (zmq::message_t m; probe.recv(m, zmq::recv_flags::dontwait);) {
            isee::farm::v1::ServerMessage reply;
            if (reply.ParseFromArray(m.data(), static_cast<int>(m.size())) && reply.has_heartbeat()) ++heartbeats;
          }
        });
    send(bye);
  });
  CHECK(heard_enough);
  CHECK(evolve(farm, 1) == inline_reference(1));
  CHECK(farm.counters().worker_deaths == 0);
  CHECK(farm.counters().reissued == 0);
  for (const auto& e : farm.drain_events()) CHECK_FALSE((e.kind == "worker_left" && e.text.rfind("live:", 0) == 0));
  CHECK_THROWS_WITH(farm.while_idle([] { throw std::runtime_error("the gait check failed"); }),
                    "the gait check failed");
}
