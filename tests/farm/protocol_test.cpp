// isee.farm protocol errors against the server: every bad input gets an error message naming what
// is wrong, and the server keeps serving everybody else.
#include <catch2/catch.hpp>

#include <zmq.hpp>

#include "evosun/core/evolution.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "tests/farm/farm_fixture.hpp"
#include "tests/wait_until.hpp"

using namespace farmtest;
namespace fpb = isee::farm::v1;

namespace {

struct RawPeer {
  zmq::context_t ctx;
  zmq::socket_t s{ctx, zmq::socket_type::dealer};
  explicit RawPeer(const std::string& ep) {
    s.set(zmq::sockopt::linger, 0);
    s.connect(ep);
  }
  void send(const std::string& bytes) { s.send(zmq::buffer(bytes), zmq::send_flags::none); }
  void send(const fpb::WorkerMessage& m) { send(m.SerializeAsString()); }
  // The next server message, letting the server run meanwhile.
  fpb::ServerMessage next(evosun::FarmEvaluator& farm) {
    for (int i = 0; i < 50; ++i) {
      farm.serve_idle(std::chrono::milliseconds(20));
      zmq::message_t m;
      if (s.recv(m, zmq::recv_flags::dontwait)) {
        fpb::ServerMessage out;
        REQUIRE(out.ParseFromArray(m.data(), static_cast<int>(m.size())));
        return out;
      }
    }
    FAIL("no message from the server");
    return {};
  }
};

fpb::WorkerMessage hello(const std::string& id, unsigned capacity = 4, const std::string& robot = "point",
                         unsigned major = 1) {
  fpb::WorkerMessage m;
  *m.mutable_hello() = hinton::wire::make_farm_hello(id, capacity, robot);
  m.mutable_hello()->set_major(major);
  return m;
}

}  // namespace

TEST_CASE("hello is welcomed with the run id and liveness settings", "[farm][protocol]") {
  evosun::FarmEvaluator farm(fast_options(), point_spec());
  RawPeer p(farm.endpoint());
  p.send(hello("a"));
  const auto m = p.next(farm);
  REQUIRE(m.has_welcome());
  CHECK(m.welcome().protocol() == "isee.farm");
  CHECK(m.welcome().major() == 1);
  CHECK(m.welcome().run_id() == "test");
  CHECK(m.welcome().heartbeat_ms() == 100);
  CHECK(m.welcome().liveness() == 3);
  REQUIRE(farm.workers().size() == 1);
  CHECK(farm.workers()[0].id == "a");
  CHECK(farm.workers()[0].capacity == 4);
}

TEST_CASE("another major version, a wrong robot or capacity 0 is refused with a reason", "[farm][protocol]") {
  evosun::FarmEvaluator farm(fast_options(), point_spec());
  RawPeer p(farm.endpoint());
  p.send(hello("a", 4, "point", 2));
  auto m = p.next(farm);
  REQUIRE(m.has_error());
  CHECK(m.error().code() == fpb::VERSION_MISMATCH);
  CHECK_THAT(m.error().text(), Catch::Contains("1.0"));
  p.send(hello("a", 4, "aibo"));
  m = p.next(farm);
  CHECK(m.error().code() == fpb::BAD_REQUEST);
  CHECK_THAT(m.error().text(), Catch::Contains("aibo") && Catch::Contains("point"));
  p.send(hello("a", 0));
  m = p.next(farm);
  CHECK(m.error().code() == fpb::BAD_REQUEST);
  CHECK_THAT(m.error().text(), Catch::Contains("capacity"));
  p.send(hello(""));
  CHECK(p.next(farm).error().code() == fpb::BAD_REQUEST);
  CHECK(farm.workers().empty());
  p.send(hello("a"));  // a corrected hello is accepted on the same connection
  CHECK(p.next(farm).has_welcome());
}

TEST_CASE("garbage and messages before hello get MALFORMED and NO_HELLO", "[farm][protocol]") {
  evosun::FarmEvaluator farm(fast_options(), point_spec());
  RawPeer p(farm.endpoint());
  p.send(std::string("\xff\xff\xff", 3));
  CHECK(p.next(farm).error().code() == fpb::MALFORMED);
  fpb::WorkerMessage hb;
  hb.mutable_heartbeat();
  p.send(hb);
  CHECK(p.next(farm).error().code() == fpb::NO_HELLO);
  CHECK(farm.counters().malformed == 1);
  RawPeer other(farm.endpoint());
  other.send(hello("b"));
  CHECK(other.next(farm).has_welcome());
}

