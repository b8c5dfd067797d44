// isee replay and isee report from the command line: files written, sizes, byte-identical reports
// of the same run, and clear errors for bad input (the pages themselves are tested in a real
// browser by tests/browser).
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>

#include "tests/cli/run_binary.hpp"

using clitest::run;

namespace {
const std::string kGait = std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json";
std::string temp(const std::string& name) { return "/tmp/isee-view-" + std::to_string(::getpid()) + "-" + name; }
}  // namespace

TEST_CASE("isee replay writes one self-contained page under 3 MB for 10 s of the Aibo", "[cli][view]") {
  const auto out = temp("walk.html");
  const auto o = run("isee", "replay --net " + kGait + " --seconds 10 --seed 1 --out " + out);
  REQUIRE(o.code == 0);
  CHECK_THAT(o.err, Catch::Contains("1251 ticks"));
  const auto page = clitest::slurp(out);
  CHECK(page.size() < 3'000'000);
  CHECK_THAT(page, Catch::StartsWith("<!DOCTYPE html>") && Catch::Contains("id=\"isee-replay-data\"") &&
                       Catch::Contains("\"format\":\"isee.replay\""));
  std::filesystem::remove(out);
}

TEST_CASE("isee replay refuses bad input with a message naming it and writes nothing", "[cli][view]") {
  const auto out = temp("bad.html");
  auto o = run("isee", "replay --net " + kGait + " --seconds 1 --neurons 4,99999 --out " + out);
  CHECK(o.code == 1);
  CHECK_THAT(o.err, Catch::Contains("no neuron 99999"));
  CHECK_FALSE(std::filesystem::exists(out));
  o = run("isee", "replay --net /nonexistent.json --out " + out);
  CHECK(o.code == 1);
  CHECK_THAT(o.err, Catch::Contains("nonexistent.json"));
  o = run("isee", "replay --net " + kGait + " --seconds -1 --out " + out);
  CHECK(o.code == 2);
  o = run("isee", "replay --net " + kGait + " --env ice --out " + out);
  CHECK(o.code == 2);
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("isee report: the same run gives byte-identical pages with every population", "[cli][view]") {
  const auto dir = temp("run");
  std::filesystem::remove_all(dir);
  const auto r = run("isee", "run " + std::string(ISEE_SOURCE_DIR) + "/experiments/demo.yaml --run-dir " + dir +
                                 " --generations 2 --inline --workers 2");
  REQUIRE(r.code == 0);
  CHECK_THAT(r.err, Catch::Contains("see what it evolved: isee report " + dir));  // the last line says how to look
  const auto a = run("isee", "report " + dir + " --out " + dir + "/a.html --seconds 2");
  REQUIRE(a.code == 0);
  const auto b = run("isee", "report " + dir + " --out " + dir + "/b.html --seconds 2");
  REQUIRE(b.code == 0);
  const auto pa = clitest::slurp(dir + "/a.html"), pb = clitest::slurp(dir + "/b.html");
  CHECK(pa == pb);
  CHECK_THAT(pa, Catch::Contains("\"format\":\"isee.report\"") && Catch::Contains("\"name\":\"fore_leg\"") &&
                     Catch::Contains("\"name\":\"hind_leg\"") && Catch::Contains("\"format\":\"isee.replay\"") &&
                     Catch::Contains("finished (budget reached)"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("isee report of a directory without a run says so", "[cli][view]") {
  const auto o = run("isee", "report /tmp --out " + temp("none.html"));
  CHECK(o.code == 1);
  CHECK_THAT(o.err, Catch::Contains("holds no run"));
}

TEST_CASE("isee dashboard refuses an --http that is not HOST:PORT, naming it", "[cli][view]") {
  for (const char* bad : {"nonsense", "127.0.0.1:99999", ":8080", "127.0.0.1:port"}) {
    INFO(bad);
    const auto o = run("isee", std::string("dashboard --server ipc:///tmp/isee-no-such-control --http ") + bad);
    CHECK(o.code == 1);
    CHECK_THAT(o.err, Catch::Contains(std::string("--http '") + bad + "' is not HOST:PORT"));
  }
}
