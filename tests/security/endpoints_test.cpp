// The two secured endpoints, evosun's farm ROUTER and yars's isee.sim ROUTER: an allowlisted
// client completes Hello/Welcome; plaintext clients, unknown keys and the wrong server key get
// nothing and are logged; message limits drop an oversized peer while others are served.
#include <catch2/catch.hpp>

#include <atomic>

#include "common/app.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "hinton/wire/eval_codec.hpp"
#include "tests/security/security_fixture.hpp"
#include "tests/wire/sim_fixture.hpp"
#include "yars/wire/sim_client.hpp"

using namespace sectest;
namespace fpb = isee::farm::v1;

namespace {

const auto kShort = std::chrono::milliseconds(600);

// A FarmEvaluator serving Hellos and heartbeats on its own thread.
class FarmThread {
 public:
  explicit FarmThread(evosun::FarmOptions options) {
    options.bind = "tcp://127.0.0.1:*";
    options.robot = "point";
    options.run_id = "secure";
    farm_ = std::make_unique<evosun::FarmEvaluator>(options, hinton::EvalSpec{});
    thread_ = std::thread([this] {
      while (!stop_.load()) farm_->serve_idle(std::chrono::milliseconds(20));
    });
  }
  ~FarmThread() {
    stop_.store(true);
    thread_.join();
  }
  const std::string& endpoint() const { return farm_->endpoint(); }

