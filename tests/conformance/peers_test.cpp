// yars-conformance as a process against real simulators (yars serve, the Python example) and
// against deliberately broken peers, plus its command line.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <chrono>

#include "tests/conformance/fake_peer.hpp"
#include "tests/conformance/process.hpp"

using namespace conftest;

namespace {

std::size_t count_lines_starting(const std::string& text, const std::string& prefix) {
  std::size_t n = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const auto end = text.find('\n', pos);
    if (text.compare(pos, prefix.size(), prefix) == 0) ++n;
    pos = end == std::string::npos ? text.size() : end + 1;
  }
  return n;
}

std::size_t case_count() { return count_lines_starting(run({conformance_exe(), "--list"}).out, ""); }

std::vector<std::string> python_sim(bool pregenerated) {
  std::vector<std::string> argv{"/usr/bin/python3", std::string(ISEE_SOURCE_DIR) + "/examples/python_sim/sim.py",
                                "--bind",           "tcp://127.0.0.1:*",
                                "--log-level",      "warning"};
  if (pregenerated) argv.insert(argv.end(), {"--pb2-dir", CONFORMANCE_PB2_DIR});
  return argv;
}

}  // namespace

TEST_CASE("every case passes against `yars serve`", "[conformance][yars][process]") {
  // A small episode limit makes error.too_many_episodes cheap enough to run instead of skip.
  ServerProcess yars({std::string(ISEE_BIN_DIR) + "/yars", "serve", "--bind", "tcp://127.0.0.1:*", "--max-episodes",
                      "16", "--log-level", "error"});
  const auto r = run({conformance_exe(), "--endpoint", yars.endpoint()});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  const auto n = case_count();
  CHECK(n >= 25);
  CHECK(count_lines_starting(r.out, "PASS ") == n);
  const std::string summary = std::to_string(n) + " passed, 0 failed\n";  // no ", K skipped": nothing skipped
  CHECK_THAT(r.out, Catch::EndsWith(summary));
  const int status = yars.stop();
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));  // still healthy after the whole suite
}

TEST_CASE("every case passes against the Python example simulator", "[conformance][python][process]") {
  ServerProcess sim(python_sim(true));
  const auto r = run({conformance_exe(), "--endpoint", sim.endpoint()});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(count_lines_starting(r.out, "FAIL Required") == 0);
  CHECK(count_lines_starting(r.out, "PASS ") == case_count());
  const int status = sim.stop();
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
}

TEST_CASE("the Python simulator generates its protobuf module at startup when none is given",
          "[conformance][python][process]") {
  ServerProcess sim(python_sim(false));
  const auto r =
      run({conformance_exe(), "--endpoint", sim.endpoint(), "--case", "hello", "--case", "describe", "--json"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("{\"endpoint\": \"" + sim.endpoint() + "\", \"passed\": 2, \"failed\": 0"));
  CHECK_THAT(r.out, Catch::Contains("\"name\": \"describe\", \"level\": \"Required\", \"outcome\": \"PASS\""));
  CHECK_THAT(r.out, Catch::Contains("robot 'crank-slider'"));
}

TEST_CASE("a peer answering Hello with another major fails the suite, naming the case", "[conformance][broken]") {
  FakePeer peer([](const pb::Request& r) -> std::optional<pb::Reply> {
    if (r.has_hello()) return valid_welcome(2);
    pb::Reply refusal;
    refusal.mutable_error()->set_code(pb::NO_HELLO);
    refusal.mutable_error()->set_text("say hello");
    return refusal;
  });
  const auto r = run({conformance_exe(), "--endpoint", peer.endpoint(), "--timeout-ms", "300"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("FAIL Required hello: Welcome.major = 2, expected 1\n"));
  CHECK_THAT(r.out, Catch::Contains("FAIL Required hello.wrong_major: Hello isee.sim 7.0 got a Welcome instead of a "
                                    "VERSION_MISMATCH Reply.error"));
}

TEST_CASE("a peer that answers only Hello fails every episode case within the timeouts", "[conformance][broken]") {
  FakePeer peer([](const pb::Request& r) -> std::optional<pb::Reply> {
    if (r.has_hello() && r.hello().major() == 1 && r.hello().protocol() == "isee.sim") return valid_welcome();
    return std::nullopt;  // never answers a refusal, a Reset, a Step or a Close
  });
  const auto start = std::chrono::steady_clock::now();
  const auto r = run({conformance_exe(), "--endpoint", peer.endpoint(), "--timeout-ms",
                      "300"});  // 100 ms lost Hellos on a loaded machine
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("PASS Required hello: "));
  CHECK_THAT(r.out, Catch::Contains("PASS Required describe: "));
  CHECK_THAT(r.out, Catch::Contains("FAIL Required hello.wrong_major: no reply within 300 ms\n"));
  CHECK_THAT(r.out, Catch::Contains("FAIL Required reset: no reply within 300 ms\n"));
  CHECK_THAT(r.out, Catch::Contains("FAIL Required error.malformed_payload: no reply within 300 ms\n"));
  CHECK(seconds < 30.0);
}

TEST_CASE("yars-conformance command line", "[conformance][cli]") {
  const auto list = run({conformance_exe(), "--list"});
  CHECK(list.exit_code == 0);
  CHECK_THAT(list.out, Catch::StartsWith("hello Required: "));
  CHECK_THAT(list.out, Catch::Contains("\ndeterminism.seed Recommended: "));

  const auto unknown = run({conformance_exe(), "--endpoint", "tcp://127.0.0.1:1", "--case", "nope"});
  CHECK(unknown.exit_code == 1);
  CHECK_THAT(unknown.err, Catch::Contains("unknown case 'nope'"));

  const auto no_endpoint = run({conformance_exe()});
  CHECK(no_endpoint.exit_code == 1);
  CHECK_THAT(no_endpoint.err, Catch::Contains("--endpoint is required"));

  const auto bad_timeout = run({conformance_exe(), "--endpoint", "tcp://127.0.0.1:1", "--timeout-ms", "0"});
  CHECK(bad_timeout.exit_code == 2);

  const auto help = run({conformance_exe(), "--help"});
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--endpoint"));
  CHECK_THAT(help.out, Catch::Contains("--log-level"));
  const auto version = run({conformance_exe(), "--version"});
  CHECK(version.exit_code == 0);
  CHECK_THAT(version.out, Catch::StartsWith("yars-conformance "));
}
