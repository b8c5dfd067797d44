// farm-conformance as a process in both directions: --server against a real evosun running a tiny
// experiment, --worker against a real `hinton worker` driving `yars serve`. Every case passes.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <fstream>

#include "tests/conformance/farm_helpers.hpp"
#include "tests/conformance/process.hpp"

using namespace conftest;
using namespace farmtest;

TEST_CASE("farm-conformance --server: every case passes against evosun", "[conformance][farm][process]") {
  TempDir dir;
  std::ofstream(dir.path / "tiny.yaml") << kTinyExperiment;
  ServerProcess evosun({std::string(ISEE_BIN_DIR) + "/evosun", "--config", (dir.path / "tiny.yaml").string(),
                        "--run-dir", (dir.path / "run").string(), "--bind", "tcp://127.0.0.1:*", "--heartbeat-ms",
                        "100", "--liveness", "3", "--log-level", "error"});
  const std::string control = evosun.next_line("control ");
  const auto r = run({farm_exe(), "--server", evosun.endpoint(), "--control", control});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  const auto n = count_prefix(run({farm_exe(), "--list"}).out, "");
  CHECK(n >= 20);
  CHECK(count_prefix(r.out, "PASS ") == n);
  CHECK_THAT(r.out, Catch::EndsWith(std::to_string(n) + " passed, 0 failed\n"));
  CHECK_THAT(r.out, Catch::Contains("PASS Required result.duplicate: two Results for task"));
  const int status = evosun.stop();
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));  // still healthy after the whole suite
}

TEST_CASE("farm-conformance --worker: every case passes against hinton worker + yars serve",
          "[conformance][farm][process]") {
  ServerProcess yars(
      {std::string(ISEE_BIN_DIR) + "/yars", "serve", "--bind", "tcp://127.0.0.1:*", "--log-level", "error"});
  // --steps 200 (default 50): heartbeat.busy's task (100 x steps) then takes seconds, so even a
  // fast machine cannot finish it before the case can judge the silences (it would skip).
  const auto r = run({farm_exe(), "--worker", "--steps", "200", "--", std::string(ISEE_BIN_DIR) + "/hinton", "worker",
                      "--server", "{endpoint}", "--sim", yars.endpoint(), "--capacity", "2", "--log-level", "error"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  const auto n = count_prefix(run({farm_exe(), "--list", "--worker"}).out, "");
  CHECK(n >= 12);
  CHECK(count_prefix(r.out, "PASS ") == n);
  CHECK_THAT(r.out, Catch::EndsWith(std::to_string(n) + " passed, 0 failed\n"));
  CHECK_THAT(r.out, Catch::Contains("PASS Required determinism: the same task twice: fitness "));
  const int status = yars.stop();
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
}
