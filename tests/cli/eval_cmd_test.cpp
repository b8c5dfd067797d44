// `hinton eval`: one network in closed loop with yars, in process or over isee.sim, JSON result
// and per-tick trace.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <thread>

#include "tests/cli/run_binary.hpp"
#include "tests/wait_until.hpp"

using clitest::run;

namespace {
const std::string kNet = std::string(ISEE_SOURCE_DIR) + "/examples/networks/rf_reflex.json";
}

TEST_CASE("hinton eval prints the result as JSON, deterministically", "[cli][eval]") {
  const auto a = run("hinton", "eval --net " + kNet + " --steps 200 --seed 3 --json");
  REQUIRE(a.code == 0);
  CHECK_THAT(a.out, Catch::StartsWith("{\"fitness\": "));
  CHECK_THAT(a.out, Catch::Contains("\"status\": \"ok\"") && Catch::Contains("\"ticks\": 200") &&
                        Catch::Contains("\"terms\": {\"signed_square_sum(x)\": "));
  const auto b = run("hinton", "eval --net " + kNet + " --steps 200 --seed 3 --json");
  // Everything but the wall time is identical.
  auto strip = [](std::string s) { return s.substr(0, s.find("\"wall_time_s\"")); };
  CHECK(strip(a.out) == strip(b.out));
  const auto other = run("hinton", "eval --net " + kNet + " --steps 200 --seed 4 --json");
  CHECK(strip(other.out) != strip(a.out));  // the seed reaches the sensor noise
}

TEST_CASE("hinton eval --trace writes one row per tick with the documented columns", "[cli][eval]") {
  const std::string trace = "/tmp/isee-trace-" + std::to_string(::getpid()) + ".csv";
  const auto o = run("hinton", "eval --net " + kNet + " --steps 50 --trace " + trace +
                                   " --fitness signed_square_sum:x:1,direction_changes:*.cmd:-0.5:0.01");
  REQUIRE(o.code == 0);
  CHECK_THAT(o.out, Catch::Contains("direction_changes(*.cmd)"));
  const auto text = clitest::slurp(trace);
  std::remove(trace.c_str());
  CHECK_THAT(text, Catch::StartsWith("step,t,x,y,z,roll,pitch,yaw,rf1.angle,"));
  const auto header = text.substr(0, text.find('\n'));
  CHECK_THAT(header, Catch::Contains("rf1.cmd") && Catch::Contains("rf.paw_force") && Catch::Contains(",n0"));
  std::size_t rows = 0;
  for (char c : text) rows += c == '\n';
  CHECK(rows == 1 + 51);  // header, observations 0..50
}

TEST_CASE("hinton eval errors: unbound channel, bad fitness, missing file", "[cli][eval]") {
  const std::string net = "/tmp/isee-unbound-" + std::to_string(::getpid()) + ".json";
  {
    std::FILE* f = std::fopen(net.c_str(), "w");
    std::fputs("{\"neurons\": [{\"id\": 1, \"role\": \"OUTPUT\", \"name\": \"tail.cmd\"}], \"synapses\": []}", f);
    std::fclose(f);
  }
  const auto unbound = run("hinton", "eval --net " + net + " --steps 10");
  std::remove(net.c_str());
  CHECK(unbound.code == 1);
  CHECK_THAT(unbound.err, Catch::Contains("tail.cmd"));
  CHECK(unbound.out.empty());
  const auto fitness = run("hinton", "eval --net " + kNet + " --steps 10 --fitness speed");
  CHECK(fitness.code == 1);
  CHECK_THAT(fitness.err, Catch::Contains("speed"));
  const auto channel = run("hinton", "eval --net " + kNet + " --steps 10 --fitness sum:nope");
  CHECK(channel.code == 1);
  CHECK_THAT(channel.err, Catch::Contains("nope"));
  CHECK(run("hinton", "eval --net /no/such.json --steps 10").code == 1);
  CHECK(run("hinton", "eval --steps 10").code == 2);
}

TEST_CASE("hinton eval against yars serve equals the in-process evaluation", "[cli][eval]") {
  // Start a simulator, read its endpoint, evaluate through it.
  const std::string base = "/tmp/isee-serve-" + std::to_string(::getpid());
  const std::string cmd = std::string(ISEE_BIN_DIR) + "/yars serve --bind tcp://127.0.0.1:* --log-level warn > " +
                          base + ".ep 2>&1 & echo $! > " + base + ".pid";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::string ep;
  testwait::wait_until([&] {  // the simulator announces its endpoint once bound
    const auto text = clitest::slurp(base + ".ep");
    if (text.rfind("endpoint ", 0) == 0 && text.find('\n') != std::string::npos)
      ep = text.substr(9, text.find('\n') - 9);
    return !ep.empty();
  });
  REQUIRE_FALSE(ep.empty());
  const auto remote = run("hinton", "eval --net " + kNet + " --steps 150 --seed 9 --json --sim " + ep);
  const auto local = run("hinton", "eval --net " + kNet + " --steps 150 --seed 9 --json");
  const int pid = std::stoi(clitest::slurp(base + ".pid"));
  ::kill(pid, SIGTERM);
  std::remove((base + ".ep").c_str());
  std::remove((base + ".pid").c_str());
  REQUIRE(remote.code == 0);
  auto strip = [](std::string s) { return s.substr(0, s.find("\"wall_time_s\"")); };
  CHECK(strip(remote.out) == strip(local.out));
}
