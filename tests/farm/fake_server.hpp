#pragma once
// A fake evolution server for worker tests: a ROUTER the test drives by hand, and the messages it
// sends.
#include <catch2/catch.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <zmq.hpp>

#include "evosun/core/evolution.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "tests/farm/farm_fixture.hpp"

namespace farmtest {

namespace fpb = isee::farm::v1;

inline fpb::WorkerMessage hello(const std::string& id, unsigned capacity = 4) {
  fpb::WorkerMessage m;
  *m.mutable_hello() = hinton::wire::make_farm_hello(id, capacity, "point");
  return m;
}

inline fpb::ServerMessage parse(const std::string& bytes) {
  fpb::ServerMessage m;
  REQUIRE(m.ParseFromString(bytes));
  return m;
}

// A fake evolution server: a ROUTER the test drives by hand.
struct FakeServer {
  zmq::context_t ctx;
  zmq::socket_t router{ctx, zmq::socket_type::router};
  std::string endpoint;
  std::string peer;  // routing id of the last sender
  FakeServer() {
    router.set(zmq::sockopt::linger, 0);
    router.bind("tcp://127.0.0.1:*");
    endpoint = router.get(zmq::sockopt::last_endpoint);
  }
  // The next worker message within `wait`, heartbeats included.
  std::optional<fpb::WorkerMessage> receive(std::chrono::milliseconds wait) {
    zmq::pollitem_t item{router.handle(), 0, ZMQ_POLLIN, 0};
    if (zmq::poll(&item, 1, wait) == 0) return std::nullopt;
    zmq::message_t id, body;
    (void)router.recv(id);
    (void)router.recv(body);
    peer = id.to_string();
    fpb::WorkerMessage m;
    REQUIRE(m.ParseFromArray(body.data(), static_cast<int>(body.size())));
    return m;
  }
  // The next worker message, skipping heartbeats.
  fpb::WorkerMessage next(std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until)
      if (auto m = receive(std::chrono::milliseconds(50)); m && !m->has_heartbeat()) return *m;
    FAIL("no message from the worker");
    return {};
  }
  void send(const std::string& bytes) {
    router.send(zmq::buffer(peer), zmq::send_flags::sndmore);
    router.send(zmq::buffer(bytes), zmq::send_flags::none);
  }
  void send(const fpb::ServerMessage& m) { send(m.SerializeAsString()); }
};

inline fpb::ServerMessage welcome() {
  fpb::ServerMessage m;
  m.mutable_welcome()->set_protocol("isee.farm");
  m.mutable_welcome()->set_major(1);
  m.mutable_welcome()->set_heartbeat_ms(100);
  m.mutable_welcome()->set_liveness(3);
  return m;
}

inline fpb::ServerMessage task_message(const evosun::EvalTask& t) {
  fpb::ServerMessage m;
  hinton::wire::encode(evosun::to_hinton_task(t, point_spec()), *m.mutable_task());
  m.mutable_task()->set_attempt(1);
  return m;
}

}  // namespace farmtest
