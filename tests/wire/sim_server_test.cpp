// isee.sim over real ZeroMQ sockets: tcp and ipc, DEALER and REQ clients, bad frames, and the
// `yars serve` process.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <limits>
#include <zmq.hpp>

#include "tests/wire/sim_fixture.hpp"
#include "yars/wire/sim_client.hpp"

using namespace simtest;
using yars::wire::SimClient;
using yars::wire::SimClientError;

namespace {

// Runs 20 batched ticks of 4 episodes through a client; returns the final observables.
std::vector<std::vector<double>> drive(SimClient& client) {
  const auto n_motors = static_cast<std::size_t>(client.welcome().robot().motors_size());
  pb::Request resets;
  for (int e = 0; e < 4; ++e) add_reset(resets, static_cast<std::uint64_t>(e), static_cast<std::uint64_t>(e + 1));
  client.call(resets);
  std::vector<std::vector<double>> last(4);
  for (std::uint64_t k = 0; k < 20; ++k) {
    pb::Request r;
    for (int e = 0; e < 4; ++e) add_step(r, static_cast<std::uint64_t>(e), k, pattern(n_motors, k, e));
    auto rep = client.call(r);
    for (int e = 0; e < 4; ++e) {
      const auto& o = rep.results(e).observation();
      REQUIRE(o.step() == k + 1);
      last[static_cast<std::size_t>(e)].assign(o.observables().begin(), o.observables().end());
    }
  }
  return last;
}

}  // namespace

TEST_CASE("a DEALER client over tcp says hello and steps a batch", "[wire][sim][zmq]") {
  ServerThread server;
  CHECK_THAT(server.endpoint(), Catch::StartsWith("tcp://127.0.0.1:"));
  SimClient client(server.endpoint());
  CHECK(client.welcome().robot().robot() == "aibo");
  const auto tcp = drive(client);

  yars::wire::ServerOptions ipc_options;
  const auto path = std::filesystem::temp_directory_path() / ("yars-test-" + std::to_string(::getpid()));
  ipc_options.bind = "ipc://" + path.string();
  ipc_options.threads = 2;
  ServerThread ipc_server(ipc_options);
  SimClient ipc_client(ipc_server.endpoint());
  CHECK(drive(ipc_client) == tcp);  // transport and thread count change nothing
}

TEST_CASE("the client reports a refused hello with the simulator's reason", "[wire][sim][zmq]") {
  ServerThread server;
  zmq::context_t ctx;
  zmq::socket_t dealer(ctx, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  dealer.connect(server.endpoint());
  dealer.send(zmq::buffer(hello_request(3).SerializeAsString()), zmq::send_flags::none);
  zmq::message_t msg;
  REQUIRE(dealer.recv(msg));
  pb::Reply reply;
  REQUIRE(reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())));
  CHECK(reply.error().code() == pb::VERSION_MISMATCH);
}

TEST_CASE("a REQ client is answered with the REQ envelope", "[wire][sim][zmq]") {
  ServerThread server;
  zmq::context_t ctx;
  zmq::socket_t req(ctx, zmq::socket_type::req);
  req.set(zmq::sockopt::linger, 0);
  req.connect(server.endpoint());
  req.send(zmq::buffer(hello_request().SerializeAsString()), zmq::send_flags::none);
  zmq::message_t msg;
  REQUIRE(req.recv(msg));
  pb::Reply reply;
  REQUIRE(reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())));
  CHECK(reply.has_welcome());
}

TEST_CASE("garbage and wrong frame layouts get MALFORMED and the server keeps serving", "[wire][sim][zmq]") {
  ServerThread server;
  zmq::context_t ctx;
  zmq::socket_t dealer(ctx, zmq::socket_type::dealer);
  dealer.set(zmq::sockopt::linger, 0);
  dealer.connect(server.endpoint());
  auto expect_malformed = [&](const std::string& text) {
    zmq::message_t msg;
    REQUIRE(dealer.recv(msg));
    pb::Reply reply;
    REQUIRE(reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())));
    CHECK(reply.error().code() == pb::MALFORMED);
    CHECK_THAT(reply.error().text(), Catch::Contains(text));
  };
  dealer.send(zmq::str_buffer("\xff\xfe not protobuf"), zmq::send_flags::none);
  expect_malformed("not a parsable");
  dealer.send(zmq::str_buffer("a"), zmq::send_flags::sndmore);
  dealer.send(zmq::str_buffer("b"), zmq::send_flags::sndmore);
  dealer.send(zmq::str_buffer("c"), zmq::send_flags::none);
  expect_malformed("got 3 frames");
  SimClient client(server.endpoint());
  CHECK(client.welcome().has_robot());
}

TEST_CASE("an oversized message drops only that connection", "[wire][sim][zmq]") {
  yars::wire::ServerOptions options;
  options.max_message_bytes = 4096;
  ServerThread server(options);
  {
    zmq::context_t ctx;
    zmq::socket_t dealer(ctx, zmq::socket_type::dealer);
    dealer.set(zmq::sockopt::linger, 0);
    dealer.connect(server.endpoint());
    dealer.send(zmq::buffer(std::string(100000, 'x')), zmq::send_flags::none);
    zmq::pollitem_t item{dealer.handle(), 0, ZMQ_POLLIN, 0};
    CHECK(zmq::poll(&item, 1, std::chrono::milliseconds(300)) == 0);
  }
  SimClient client(server.endpoint());
  CHECK(client.welcome().has_robot());
}