 private:
  std::unique_ptr<evosun::FarmEvaluator> farm_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// A serialised WorkerMessage{hello} of exactly `bytes` bytes (the worker id pads it), or a plain
// one when bytes is 0.
std::string farm_hello(std::size_t bytes = 0) {
  fpb::WorkerMessage m;
  *m.mutable_hello() = hinton::wire::make_farm_hello("w", 1, "point");
  if (bytes == 0) return m.SerializeAsString();
  std::size_t id = bytes;
  for (int i = 0; i < 8 && m.ByteSizeLong() != bytes; ++i) {
    id = id + bytes - m.ByteSizeLong();
    m.mutable_hello()->set_worker_id(std::string(id, 'w'));
  }
  REQUIRE(m.ByteSizeLong() == bytes);
  return m.SerializeAsString();
}

bool is_welcome(const std::optional<std::string>& reply) {
  fpb::ServerMessage m;
  return reply && m.ParseFromString(*reply) && m.has_welcome();
}

// A serialised isee.sim Request{hello} of exactly `bytes` bytes (the peer name pads it).
std::string sim_hello(std::size_t bytes) {
  auto r = simtest::hello_request();
  for (int i = 0; i < 8 && r.ByteSizeLong() != bytes; ++i)
    r.mutable_hello()->set_peer(std::string(r.hello().peer().size() + bytes - r.ByteSizeLong(), 'p'));
  REQUIRE(r.ByteSizeLong() == bytes);
  return r.SerializeAsString();
}

bool is_sim_welcome(const std::optional<std::string>& reply) {
  isee::sim::v1::Reply r;
  return reply && r.ParseFromString(*reply) && r.has_welcome();
}

struct Keys {
  curve::KeyPair server = curve::generate_key_pair(), client = curve::generate_key_pair(),
                 stranger = curve::generate_key_pair(), other_server = curve::generate_key_pair();
  curve::ClientSecurity allowed() const { return client_security(server.public_key, client); }
};

}  // namespace

TEST_CASE("secure farm endpoint: Welcome for an allowlisted worker, nothing for the rest", "[security][farm]") {
  const Keys k;
  LogCapture log;
  evosun::FarmOptions o;
  o.security = server_security(k.server, {k.client});
  FarmThread farm(o);
  CHECK(is_welcome(round_trip(farm.endpoint(), farm_hello(), k.allowed())));
  CHECK_FALSE(round_trip(farm.endpoint(), farm_hello(), {}, kShort));
  // The peer is named when the monitor saw its accept before the handshake broke off; else the
  // refusal names the endpoint ("an unknown peer ... a plaintext client, or a port probe").
  CHECK(log.wait_for_any({{"farm: refused 127.0.0.1:", "plaintext"}, {"farm: refused an unknown peer", "plaintext"}}));
  CHECK_FALSE(round_trip(farm.endpoint(), farm_hello(), client_security(k.server.public_key, k.stranger), kShort));
  CHECK(log.wait_for({"farm: refused 127.0.0.1", k.stranger.public_key, "not in the allowlist"}));
  CHECK_FALSE(round_trip(farm.endpoint(), farm_hello(), client_security(k.other_server.public_key, k.client), kShort));
  CHECK(log.wait_for({"farm: refused", "wrong server key"}));
  CHECK(is_welcome(round_trip(farm.endpoint(), farm_hello(), k.allowed())));  // still serving
}

TEST_CASE("plaintext farm endpoint stays as it was", "[security][farm]") {
  FarmThread farm(evosun::FarmOptions{});
  CHECK(is_welcome(round_trip(farm.endpoint(), farm_hello())));
}

TEST_CASE("secure sim endpoint: the client library with keys, refusals without", "[security][sim]") {
  const Keys k;
  LogCapture log;
  yars::wire::ServerOptions o;
  o.security = server_security(k.server, {k.client});
  simtest::ServerThread sim(o);
  yars::wire::SimClient client(sim.endpoint(), std::chrono::seconds(5), "secure", k.allowed());
  CHECK(client.welcome().has_robot());
  using yars::wire::SimClient;
  CHECK_THROWS_AS(SimClient(sim.endpoint(), kShort), yars::wire::SimClientError);
  // The peer is named when the monitor saw its accept before the handshake broke off; else the
  // refusal names the endpoint ("an unknown peer ... a plaintext client, or a port probe").
  CHECK(log.wait_for_any({{"sim: refused 127.0.0.1:", "plaintext"}, {"sim: refused an unknown peer", "plaintext"}}));
  CHECK_THROWS_AS(SimClient(sim.endpoint(), kShort, "x", client_security(k.server.public_key, k.stranger)),
                  yars::wire::SimClientError);
  CHECK(log.wait_for({"sim: refused 127.0.0.1", k.stranger.public_key}));
  CHECK_THROWS_AS(SimClient(sim.endpoint(), kShort, "x", client_security(k.other_server.public_key, k.client)),
                  yars::wire::SimClientError);
  CHECK(log.wait_for({"sim: refused", "wrong server key"}));
}

TEST_CASE("a CURVE endpoint refuses a message limit below the handshake", "[security][limits]") {
  const Keys k;
  evosun::FarmOptions farm;
  farm.security = server_security(k.server, {k.client});
  farm.max_message_bytes = 512;
  CHECK_THROWS_WITH(evosun::FarmEvaluator(farm, hinton::EvalSpec{}),
                    Catch::Contains("512 bytes") && Catch::Contains("handshake"));
  yars::wire::ServerOptions sim;
  sim.bind = "tcp://127.0.0.1:*";
  sim.security = farm.security;
  sim.max_message_bytes = 512;
  CHECK_THROWS_AS(yars::wire::SimServer(simtest::aibo(), sim), isee::InputError);
  sim.security = {};  // plaintext survives small limits
  CHECK_NOTHROW(yars::wire::SimServer(simtest::aibo(), sim));
}

// With CURVE the limit counts the encrypted frame: a message plus kCurveOverhead bytes (the
// MESSAGE command name, nonce, authenticator and flags).
constexpr std::size_t kCurveOverhead = 33;

TEST_CASE("farm limit: over it the worker is dropped, others and messages just under are served",
          "[security][limits]") {
  const Keys k;
  for (const bool secure : {false, true}) {
    INFO((secure ? "CURVE" : "plaintext"));
    evosun::FarmOptions o;
    o.max_message_bytes = 4096;
    if (secure) o.security = server_security(k.server, {k.client});
    const curve::ClientSecurity sec = secure ? k.allowed() : curve::ClientSecurity{};
    const std::size_t fits = 4096 - (secure ? kCurveOverhead : 0);
    FarmThread farm(o);
    CHECK_FALSE(round_trip(farm.endpoint(), farm_hello(fits + 1), sec, kShort));
    CHECK(is_welcome(round_trip(farm.endpoint(), farm_hello(fits), sec)));
    CHECK_FALSE(round_trip(farm.endpoint(), farm_hello(100000), sec, kShort));
    CHECK(is_welcome(round_trip(farm.endpoint(), farm_hello(), sec)));
  }
}

TEST_CASE("sim limit: over it the client is dropped, others and messages just under are served", "[security][limits]") {
  const Keys k;
  for (const bool secure : {false, true}) {
    INFO((secure ? "CURVE" : "plaintext"));
    yars::wire::ServerOptions o;
    o.max_message_bytes = 4096;
    if (secure) o.security = server_security(k.server, {k.client});
    const curve::ClientSecurity sec = secure ? k.allowed() : curve::ClientSecurity{};
    const std::size_t fits = 4096 - (secure ? kCurveOverhead : 0);
    simtest::ServerThread sim(o);
    CHECK_FALSE(round_trip(sim.endpoint(), sim_hello(fits + 1), sec, kShort));
    CHECK(is_sim_welcome(round_trip(sim.endpoint(), sim_hello(fits), sec)));
    CHECK(is_sim_welcome(round_trip(sim.endpoint(), sim_hello(200), sec)));
  }
}
