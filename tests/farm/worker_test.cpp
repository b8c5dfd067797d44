// The farm worker evaluates continuously: a task leased while others run joins them at once and
// is answered when it is done, and a Cancel stops a task that is already running (farm.md 3.5).
#include <catch2/catch.hpp>

#include "tests/farm/fake_server.hpp"
#include "tests/farm/farm_fixture.hpp"
#include "tests/wait_until.hpp"

using namespace farmtest;

namespace {

fpb::ServerMessage leased(const evosun::EvalTask& t, std::uint32_t steps, std::uint64_t id) {
  auto spec = point_spec();
  spec.steps = steps;
  fpb::ServerMessage m;
  hinton::wire::encode(evosun::to_hinton_task(t, spec), *m.mutable_task());
  m.mutable_task()->set_task_id(id);
  m.mutable_task()->set_attempt(1);
  return m;
}

}  // namespace

TEST_CASE("a task leased while another runs is evaluated beside it, and a Cancel stops a running task",
          "[farm][worker]") {
  FakeServer server;
  WorkerThread worker(server.endpoint, "continuous");
  REQUIRE(server.next().has_hello());
  server.send(welcome());
  evosun::Evolution evo(point_config(), 77);
  const auto t = evo.tasks().at(0);
  server.send(leased(t, 50'000'000, 501));  // runs far longer than the test
  std::vector<fpb::WorkerMessage> seen;
  auto heard = [&](auto&& wanted) {
    if (auto m = server.receive(std::chrono::milliseconds(50))) seen.push_back(*m);
    return std::any_of(seen.begin(), seen.end(), wanted);
  };
  REQUIRE(testwait::wait_until(
      [&] { return heard([](const auto& m) { return m.has_heartbeat() && m.heartbeat().busy() == 1; }); },
      std::chrono::seconds(60)));
  // 502 joins 501's episodes: its Result comes while 501 still runs (a batch-at-once worker would
  // hold it until 501 ended).
  server.send(leased(t, 20, 502));
  REQUIRE(testwait::wait_until(
      [&] { return heard([](const auto& m) { return m.has_result() && m.result().task_id() == 502; }); },
      std::chrono::seconds(60)));
  const auto r502 = std::find_if(seen.begin(), seen.end(), [](const auto& m) { return m.has_result(); });
  CHECK(r502->result().status() == fpb::OK);
  CHECK(r502->result().attempt() == 1);
  // The Cancel stops 501 where it is: the worker reports nothing in progress, and no Result.
  fpb::ServerMessage cancel;
  cancel.mutable_cancel()->add_task_ids(501);
  server.send(cancel);
  seen.clear();
  REQUIRE(testwait::wait_until(
      [&] { return heard([](const auto& m) { return m.has_heartbeat() && m.heartbeat().busy() == 0; }); },
      std::chrono::seconds(60)));
  // The worker serves on: a new task is answered, and 501 never was.
  server.send(leased(t, 20, 503));
  REQUIRE(testwait::wait_until(
      [&] { return heard([](const auto& m) { return m.has_result() && m.result().task_id() == 503; }); },
      std::chrono::seconds(60)));
  CHECK_FALSE(std::any_of(seen.begin(), seen.end(),
                          [](const auto& m) { return m.has_result() && m.result().task_id() == 501; }));
}