TEST_CASE("stale and duplicate results are dropped and counted", "[farm][protocol]") {
  evosun::FarmEvaluator farm(fast_options(), point_spec());
  evaltest::FakeSim ref_sim;
  evosun::InlineEvaluator reference(ref_sim, point_spec());
  evosun::Evolution expected(point_config(), 77);
  evosun::run_generation(expected, reference, {});

  // The test acts as a worker that answers every task twice, plus one result for no task.
  std::atomic<bool> done{false};
  std::thread worker([&] {
    RawPeer p(farm.endpoint());
    p.send(hello("twice", 1000));
    evaltest::FakeSim sim;
    while (!done.load()) {
      zmq::message_t m;
      if (!p.s.recv(m, zmq::recv_flags::dontwait)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      fpb::ServerMessage msg;
      REQUIRE(msg.ParseFromArray(m.data(), static_cast<int>(m.size())));
      if (!msg.has_task()) continue;
      std::vector<hinton::EvalTask> t{hinton::wire::decode(msg.task())};
      const auto r = hinton::evaluate(t, sim).at(0);
      fpb::WorkerMessage out;
      hinton::wire::encode(r, *out.mutable_result());
      p.send(out);
      p.send(out);
      fpb::WorkerMessage stale;
      stale.mutable_result()->set_task_id(999999);
      stale.mutable_result()->set_status(fpb::OK);
      p.send(stale);
    }
  });
  evosun::Evolution evo(point_config(), 77);
  const auto n_tasks = evo.tasks().size();
  evosun::run_generation(evo, farm, {});
  // Serve until the worker's last duplicates and stale results have arrived (each task was
  // answered twice and followed by a stale result), with a generous deadline.
  testwait::wait_until([&] { return farm.counters().duplicates + farm.counters().stale >= 2 * n_tasks; },
                       std::chrono::seconds(60), [&] { farm.serve_idle(std::chrono::milliseconds(20)); });
  done.store(true);
  worker.join();
  CHECK(evo.state() == expected.state());
  CHECK(farm.counters().results == n_tasks);
  CHECK(farm.counters().duplicates + farm.counters().stale >= 2 * n_tasks);
  CHECK(farm.counters().stale >= 1);
  // Each late result is an event of the run, beside the counters.
  std::size_t late = 0;
  for (const auto& e : farm.drain_events()) late += e.kind == "late_result";
  CHECK(late == farm.counters().duplicates + farm.counters().stale);
}

TEST_CASE("a goodbye releases the worker's tasks at once", "[farm][protocol]") {
  evosun::FarmEvaluator farm(fast_options(), point_spec());
  RawPeer p(farm.endpoint());
  p.send(hello("a"));
  REQUIRE(p.next(farm).has_welcome());
  fpb::WorkerMessage bye;
  bye.mutable_goodbye()->set_reason("test");
  p.send(bye);
  CHECK(testwait::wait_until([&] { return farm.workers().empty(); }, std::chrono::seconds(60),
                             [&] { farm.serve_idle(std::chrono::milliseconds(20)); }));
  bool left = false;
  for (const auto& e : farm.drain_events())
    left = left || (e.kind == "worker_left" && e.text.find("test") != std::string::npos);
  CHECK(left);
}

TEST_CASE("eval specs and results survive the wire codec", "[farm][protocol]") {
  hinton::EvalSpec s = point_spec();
  s.warmup_steps = 3;
  s.trial_seeds = {1, 99};
  s.combine = hinton::Combine::Sum;
  s.terms = {{hinton::TermKind::SignedSquareSum, "x", 1.0, "", 0.0},
             {hinton::TermKind::DirectionChanges, "*.cmd", -0.5, "dc", 0.02, 0.0, 4.0}};
  s.sim.terrain = hinton::SimSettings::Terrain::Barriers;
  s.sim.barrier_count = 4;
  s.sim.rand_body_mass = 0.1;
  s.sim.sensor_noise = 0.0;
  s.sim.contact_sensors = false;
  s.sim.substeps = 3;
  s.sim.fall_min_height_m = 0.12;
  s.sim.fall_max_tilt_rad = 0.5;
  s.net_updates_per_tick = 2;
  fpb::EvalSpec w;
  hinton::wire::encode(s, w);
  CHECK(hinton::wire::decode(w) == s);
  w.mutable_terms(0)->set_weight(std::nan(""));
  CHECK_THROWS_WITH(hinton::wire::decode(w), Catch::Contains("weight"));
  w.mutable_terms(0)->set_weight(1.0);
  w.mutable_terms(1)->set_free_hz(-1);
  CHECK_THROWS_WITH(hinton::wire::decode(w), Catch::Contains("free_hz"));
  w.mutable_terms(1)->set_free_hz(4);
  w.mutable_terms(0)->set_free_hz(4);  // on a SIGNED_SQUARE_SUM it would mean nothing
  CHECK_THROWS_WITH(hinton::wire::decode(w), Catch::Contains("free_hz applies to direction_changes only"));

  hinton::EvalResult r;
  r.task_id = 7;
  r.fitness = 1.25;
  r.status = hinton::EvalStatus::Fell;
  r.ticks = 40;
  r.terms = {{"a", 1.0}};
  fpb::Result wr;
  hinton::wire::encode(r, wr);
  const auto back = hinton::wire::decode(wr);
  CHECK(back.fitness == r.fitness);
  CHECK(back.status == r.status);
  CHECK(back.terms == r.terms);
  wr.set_fitness(std::numeric_limits<double>::infinity());
  CHECK_THROWS_WITH(hinton::wire::decode(wr), Catch::Contains("fitness"));
  wr.set_status(static_cast<fpb::EvalStatus>(42));
  CHECK_THROWS(hinton::wire::decode(wr));
}
