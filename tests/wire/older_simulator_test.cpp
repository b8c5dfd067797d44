// hinton's client and a simulator of an older minor version: a setting the simulator would
// silently ignore (it predates the field) ends that episode with an error naming the field and
// both versions, and the other episodes of the batch are sent and run as usual.
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <zmq.hpp>

#include "hinton/sim/remote_sim_port.hpp"
#include "tests/wire/sim_fixture.hpp"
#include "yars/wire/sim_service.hpp"

using namespace simtest;

namespace {

// yars's own service behind a ROUTER that announces an older minor in its Welcome.
class OlderSimulator {
 public:
  explicit OlderSimulator(unsigned minor) : minor_(minor) {
    router_.set(zmq::sockopt::linger, 0);
    router_.bind("tcp://127.0.0.1:*");
    endpoint_ = router_.get(zmq::sockopt::last_endpoint);
    thread_ = std::thread([this] { serve(); });
  }
  ~OlderSimulator() {
    stop_.store(true);
    thread_.join();
  }
  const std::string& endpoint() const { return endpoint_; }

 private:
  void serve() {
    yars::wire::SimService service(aibo(), 1);
    while (!stop_.load()) {
      zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
      zmq::poll(&item, 1, std::chrono::milliseconds(20));
      if (!(item.revents & ZMQ_POLLIN)) continue;
      zmq::message_t id, payload;
      (void)router_.recv(id);
      (void)router_.recv(payload);
      pb::Request request;
      if (!request.ParseFromArray(payload.data(), static_cast<int>(payload.size()))) continue;  // not on this test
      pb::Reply reply = service.handle_parsed({"older"}, {request}).at(0);
      if (reply.has_welcome()) reply.mutable_welcome()->set_minor(minor_);
      router_.send(id, zmq::send_flags::sndmore);
      router_.send(zmq::buffer(reply.SerializeAsString()));
    }
  }

  unsigned minor_;
  zmq::context_t context_;
  zmq::socket_t router_{context_, zmq::socket_type::router};
  std::string endpoint_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

TEST_CASE("a setting newer than the simulator's minor ends its episode with an error, and the rest run",
          "[wire][versions]") {
  OlderSimulator sim(4);  // isee.sim 1.4: knows scale, not scale.motor_speed (1.5)
  hinton::RemoteSimPort port(sim.endpoint());
  isee::EpisodeSettings plain, scaled, faster;
  scaled.scale_motor_strength = 0.8;  // 1.4: this simulator knows it
  faster.scale_motor_speed = 1.2;
  const std::vector<hinton::SimReset> resets{{1, 1, 10, &plain}, {2, 1, 10, &faster}, {3, 1, 10, &scaled}};
  std::vector<hinton::SimObservation> out(resets.size());
  port.reset(resets, out);
  CHECK(out[0].status == hinton::SimStatus::Running);
  CHECK(out[2].status == hinton::SimStatus::Running);
  CHECK(out[1].done);
  CHECK(out[1].status == hinton::SimStatus::Error);
  CHECK(out[1].error == "scale.motor_speed (1.5) needs a newer simulator: this one speaks isee.sim 1.4");
}
