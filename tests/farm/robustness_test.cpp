// Live daemons keep serving after malformed, oversized and wrong-version input (protocol_test.cpp
// covers garbage and refused hellos at the server; this file the rest), and a worker the server
// declared dead while its connection survived (a healed partition) is judged and rejoins.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>
#include <zmq.hpp>

#include "evosun/core/evolution.hpp"
#include "evosun/wire/run_control.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "hinton/wire/server_frame.hpp"
#include "tests/farm/fake_server.hpp"
#include "tests/farm/farm_fixture.hpp"
#include "tests/wait_until.hpp"

using namespace farmtest;
namespace fpb = isee::farm::v1;
namespace fs = std::filesystem;

TEST_CASE("a result on a retired connection is judged once and answered NO_HELLO, a stranger's is not judged",
          "[farm][robustness]") {
  evosun::FarmEvaluator farm(fast_options(), point_spec());
  evosun::Evolution evo(point_config(), 77);
  const auto tasks = evo.tasks();
  farm.load_offline(tasks);
  REQUIRE(farm.handle_offline("old", {hello("w").SerializeAsString()}).size() >= 2);  // welcome + tasks
  // The worker reconnected (a new routing id) while its old connection survived: results on the
  // old one come from a connection the server no longer knows.
  farm.handle_offline("new", {hello("w").SerializeAsString()});
  fpb::WorkerMessage r;
  r.mutable_result()->set_task_id(tasks[0].id);
  r.mutable_result()->set_status(fpb::OK);
  r.mutable_result()->set_fitness(1.5);
  for (int twice = 0; twice < 2; ++twice) {
    const auto replies = farm.handle_offline("old", {r.SerializeAsString()});
    REQUIRE(replies.size() == 1);
    CHECK(replies[0].first == "old");
    CHECK(parse(replies[0].second).error().code() == fpb::NO_HELLO);
  }
  CHECK(farm.done_offline() == 1);  // accepted once: the first valid result of a task wins
  CHECK(farm.counters().results == 1);
  CHECK(farm.counters().duplicates == 1);
  r.mutable_result()->set_task_id(999999);
  farm.handle_offline("old", {r.SerializeAsString()});
  CHECK(farm.counters().stale == 1);
  // A connection that never said Hello cannot hand in results: NO_HELLO, and the ledger is untouched.
  r.mutable_result()->set_task_id(tasks[1].id);
  const auto replies = farm.handle_offline("stranger", {r.SerializeAsString()});
  REQUIRE(replies.size() == 1);
  CHECK(parse(replies[0].second).error().code() == fpb::NO_HELLO);
  CHECK(farm.done_offline() == 1);
  CHECK(farm.counters().stale == 1);
}

TEST_CASE("a worker answered NO_HELLO says Hello again on the same connection", "[farm][robustness]") {
  FakeServer server;
  WorkerThread worker(server.endpoint, "rejoiner");
  REQUIRE(server.next().has_hello());
  const std::string first = server.peer;
  server.send(welcome());
  fpb::ServerMessage no_hello;
  no_hello.mutable_error()->set_code(fpb::NO_HELLO);
  no_hello.mutable_error()->set_text("say Hello first");
  server.send(no_hello);
  const auto again = server.next();
  REQUIRE(again.has_hello());
  CHECK(again.hello().worker_id() == "rejoiner");
  CHECK(server.peer == first);  // no reconnect: the connection was fine
}

TEST_CASE("a worker ignores garbage, oversized and foreign messages from the server and keeps working",
          "[farm][robustness]") {
  FakeServer server;
  WorkerThread worker(server.endpoint, "sturdy");
  REQUIRE(server.next().has_hello());
  server.send(welcome());
  server.send(std::string("\xff\xff\xff\xff", 4));  // unparsable
  server.send(std::string(1 << 20, '\x0a'));        // 1 MiB of nonsense
  fpb::ServerMessage malformed;
  malformed.mutable_error()->set_code(fpb::MALFORMED);
  server.send(malformed);  // an error it can live with
  fpb::ServerMessage bad_task;
  bad_task.mutable_task()->set_task_id(41);  // no network, no spec
  server.send(bad_task);
  auto r = server.next();
  REQUIRE(r.has_result());
  CHECK(r.result().task_id() == 41);
  CHECK(r.result().status() == fpb::ERROR);
  evosun::Evolution evo(point_config(), 77);
  const auto t = evo.tasks().at(0);
  server.send(task_message(t));
  r = server.next();
  REQUIRE(r.has_result());
  CHECK(r.result().task_id() == t.id);
  CHECK(r.result().status() == fpb::OK);
}