TEST_CASE("the client times out against a silent endpoint", "[wire][sim][zmq]") {
  zmq::context_t ctx;
  zmq::socket_t silent(ctx, zmq::socket_type::router);
  silent.set(zmq::sockopt::linger, 0);
  silent.bind("tcp://127.0.0.1:*");
  const auto ep = silent.get(zmq::sockopt::last_endpoint);
  CHECK_THROWS_AS(SimClient(ep, std::chrono::milliseconds(200)), SimClientError);
}

TEST_CASE("`yars serve` announces its endpoint, serves, and stops on SIGTERM", "[wire][sim][process]") {
  int out[2];
  REQUIRE(::pipe(out) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(out[1], 1);
    ::close(out[0]);
    const std::string exe = std::string(ISEE_BIN_DIR) + "/yars";
    ::execl(exe.c_str(), exe.c_str(), "serve", "--bind", "tcp://127.0.0.1:*", "--log-level", "warn",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  FILE* f = ::fdopen(out[0], "r");
  char line[256] = {0};
  REQUIRE(std::fgets(line, sizeof line, f) != nullptr);
  std::string announced(line);
  REQUIRE_THAT(announced, Catch::StartsWith("endpoint tcp://127.0.0.1:"));
  const std::string endpoint = announced.substr(9, announced.find_last_not_of("\n") - 8);
  {
    SimClient client(endpoint);
    CHECK(drive(client).size() == 4);
  }
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::fclose(f);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("every per-command and request error comes back over a real socket", "[wire][sim][zmq]") {
  yars::wire::ServerOptions options;
  options.limits.max_episodes = 2;
  options.limits.max_commands = 8;
  ServerThread server(options);
  SimClient client(server.endpoint());
  const auto n = static_cast<std::size_t>(client.welcome().robot().motors_size());
  const std::vector<double> zeros(n, 0.0);
  auto code_of = [&](pb::Request r) {
    const auto reply = client.call(r);
    REQUIRE(reply.results_size() >= 1);
    const auto& last = reply.results(reply.results_size() - 1);
    return last.has_error() ? last.error().code() : pb::ERROR_CODE_UNSPECIFIED;
  };
  pb::Request reset;
  add_reset(reset, 1, 1, 2);
  client.call(reset);

  pb::Request unknown;
  add_step(unknown, 42, 0, zeros);
  CHECK(code_of(unknown) == pb::UNKNOWN_EPISODE);
  pb::Request count;
  add_step(count, 1, 0, {0.0});
  CHECK(code_of(count) == pb::BAD_MOTOR_COUNT);
  auto nan = zeros;
  nan[0] = std::numeric_limits<double>::infinity();
  pb::Request nonfinite;
  add_step(nonfinite, 1, 0, nan);
  CHECK(code_of(nonfinite) == pb::NON_FINITE);
  pb::Request mismatch;
  add_step(mismatch, 1, 7, zeros);
  CHECK(code_of(mismatch) == pb::STEP_MISMATCH);
  pb::Request two;
  add_step(two, 1, 0, zeros);
  add_step(two, 1, 1, zeros);
  add_step(two, 1, 2, zeros);  // max_steps 2: done after the second
  CHECK(code_of(two) == pb::EPISODE_DONE);
  pb::Request bad_param;
  add_reset(bad_param, 2, 1);
  bad_param.mutable_commands(0)->mutable_reset()->set_substeps(5000);
  CHECK(code_of(bad_param) == pb::BAD_PARAMETER);
  pb::Request many;
  add_reset(many, 2, 1);
  add_reset(many, 3, 1);
  CHECK(code_of(many) == pb::TOO_MANY_EPISODES);
  pb::Request empty;
  empty.add_commands();
  CHECK(code_of(empty) == pb::MALFORMED);

  // Request-level errors arrive as Reply.error; the client reports them as SimClientError.
  pb::Request too_many;
  for (int i = 0; i < 9; ++i) add_step(too_many, 1, 0, zeros);
  CHECK_THROWS_WITH(client.call(too_many), Catch::Contains("TOO_MANY_COMMANDS"));
  zmq::context_t ctx;
  zmq::socket_t fresh(ctx, zmq::socket_type::dealer);
  fresh.set(zmq::sockopt::linger, 0);
  fresh.connect(server.endpoint());
  fresh.send(zmq::buffer(reset.SerializeAsString()), zmq::send_flags::none);
  zmq::message_t msg;
  REQUIRE(fresh.recv(msg));
  pb::Reply reply;
  REQUIRE(reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())));
  CHECK(reply.error().code() == pb::NO_HELLO);
  // After all of it the server still serves the first client.
  pb::Request ok;
  add_reset(ok, 1, 5);
  CHECK(client.call(ok).results(0).has_observation());
}

TEST_CASE("real-time mode paces ticks to the control period", "[wire][sim][zmq]") {
  yars::wire::ServerOptions options;
  options.realtime = true;
  ServerThread server(options);
  SimClient client(server.endpoint());
  const auto n = static_cast<std::size_t>(client.welcome().robot().motors_size());
  pb::Request reset;
  add_reset(reset, 1, 1);
  client.call(reset);
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 0; k < 25; ++k) {
    pb::Request r;
    add_step(r, 1, k, std::vector<double>(n, 0.0));
    client.call(r);
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // 25 ticks of 8 ms cannot be answered sooner than 0.2 s of wall time (no upper bound: shared machine).
  CHECK(elapsed >= 25 * 0.008 * 0.95);
}
