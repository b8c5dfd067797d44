// CurveGuard on a bare ROUTER echo server: admits allowlisted CURVE clients and refuses (and
// logs) plaintext clients, unknown keys and clients holding the wrong server key; shuts down
// promptly; one per context.
#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include <atomic>
#include <zmq_addon.hpp>

#include "tests/security/security_fixture.hpp"
#include "tests/wait_until.hpp"

using namespace sectest;

namespace {

// A ROUTER on a free loopback port (or `bind`) answering every message with "echo:" + message.
class EchoServer {
 public:
  EchoServer(const curve::ServerSecurity& security, const std::string& bind = "tcp://127.0.0.1:*") {
    router_.set(zmq::sockopt::linger, 0);
    guard_ = std::make_unique<curve::CurveGuard>(context_, router_, security, "test");
    router_.bind(bind);
    endpoint_ = router_.get(zmq::sockopt::last_endpoint);
    thread_ = std::thread([this] {
      while (!stop_.load()) {
        zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
        if (zmq::poll(&item, 1, std::chrono::milliseconds(20)) == 0) continue;
        std::vector<zmq::message_t> frames;
        if (!zmq::recv_multipart(router_, std::back_inserter(frames))) continue;
        router_.send(frames[0], zmq::send_flags::sndmore);
        router_.send(zmq::buffer("echo:" + frames.back().to_string()), zmq::send_flags::none);
      }
    });
  }
  ~EchoServer() {
    stop_.store(true);
    thread_.join();
  }
  const std::string& endpoint() const { return endpoint_; }
  curve::GuardCounters counters() const { return guard_->counters(); }

 private:
  zmq::context_t context_{1};
  std::unique_ptr<curve::CurveGuard> guard_;
  zmq::socket_t router_{context_, zmq::socket_type::router};
  std::string endpoint_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

const auto kShort = std::chrono::milliseconds(600);

}  // namespace

TEST_CASE("an allowlisted CURVE client gets through", "[security][zap]") {
  const auto server = curve::generate_key_pair(), client = curve::generate_key_pair();
  LogCapture log;
  EchoServer echo(server_security(server, {client}));
  CHECK(round_trip(echo.endpoint(), "ping", client_security(server.public_key, client)) == "echo:ping");
  // The handshake is counted by the socket monitor's thread, which may lag the round trip.
  testwait::wait_until([&] { return echo.counters().accepted > 0; });
  CHECK(echo.counters().accepted == 1);
  CHECK(echo.counters().refused_keys == 0);
}

TEST_CASE("a plaintext client is refused and logged", "[security][zap]") {
  const auto server = curve::generate_key_pair(), client = curve::generate_key_pair();
  LogCapture log;
  EchoServer echo(server_security(server, {client}));
  CHECK_FALSE(round_trip(echo.endpoint(), "ping", {}, kShort));
  // The peer is named when the monitor saw its accept before the handshake broke off; else the
  // refusal names the endpoint ("an unknown peer ... a plaintext client, or a port probe").
  CHECK(log.wait_for_any({{"test: refused 127.0.0.1:", "plaintext"}, {"test: refused an unknown peer", "plaintext"}}));
  CHECK(echo.counters().refused_handshakes >= 1);
  CHECK(echo.counters().accepted == 0);
}

TEST_CASE("refusals of one host for one reason are warned about once per interval", "[security][zap]") {
  const auto server = curve::generate_key_pair(), allowed = curve::generate_key_pair(),
             stranger = curve::generate_key_pair();
  LogCapture log;
  // An interval no machine can outlast in this test (the default is 10 s; the interval's end is
  // tested with time passed in, warn_limiter_test.cpp): exactly one warning.
  auto security = server_security(server, {allowed});
  security.refusal_warning_interval = std::chrono::hours(1);
  EchoServer echo(security);
  // E.g. a host of workers that all hold a key the server does not know.
  for (int i = 0; i < 4; ++i)
    CHECK_FALSE(round_trip(echo.endpoint(), "ping", client_security(server.public_key, stranger),
                           std::chrono::milliseconds(400)));
  // Every refused handshake is counted by the monitor's thread; wait for the count to settle.
  testwait::wait_until([&] { return echo.counters().refused_keys >= 4; }, std::chrono::seconds(30));
  const auto refused = echo.counters().refused_keys;
  CHECK(refused >= 2);  // a loaded machine may not finish every handshake in time
  CHECK(log.count("[warning] test: refused 127.0.0.1: client key " + stranger.public_key) == 1);
  CHECK(log.count("[debug] test: refused 127.0.0.1: client key " + stranger.public_key) == refused - 1);
}

TEST_CASE("a CURVE client whose key is not allowlisted is refused and logged with its key", "[security][zap]") {
  const auto server = curve::generate_key_pair(), allowed = curve::generate_key_pair(),
             stranger = curve::generate_key_pair();
  LogCapture log;
  EchoServer echo(server_security(server, {allowed}));
  CHECK_FALSE(round_trip(echo.endpoint(), "ping", client_security(server.public_key, stranger), kShort));
  CHECK(log.wait_for({"refused 127.0.0.1", stranger.public_key, "not in the allowlist"}));
  CHECK(echo.counters().refused_keys >= 1);
  CHECK(echo.counters().accepted == 0);
  // The allowlisted one still gets through afterwards.
  CHECK(round_trip(echo.endpoint(), "ping", client_security(server.public_key, allowed)) == "echo:ping");
}

TEST_CASE("a client holding the wrong server key is refused and logged", "[security][zap]") {
  const auto server = curve::generate_key_pair(), other = curve::generate_key_pair(),
             client = curve::generate_key_pair();
  LogCapture log;
  EchoServer echo(server_security(server, {client}));
  CHECK_FALSE(round_trip(echo.endpoint(), "ping", client_security(other.public_key, client), kShort));
  CHECK(log.wait_for({"test: refused", "wrong server key"}));
  CHECK(echo.counters().accepted == 0);
}

TEST_CASE("CURVE holds on ipc endpoints too", "[security][zap]") {
  Scratch dir("ipc");
  const auto server = curve::generate_key_pair(), client = curve::generate_key_pair();
  LogCapture log;
  EchoServer echo(server_security(server, {client}), "ipc://" + (dir / "echo").string());
  CHECK(round_trip(echo.endpoint(), "ping", client_security(server.public_key, client)) == "echo:ping");
  CHECK_FALSE(round_trip(echo.endpoint(), "ping", {}, kShort));
  // The peer is named when the monitor saw its accept before the handshake broke off; else the
  // refusal names the endpoint ("an unknown peer ... a plaintext client, or a port probe").
  CHECK(log.wait_for_any(
      {{"refused ipc peer pid " + std::to_string(::getpid()), "plaintext"}, {"refused an unknown peer", "plaintext"}}));
}

TEST_CASE("the guard stops promptly and only one runs per context", "[security][zap]") {
  const auto server = curve::generate_key_pair(), client = curve::generate_key_pair();
  zmq::context_t context;
  zmq::socket_t a(context, zmq::socket_type::router), b(context, zmq::socket_type::router);
  const auto start = std::chrono::steady_clock::now();
  {
    curve::CurveGuard guard(context, a, server_security(server, {client}), "a");
    CHECK_THROWS_WITH(curve::CurveGuard(context, b, server_security(server, {client}), "b"),
                      Catch::Contains("one CurveGuard per ZeroMQ context"));
  }
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::milliseconds(1000));
  // Its endpoint is free again: a new guard can take over in the same context.
  CHECK_NOTHROW(curve::CurveGuard(context, b, server_security(server, {client}), "b"));
}
