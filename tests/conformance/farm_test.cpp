// farm-conformance against broken peers (a fake server answering with another major, a mute
// server, workers that say nothing or die), its command line and its small pure helpers.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "conformance/farm/child_process.hpp"
#include "conformance/farm/ledger_probe.hpp"
#include "proto/farm.pb.h"
#include "tests/conformance/farm_helpers.hpp"
#include "tests/conformance/process.hpp"

using namespace conftest;
using namespace farmtest;
namespace fs = std::filesystem;
namespace fpb = isee::farm::v1;

namespace {

// A broken evolution server: answers every message with a Welcome of major 2.
class FakeServer {
 public:
  FakeServer() {
    router_.set(zmq::sockopt::linger, 0);
    router_.bind("tcp://127.0.0.1:*");
    endpoint_ = router_.get(zmq::sockopt::last_endpoint);
    thread_ = std::thread([this] {
      while (!stop_) {
        zmq::pollitem_t item{router_.handle(), 0, ZMQ_POLLIN, 0};
        if (zmq::poll(&item, 1, std::chrono::milliseconds(20)) == 0) continue;
        std::vector<zmq::message_t> frames;
        (void)zmq::recv_multipart(router_, std::back_inserter(frames));
        fpb::ServerMessage m;
        auto* w = m.mutable_welcome();
        w->set_protocol("isee.farm");
        w->set_major(2);
        w->set_run_id("fake");
        w->set_heartbeat_ms(100);
        w->set_liveness(3);
        router_.send(frames[0], zmq::send_flags::sndmore);
        router_.send(zmq::buffer(m.SerializeAsString()), zmq::send_flags::none);
      }
    });
  }
  ~FakeServer() {
    stop_ = true;
    thread_.join();
  }
  const std::string& endpoint() const { return endpoint_; }

 private:
  zmq::context_t ctx_{1};
  zmq::socket_t router_{ctx_, zmq::socket_type::router};
  std::string endpoint_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

TEST_CASE("a server welcoming with another major fails the suite, naming the cases", "[conformance][farm][broken]") {
  FakeServer server;
  const auto r = run({farm_exe(), "--server", server.endpoint(), "--timeout-ms", "300", "--case", "hello", "--case",
                      "hello.wrong_major", "--case", "hello.any_minor"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("FAIL Required hello: Welcome.major = 2, expected 1\n"));
  CHECK_THAT(r.out, Catch::Contains("FAIL Required hello.wrong_major: Hello isee.farm 2.0 was answered with a Welcome "
                                    "(isee.farm 2.0), expected Error{VERSION_MISMATCH}\n"));
  CHECK_THAT(r.out, Catch::Contains("PASS Required hello.any_minor: "));
  CHECK_THAT(r.out, Catch::EndsWith("1 passed, 2 failed\n"));
}

TEST_CASE("a silent server fails the suite within the timeouts instead of hanging", "[conformance][farm][broken]") {
  zmq::context_t ctx(1);
  zmq::socket_t mute(ctx, zmq::socket_type::router);  // reads nothing, answers nothing
  mute.set(zmq::sockopt::linger, 0);
  mute.bind("tcp://127.0.0.1:*");
  const auto r = run({farm_exe(), "--server", mute.get(zmq::sockopt::last_endpoint), "--timeout-ms", "200", "--case",
                      "hello", "--case", "malformed.bytes"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("FAIL Required hello: Hello isee.farm 1.0 got no reply (neither Welcome nor Error) "
                                    "within 200 ms"));
  CHECK_THAT(r.out, Catch::Contains("FAIL Required malformed.bytes: not run: the server stopped welcoming workers "
                                    "after case hello\n"));
}

TEST_CASE("workers that say nothing or die fail the suite, naming the case", "[conformance][farm][broken]") {
  const auto mute = run({farm_exe(), "--worker", "--timeout-ms", "300", "--case", "hello", "--", "/bin/sleep", "5"});
  INFO(mute.out << mute.err);
  CHECK(mute.exit_code == 1);
  CHECK_THAT(mute.out, Catch::Contains("FAIL Required hello: the worker sent nothing within 300 ms of starting\n"));

  const auto dead = run({farm_exe(), "--worker", "--case", "task.result", "--", "/bin/sh", "-c",
                         "echo cannot reach {endpoint} >&2; exit 3"});
  INFO(dead.out << dead.err);
  CHECK(dead.exit_code == 1);
  CHECK_THAT(dead.out,
             Catch::Contains("FAIL Required task.result: the worker stopped; the worker exited with status 3, "
                             "its last stderr line: cannot reach tcp://127.0.0.1:"));
}

TEST_CASE("farm-conformance command line", "[conformance][farm][cli]") {
  const auto list = run({farm_exe(), "--list"});
  CHECK(list.exit_code == 0);
  CHECK_THAT(list.out, Catch::StartsWith("hello Required: "));
  CHECK_THAT(list.out, Catch::Contains("\nresult.duplicate Required: "));
  const auto wlist = run({farm_exe(), "--list", "--worker"});
  CHECK_THAT(wlist.out, Catch::Contains("\ndeterminism Required: "));
  CHECK_THAT(wlist.out, Catch::Contains("\ncancel.queued Recommended: "));

  const auto unknown = run({farm_exe(), "--server", "tcp://127.0.0.1:1", "--case", "nope"});
  CHECK(unknown.exit_code == 1);
  CHECK_THAT(unknown.err, Catch::Contains("unknown case 'nope'"));
  const auto nothing = run({farm_exe()});
  CHECK(nothing.exit_code == 1);
  CHECK_THAT(nothing.err, Catch::Contains("give --server ENDPOINT or --worker -- COMMAND"));
  const auto no_command = run({farm_exe(), "--worker"});
  CHECK(no_command.exit_code == 1);
  CHECK_THAT(no_command.err, Catch::Contains("--worker needs the worker's command after --"));
  CHECK(run({farm_exe(), "--server", "tcp://127.0.0.1:1", "--worker"}).exit_code == 2);
  CHECK(run({farm_exe(), "--server", "tcp://127.0.0.1:1", "--timeout-ms", "0"}).exit_code == 2);
  const auto help = run({farm_exe(), "--help"});
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--control"));
}

TEST_CASE("ledger counters are read from the STATUS JSON, and {endpoint} is substituted", "[conformance][farm]") {
  const auto ledger = farmconf::parse_ledger(
      R"({"workers": [{"id": "a", "results": 9}], "ledger": {"results": 12, "duplicates": 1, "stale": 3, "reissued": 4, "worker_deaths": 0}})");
  REQUIRE(ledger.has_value());
  CHECK(ledger->results == 12);
  CHECK(ledger->duplicates == 1);
  CHECK(ledger->stale == 3);
  CHECK(ledger->reissued == 4);
  CHECK_FALSE(farmconf::parse_ledger(R"({"workers": []})").has_value());
  CHECK(farmconf::substitute_endpoint({"w", "--server={endpoint}", "{endpoint}{endpoint}"}, "tcp://h:1") ==
        std::vector<std::string>{"w", "--server=tcp://h:1", "tcp://h:1tcp://h:1"});
}