TEST_CASE("the farm server drops an oversized message's connection and keeps serving", "[farm][robustness]") {
  auto options = fast_options();
  options.max_message_bytes = 4096;
  evosun::FarmEvaluator farm(options, point_spec());
  zmq::context_t ctx;
  zmq::socket_t big(ctx, zmq::socket_type::dealer), good(ctx, zmq::socket_type::dealer);
  big.set(zmq::sockopt::linger, 0);
  good.set(zmq::sockopt::linger, 0);
  big.connect(farm.endpoint());
  good.connect(farm.endpoint());
  big.send(zmq::buffer(hello(std::string(10000, 'x')).SerializeAsString()), zmq::send_flags::none);
  farm.serve_idle(std::chrono::milliseconds(200));
  good.send(zmq::buffer(hello("good").SerializeAsString()), zmq::send_flags::none);
  fpb::ServerMessage reply;
  for (int i = 0; i < 50 && !reply.has_welcome(); ++i) {
    farm.serve_idle(std::chrono::milliseconds(20));
    zmq::message_t m;
    if (good.recv(m, zmq::recv_flags::dontwait)) REQUIRE(reply.ParseFromArray(m.data(), static_cast<int>(m.size())));
  }
  CHECK(reply.has_welcome());
  REQUIRE(farm.workers().size() == 1);
  CHECK(farm.workers()[0].id == "good");
}

