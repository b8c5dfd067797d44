// The local farm's worker processes (isee run, isee tune): what each gets on its command line,
// above all how many batches it keeps in flight on its simulator.
#include <catch2/catch.hpp>

#include <algorithm>
#include <thread>

#include "isee/launch/local_workers.hpp"

using isee::launch::local_in_flight;
using isee::launch::local_worker_children;
using isee::launch::LocalWorkers;

namespace {

// The value after `flag` in `argv`, empty if the flag is not there.
std::string value_of(const std::vector<std::string>& argv, const std::string& flag) {
  const auto it = std::find(argv.begin(), argv.end(), flag);
  return it == argv.end() || it + 1 == argv.end() ? "" : *(it + 1);
}

LocalWorkers two_workers() {
  LocalWorkers w;
  w.server = "tcp://127.0.0.1:5555";
  w.robot = "aibo";
  w.workers = 2;
  w.id_prefix = "run";
  w.sockets = "/tmp/isee-sockets";
  return w;
}

}  // namespace

TEST_CASE("workers that fill the cores step in lockstep, fewer keep batches in flight", "[launch]") {
  CHECK(local_in_flight(1, 2) == hinton::kDefaultInFlight);  // the second core runs hinton beside yars
  CHECK(local_in_flight(2, 2) == 1);
  CHECK(local_in_flight(3, 2) == 1);
  CHECK(local_in_flight(1, 1) == 1);
  CHECK(local_in_flight(3, 8) == hinton::kDefaultInFlight);
  CHECK(local_in_flight(2, 0) == hinton::kDefaultInFlight);  // cores unknown: hinton's default
}

TEST_CASE("a local worker steps yars inside itself, on one thread", "[launch]") {
  const auto children = local_worker_children(two_workers(), 2);
  REQUIRE(children.size() == 2);
  for (unsigned i = 0; i < 2; ++i) {
    const auto& hinton = children[i].argv;
    CHECK(children[i].name == "hinton-" + std::to_string(i));
    CHECK(value_of(hinton, "--server") == "tcp://127.0.0.1:5555");
    CHECK(value_of(hinton, "--id") == "run/w" + std::to_string(i));
    CHECK(value_of(hinton, "--robot") == "aibo");
    CHECK(value_of(hinton, "--threads") == "1");
    CHECK(value_of(hinton, "--sim").empty());
    CHECK(value_of(hinton, "--in-flight").empty());
    CHECK(children[i].restart);
  }
}

TEST_CASE("with simulator processes each local worker is a simulator and a hinton worker connected to it", "[launch]") {
  auto w = two_workers();
  w.simulator_processes = true;
  const auto children = local_worker_children(w, 2);
  REQUIRE(children.size() == 4);
  CHECK(children[0].name == "yars-0");
  CHECK(children[1].name == "hinton-0");
  CHECK(children[2].name == "yars-1");
  CHECK(children[3].name == "hinton-1");
  for (std::size_t i = 0; i < 4; i += 2) {
    const auto& yars = children[i].argv;
    const auto& hinton = children[i + 1].argv;
    CHECK(value_of(yars, "--bind") == "ipc:///tmp/isee-sockets/yars-" + std::to_string(i / 2));
    CHECK(value_of(yars, "--robot") == "aibo");
    CHECK(value_of(hinton, "--sim") == value_of(yars, "--bind"));
    CHECK(value_of(hinton, "--server") == "tcp://127.0.0.1:5555");
    CHECK(value_of(hinton, "--id") == "run/w" + std::to_string(i / 2));
    CHECK(value_of(hinton, "--capacity") == std::to_string(hinton::wire::kDefaultCapacity));
    CHECK(children[i].announces_endpoint);
    CHECK_FALSE(children[i + 1].announces_endpoint);
  }
}

TEST_CASE("the batches in flight follow the cores unless the user sets them", "[launch]") {
  auto w = two_workers();
  w.simulator_processes = true;
  CHECK(value_of(local_worker_children(w, 2)[1].argv, "--in-flight") == "1");
  CHECK(value_of(local_worker_children(w, 4)[1].argv, "--in-flight") == std::to_string(hinton::kDefaultInFlight));
  w.in_flight = 3;
  for (unsigned cores : {0u, 2u, 4u}) {
    const auto children = local_worker_children(w, cores);
    CHECK(value_of(children[1].argv, "--in-flight") == "3");
    CHECK(value_of(children[3].argv, "--in-flight") == "3");
  }
}

TEST_CASE("a secure local farm gives its simulators and workers their CURVE keys", "[launch]") {
  auto w = two_workers();
  w.keys = "/keys";
  const auto inside = local_worker_children(w, 2);
  CHECK(value_of(inside[0].argv, "--curve-secret") == "/keys/hinton.key");
  CHECK(value_of(inside[0].argv, "--server-key") == "/keys/evosun.pub");
  CHECK(value_of(inside[0].argv, "--sim-key").empty());  // no simulator to reach
  w.simulator_processes = true;
  const auto children = local_worker_children(w, 2);
  CHECK(value_of(children[0].argv, "--curve-secret") == "/keys/yars.key");
  CHECK(value_of(children[0].argv, "--curve-allow") == "/keys/hinton.pub");
  CHECK(value_of(children[1].argv, "--curve-secret") == "/keys/hinton.key");
  CHECK(value_of(children[1].argv, "--sim-key") == "/keys/yars.pub");
  CHECK(value_of(children[1].argv, "--server-key") == "/keys/evosun.pub");
  w.keys.clear();
  CHECK(value_of(local_worker_children(w, 2)[1].argv, "--curve-secret").empty());
}

TEST_CASE("the usable cores are those this process may run on", "[launch]") {
  const unsigned cores = isee::launch::usable_cores();
  CHECK(cores >= 1);
  const unsigned machine = std::thread::hardware_concurrency();
  if (machine > 0) CHECK(cores <= machine);
}
