// Every binary answers --help and --version on stdout with exit 0, takes --log-level, and
// refuses a bad command line with exit 2 and a message on stderr only.
#include <catch2/catch.hpp>

#include "common/version.hpp"
#include "tests/cli/run_binary.hpp"

using clitest::run;

TEST_CASE("every binary answers --help, --version and refuses bad flags", "[cli]") {
  for (const char* bin : {"isee", "evosun", "hinton", "yars"}) {
    INFO(bin);
    const auto help = run(bin, "--help");
    CHECK(help.code == 0);
    CHECK_THAT(help.out, Catch::Contains("--log-level"));
    CHECK_THAT(help.out, Catch::Contains("--version"));
    const auto version = run(bin, "--version");
    CHECK(version.code == 0);
    CHECK_THAT(version.out, Catch::Contains(isee::kVersion));
    const auto bad = run(bin, "--no-such-flag");
    CHECK(bad.code == 2);
    CHECK(bad.out.empty());
    CHECK_FALSE(bad.err.empty());
  }
  // An unknown log level is a command-line error (checked while parsing, before anything runs).
  CHECK(run("isee", "stats /tmp --log-level loud").code == 2);
  CHECK(run("evosun", "--log-level loud").code == 2);
  CHECK(run("hinton", "run-net --net x.json --steps 1 --log-level loud").code == 2);
  const auto yars = run("yars", "describe --robot aibo --log-level loud");
  CHECK(yars.code == 2);
  CHECK_THAT(yars.err, Catch::Contains("loud"));
}

TEST_CASE("subcommands answer --help", "[cli]") {
  CHECK(run("isee", "run --help").code == 0);
  CHECK(run("isee", "resume --help").code == 0);
  CHECK(run("isee", "stats --help").code == 0);
  CHECK(run("hinton", "eval --help").code == 0);
  CHECK(run("hinton", "worker --help").code == 0);
  CHECK(run("yars", "serve --help").code == 0);
  CHECK(run("yars", "episode --help").code == 0);
}

TEST_CASE("evosun without a run to do is a usage error naming what to give", "[cli]") {
  const auto o = run("evosun", "--bind tcp://127.0.0.1:*");
  CHECK(o.code == 1);
  CHECK_THAT(o.err, Catch::Contains("--config") && Catch::Contains("--resume"));
  CHECK(o.out.empty());
}