TEST_CASE("the control endpoint answers garbage, wrong versions and unknown commands, then serves",
          "[farm][robustness]") {
  const auto dir = fs::temp_directory_path() / ("isee-robust-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "exp.yaml")
      << "robot: point\nseed: 4\nevaluation: {steps: 30, trials: 1}\n"
         "populations:\n  - name: point\n    empty: {inputs: [x.sense], outputs: [v.cmd]}\n";
  evosun::NewRunArgs args;
  args.config = (dir / "exp.yaml").string();
  args.run_dir = (dir / "run").string();
  auto session = evosun::start_session(args);
  evosun::FarmEvaluator farm(fast_options(), point_spec());
  std::atomic<int> interrupts{0};
  evosun::RunControl ctl("tcp://127.0.0.1:*", session, farm, interrupts);
  zmq::context_t ctx;
  auto ask = [&](const std::string& bytes) {
    zmq::socket_t req(ctx, zmq::socket_type::req);
    req.set(zmq::sockopt::linger, 0);
    req.connect(ctl.endpoint());
    req.send(zmq::buffer(bytes), zmq::send_flags::none);
    zmq::message_t m;
    // Serve the control endpoint, then wait up to 10 ms for the reply itself on the socket.
    const bool answered = testwait::wait_until([&] { return req.recv(m, zmq::recv_flags::dontwait).has_value(); },
                                               std::chrono::seconds(60),
                                               [&] {
                                                 ctl.poll();
                                                 zmq::pollitem_t item{req.handle(), 0, ZMQ_POLLIN, 0};
                                                 zmq::poll(&item, 1, std::chrono::milliseconds(10));
                                               });
    REQUIRE(answered);
    fpb::ControlReply r;
    REQUIRE(m.size() > 0);
    REQUIRE(r.ParseFromArray(m.data(), static_cast<int>(m.size())));
    return r;
  };
  auto request = [](unsigned major, int command) {
    fpb::ControlRequest r;
    r.set_protocol("isee.control");
    r.set_major(major);
    r.set_command(static_cast<fpb::ControlRequest::Command>(command));
    return r.SerializeAsString();
  };
  auto r = ask(std::string("\xff\xff\xff", 3));
  CHECK_FALSE(r.ok());
  CHECK_THAT(r.text(), Catch::Contains("not a parsable"));
  r = ask(request(2, fpb::ControlRequest::STATUS));
  CHECK_FALSE(r.ok());
  CHECK_THAT(r.text(), Catch::Contains("isee.control 1.0"));
  r = ask(request(1, 42));
  CHECK_FALSE(r.ok());
  CHECK_THAT(r.text(), Catch::Contains("unknown command"));
  r = ask(request(1, fpb::ControlRequest::STATUS));
  CHECK(r.ok());
  CHECK_THAT(r.status_json(), Catch::Contains("\"run_id\": "));
  fs::remove_all(dir);
}

TEST_CASE("a Welcome's heartbeat and liveness are clamped so that their product cannot overflow",
          "[farm][robustness]") {
  hinton::wire::ServerView view;
  view.heartbeat = std::chrono::milliseconds(1000);
  view.liveness = 3;
  auto w = welcome();
  w.mutable_welcome()->set_heartbeat_ms(4000000000u);
  w.mutable_welcome()->set_liveness(4000000000u);
  hinton::wire::apply_server_frame(w.SerializeAsString(), view);
  CHECK(view.welcomed);
  CHECK(view.heartbeat.count() == hinton::wire::kMaxHeartbeatMs);
  CHECK(view.liveness == hinton::wire::kMaxLiveness);
}

namespace {

// What a run of `spec` answers a worker of protocol minor `minor`: it must be a VERSION_MISMATCH
// refusal, and a worker of the current minor must be welcome; returns the refusal's text.
std::string refusal_of_older_worker(const hinton::EvalSpec& spec, unsigned minor) {
  evosun::FarmEvaluator farm(fast_options(), spec);
  auto old = hello("w");
  old.mutable_hello()->set_minor(minor);
  const auto replies = farm.handle_offline("r", {old.SerializeAsString()});
  REQUIRE(replies.size() == 1);
  const auto m = parse(replies[0].second);
  REQUIRE(m.has_error());
  CHECK(m.error().code() == fpb::VERSION_MISMATCH);
  const auto ok = farm.handle_offline("r", {hello("w").SerializeAsString()});
  REQUIRE_FALSE(ok.empty());
  CHECK(parse(ok[0].second).has_welcome());
  return m.error().text();
}

}  // namespace

TEST_CASE("a run whose tasks use an isee.farm 1.2 field refuses a 1.1 worker, which would drop it",
          "[farm][robustness]") {
  auto spec = point_spec();
  spec.sim.gravity_scale = 0.5;
  CHECK_THAT(refusal_of_older_worker(spec, 1),
             Catch::Contains("gravity_scale (1.2)") && Catch::Contains("isee.farm 1.1"));
}

TEST_CASE("a run whose fitness reads a neuron (isee.farm 1.5) refuses a 1.4 worker, which could not bind it",
          "[farm][robustness]") {
  auto spec = point_spec();
  spec.terms = {{hinton::TermKind::DirectionChanges, "@cpg_*", -0.5, "", 0.05}};
  CHECK_THAT(refusal_of_older_worker(spec, 4),
             Catch::Contains("@cpg_*") && Catch::Contains("(1.5)") && Catch::Contains("isee.farm 1.4"));
  // Without such a term a 1.4 worker is welcome.
  auto old = hello("w");
  old.mutable_hello()->set_minor(4);
  evosun::FarmEvaluator plain(fast_options(), point_spec());
  CHECK(parse(plain.handle_offline("r", {old.SerializeAsString()})[0].second).has_welcome());
}

TEST_CASE("a run whose fitness frees a rhythm (free_hz, isee.farm 1.6) refuses a 1.5 worker, which would charge it",
          "[farm][robustness]") {
  auto spec = point_spec();
  hinton::FitnessTerm term{hinton::TermKind::DirectionChanges, "x", -0.5, "wiggle", 0.05};
  term.free_hz = 4;
  spec.terms = {term};
  CHECK_THAT(refusal_of_older_worker(spec, 5),
             Catch::Contains("wiggle") && Catch::Contains("free_hz (1.6)") && Catch::Contains("isee.farm 1.5"));
}

TEST_CASE("a run whose episodes scale the servos' speed (isee.farm 1.7) refuses a 1.6 worker, which would drop it",
          "[farm][robustness]") {
  auto spec = point_spec();
  spec.sim.scale_motor_speed = 0.8;
  CHECK_THAT(refusal_of_older_worker(spec, 6),
             Catch::Contains("scale.motor_speed (1.7)") && Catch::Contains("isee.farm 1.6"));
}

TEST_CASE("a worker keeps heartbeating through a long evaluation, and a refusal stops it for good",
          "[farm][robustness][worker]") {
  // The test is the server: a ROUTER that welcomes the worker and leases it one long task.
  zmq::context_t ctx;
  zmq::socket_t router(ctx, zmq::socket_type::router);
  router.set(zmq::sockopt::linger, 0);
  router.bind("tcp://127.0.0.1:*");
  const std::string endpoint = router.get(zmq::sockopt::last_endpoint);
  std::exception_ptr thrown;
  std::atomic<bool> ended{false};
  std::thread worker_thread([&] {
    hinton::wire::WorkerOptions o;
    o.server = endpoint;
    o.worker_id = "long";
    o.heartbeat = std::chrono::milliseconds(50);
    evaltest::FakeSim sim;
    hinton::wire::FarmWorker worker(o, sim);
    try {
      worker.run([] { return false; });
    } catch (...) {
      thrown = std::current_exception();
    }
    ended.store(true);
  });
  const auto receive =
      [&](std::chrono::milliseconds wait) -> std::optional<std::pair<std::string, fpb::WorkerMessage>> {
    zmq::pollitem_t item{router.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, wait) == 0) return std::nullopt;
    zmq::message_t id, body;
    (void)router.recv(id);
    (void)router.recv(body);
    fpb::WorkerMessage m;
    REQUIRE(m.ParseFromArray(body.data(), static_cast<int>(body.size())));
    return std::make_pair(id.to_string(), m);
  };
  const auto send = [&](const std::string& to, const fpb::ServerMessage& m) {
    router.send(zmq::buffer(to), zmq::send_flags::sndmore);
    router.send(zmq::buffer(m.SerializeAsString()));
  };
  const auto first = receive(std::chrono::seconds(30));
  REQUIRE(first);
  REQUIRE(first->second.has_hello());
  const std::string routing = first->first;
  fpb::ServerMessage welcome;
  welcome.mutable_welcome()->set_protocol(hinton::wire::kFarmProtocol);
  welcome.mutable_welcome()->set_major(hinton::wire::kFarmMajor);
  welcome.mutable_welcome()->set_heartbeat_ms(50);
  welcome.mutable_welcome()->set_liveness(100);
  send(routing, welcome);
  evosun::Evolution evo(point_config(), 77);
  auto spec = point_spec();
  spec.steps = 50'000'000;  // far longer than the test: the worker is busy evaluating it throughout
  fpb::ServerMessage task;
  hinton::wire::encode(evosun::to_hinton_task(evo.tasks().front(), spec), *task.mutable_task());
  task.mutable_task()->set_attempt(1);
  send(routing, task);
  // Busy heartbeats while the task runs: the evaluation does not hold up the connection.
  int busy_heartbeats = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (busy_heartbeats < 3 && std::chrono::steady_clock::now() < deadline)
    if (const auto m = receive(std::chrono::milliseconds(500)))
      if (m->second.has_heartbeat() && m->second.heartbeat().busy() > 0) ++busy_heartbeats;
  CHECK(busy_heartbeats == 3);
  CHECK_FALSE(ended.load());
  // Refused for good mid-evaluation: the evaluation stops and the worker gives up (FarmRefused).
  fpb::ServerMessage refusal;
  refusal.mutable_error()->set_code(fpb::VERSION_MISMATCH);
  refusal.mutable_error()->set_text("this run's tasks use something newer");
  send(routing, refusal);
  worker_thread.join();
  REQUIRE(thrown);
  CHECK_THROWS_AS(std::rethrow_exception(thrown), hinton::wire::FarmRefused);
}
