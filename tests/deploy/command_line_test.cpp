// Every command line in the compose file and the Kubernetes base is one the built programs accept:
// only options they list in --help, with values their parsers take. isee-evosun's command lines
// are checked as the evosun command lines it execs, for a new run and for a resumed one.
#include <catch2/catch.hpp>

#include <set>

#include "tests/deploy/daemon_cli.hpp"
#include "tests/deploy/deploy_model.hpp"

using namespace deploytest;

namespace {

void check_programs_accept(const std::vector<Container>& containers) {
  REQUIRE_FALSE(containers.empty());
  TempDir scratch;
  for (const auto& c : containers) {
    INFO(c.where << ": " << quote_all(c.argv));
    REQUIRE_FALSE(c.argv.empty());
    for (const auto& line : program_command_lines(c.argv, scratch.path())) {
      INFO("runs " << quote_all(line));
      const auto problems = command_line_problems(line);
      for (const auto& p : problems) UNSCOPED_INFO(p);
      CHECK(problems.empty());
    }
  }
}

}  // namespace

TEST_CASE("the help listing finds every option, so an unknown one is caught", "[deploy]") {
  const auto found = options_in_help(sh(quote((bin_dir() / "evosun").string()) + " --help").out);
  for (const char* name : {"--help", "--config", "--run-dir", "--resume", "--bind", "--control", "--lease-s"}) {
    INFO(name);
    CHECK(found.count(name) == 1);
  }
  // --help alone would not catch these: CLI11 prints help before it complains about extras.
  const auto unknown = command_line_problems({"hinton", "worker", "--server", "tcp://evosun:5600", "--simulator", "x"});
  REQUIRE(unknown.size() == 1);
  CHECK_THAT(unknown.front(), Catch::Contains("hinton worker has no option --simulator"));
  const auto bad_value = command_line_problems({"yars", "serve", "--threads", "0"});
  REQUIRE(bad_value.size() == 1);
  CHECK_THAT(bad_value.front(), Catch::Contains("--threads"));
  CHECK(subcommands_in_help(sh(quote((bin_dir() / "yars").string()) + " --help").out) ==
        std::set<std::string>{"describe", "episode", "serve"});
  const auto no_sub = command_line_problems({"yars", "launch"});
  REQUIRE(no_sub.size() == 1);
  CHECK_THAT(no_sub.front(), Catch::Contains("yars has no subcommand 'launch'"));
  CHECK_FALSE(command_line_problems({"sh", "-c", "evosun"}).empty());
  CHECK(command_line_problems({"yars", "serve", "--bind", "tcp://0.0.0.0:5555"}).empty());
}

TEST_CASE("every compose command line is accepted by the program it runs", "[deploy]") {
  check_programs_accept(compose_containers(compose_config()));
}

TEST_CASE("every Kubernetes command line is accepted by the program it runs", "[deploy]") {
  check_programs_accept(k8s_containers(kustomize_resources()));
}
