#pragma once
// A tiny raw ROUTER on its own thread that answers each Request with whatever `answer` returns
// (nothing for std::nullopt): the broken simulators the conformance suite must catch.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "proto/sim.pb.h"

namespace conftest {

namespace pb = isee::sim::v1;

class FakePeer {
 public:
  using Answer = std::function<std::optional<pb::Reply>(const pb::Request&)>;

  explicit FakePeer(Answer answer) : answer_(std::move(answer)) {
    router_.set(zmq::sockopt::linger, 0);
    router_.bind("tcp://127.0.0.1:*");
    endpoint_ = router_.get(zmq::sockopt::last_endpoint);
    thread_ = std::thread([this] { serve(); });
  }
  ~FakePeer() {
    stop_ = true;
    thread_.join();
  }
  const std::string& endpoint() const { return endpoint_; }
  // While silent the peer reads requests and answers none.
  void set_silent(bool silent) { silent_ = silent; }

 private:
  void serve() {
    while (!stop_) {
      zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
      if (zmq::poll(&item, 1, std::chrono::milliseconds(20)) == 0) continue;
      std::vector<zmq::message_t> frames;
      (void)zmq::recv_multipart(router_, std::back_inserter(frames));
      if (silent_ || frames.size() < 2) continue;
      pb::Request request;
      std::optional<pb::Reply> reply;
      if (request.ParseFromArray(frames.back().data(), static_cast<int>(frames.back().size())))
        reply = answer_(request);
      if (!reply) continue;
      reply->set_request_id(request.request_id());
      for (std::size_t i = 0; i + 1 < frames.size(); ++i) router_.send(frames[i], zmq::send_flags::sndmore);
      router_.send(zmq::buffer(reply->SerializeAsString()), zmq::send_flags::none);
    }
  }

  Answer answer_;
  zmq::context_t context_{1};
  zmq::socket_t router_{context_, zmq::socket_type::router};
  std::string endpoint_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> silent_{false};
  std::thread thread_;
};

// A Welcome that passes the describe case: one sensor, one motor, one observable.
inline pb::Reply valid_welcome(unsigned major = 1) {
  pb::Reply reply;
  auto* w = reply.mutable_welcome();
  w->set_protocol("isee.sim");
  w->set_major(major);
  w->set_server("fake");
  w->set_max_episodes(4);
  w->set_max_commands(4);
  auto* robot = w->mutable_robot();
  robot->set_robot("fake");
  robot->set_control_period_s(0.01);
  auto channel = [](pb::Channel* c, const char* name, const char* unit) {
    c->set_name(name);
    c->set_min(-1.0);
    c->set_max(1.0);
    c->set_unit(unit);
  };
  channel(robot->add_sensors(), "angle", "1");
  auto* motor = robot->add_motors();
  channel(motor, "cmd", "1");
  motor->set_min_rad(-1.0);
  motor->set_max_rad(1.0);
  channel(robot->add_observables(), "x", "m");
  return reply;
}

}  // namespace conftest
