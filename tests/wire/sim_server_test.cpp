// isee.sim over real ZeroMQ sockets: tcp and ipc, DEALER and REQ clients, bad frames, and the
// `yars serve` process.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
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
  auto expect_malformed = [&] {
    zmq::message_t msg;
    REQUIRE(dealer.recv(msg));
    pb::Reply reply;
    REQUIRE(reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())));
    CHECK(reply.error().code() == pb::MALFORMED);
  };
  dealer.send(zmq::str_buffer("\xff\xfe not protobuf"), zmq::send_flags::none);
  expect_malformed();
  dealer.send(zmq::str_buffer("a"), zmq::send_flags::sndmore);
  dealer.send(zmq::str_buffer("b"), zmq::send_flags::sndmore);
  dealer.send(zmq::str_buffer("c"), zmq::send_flags::none);
  expect_malformed();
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
