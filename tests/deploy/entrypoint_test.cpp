// deploy/isee-evosun, the evosun container's entrypoint: a new run from --config, the same run
// continued (--resume) once its run.db exists, clear errors otherwise. First with a stand-in
// evosun that shows what it was given, then with the real one, started and stopped twice.
#include <catch2/catch.hpp>

#include "tests/deploy/daemon_cli.hpp"
#include "tests/deploy/shell.hpp"

using namespace deploytest;
using Args = std::vector<std::string>;

TEST_CASE("isee-evosun starts a new run while the run directory holds none", "[deploy]") {
  TempDir dir;
  const auto o = run_entrypoint({"--run-dir", "runs/a", "--config", "/etc/isee/experiment.yaml", "--bind",
                                 "tcp://0.0.0.0:5600", "--control", "tcp://0.0.0.0:5601", "--seed", "7"},
                                dir.path());
  INFO(o.err);
  REQUIRE(o.code == 0);
  CHECK(lines_of(o.out) == Args{"--config", "/etc/isee/experiment.yaml", "--run-dir", "runs/a", "--bind",
                                "tcp://0.0.0.0:5600", "--control", "tcp://0.0.0.0:5601", "--seed", "7"});
  CHECK_THAT(o.err, Catch::Contains("starting one from /etc/isee/experiment.yaml"));
  // An existing but empty directory (a fresh volume) is no run yet.
  std::filesystem::create_directories(dir.path() / "runs" / "b");
  const auto empty = run_entrypoint({"--config=x.yaml", "--run-dir=runs/b"}, dir.path());
  CHECK(empty.code == 0);
  CHECK(lines_of(empty.out) == Args{"--config", "x.yaml", "--run-dir", "runs/b"});
}

TEST_CASE("isee-evosun resumes the run once its run.db exists", "[deploy]") {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "run");
  write_text(dir.path() / "run" / "run.db", "");
  const Args args = {"--bind",          "tcp://0.0.0.0:5600", "--run-dir", "run",       "--config",
                     "experiment.yaml", "--generations",      "60",        "--control", "tcp://0.0.0.0:5601"};
  const auto o = run_entrypoint(args, dir.path());
  INFO(o.err);
  REQUIRE(o.code == 0);
  // --config is not passed on: evosun refuses it next to --resume; the run keeps its experiment.
  CHECK(lines_of(o.out) == Args{"--resume", "run", "--bind", "tcp://0.0.0.0:5600", "--generations", "60", "--control",
                                "tcp://0.0.0.0:5601"});
  CHECK_THAT(o.err, Catch::Contains("resuming"));
  // Resuming needs no experiment file at all.
  const auto bare = run_entrypoint({"--run-dir", "run"}, dir.path());
  CHECK(bare.code == 0);
  CHECK(lines_of(bare.out) == Args{"--resume", "run"});
  // Arguments with spaces and quotes reach evosun unchanged.
  const auto odd = run_entrypoint({"--run-dir", "run", "--log-level", "it's a b"}, dir.path());
  CHECK(lines_of(odd.out) == Args{"--resume", "run", "--log-level", "it's a b"});
}

TEST_CASE("isee-evosun names what is missing in a bad command line", "[deploy]") {
  TempDir dir;
  const auto check = [&](const Args& args, const std::string& message) {
    INFO(quote_all(args));
    const auto o = run_entrypoint(args, dir.path());
    CHECK(o.code == 2);
    CHECK(o.out.empty());  // evosun never ran
    CHECK_THAT(o.err, Catch::Contains("isee-evosun: error: " + message));
  };
  check({"--config", "x.yaml"}, "--run-dir DIR is required");
  check({"--run-dir"}, "--run-dir needs a value");
  check({"--run-dir", "--config", "x.yaml"}, "--run-dir needs a value");
  check({"--run-dir", "r", "--config"}, "--config needs a value");
  check({"--run-dir", "r"}, "no run in 'r' (no run.db) and no --config FILE to start one");
  check({"--run-dir", "r", "--resume", "r"}, "--resume is chosen by isee-evosun itself");
}

TEST_CASE("isee-evosun starts the real evosun, and after a stop continues the same run", "[deploy]") {
  // The image's layout: experiment outside the data directory, data found through ISEE_DATA_DIR,
  // a working directory where nothing else resolves.
  TempDir dir;
  const auto config = dir.path() / "etc" / "experiment.yaml";
  std::filesystem::create_directories(config.parent_path());
  std::filesystem::copy_file(deploy_dir() / "config" / "experiment.yaml", config);
  const auto run_dir = dir.path() / "var" / "run";
  const auto start = [&](const std::string& out) {
    const Args line = {(std::filesystem::path(ISEE_TESTDATA_DIR) / "start_then_stop.sh").string(),
                       (dir.path() / out).string(),
                       (deploy_dir() / "isee-evosun").string(),
                       "--run-dir",
                       run_dir.string(),
                       "--config",
                       config.string(),
                       "--bind",
                       "tcp://127.0.0.1:*",
                       "--control",
                       "tcp://127.0.0.1:*"};
    return sh("cd " + quote(dir.path().string()) + " && PATH=" + quote(bin_dir().string()) +
              ":\"$PATH\" ISEE_DATA_DIR=" + quote(source_dir().string()) + " " + quote_all(line));
  };
  const auto first = start("first");
  INFO(first.err << read_text(dir.path() / "first.err"));
  REQUIRE(first.code == 0);  // stopped cleanly by SIGTERM
  CHECK(std::filesystem::exists(run_dir / "run.db"));
  CHECK_THAT(read_text(dir.path() / "first.err"), Catch::Contains("starting one from"));
  const auto second = start("second");
  const auto log = read_text(dir.path() / "second.err");
  INFO(second.err << log);
  REQUIRE(second.code == 0);  // a second new run in the same directory would be refused
  CHECK_THAT(log, Catch::Contains("resuming that run"));
  CHECK_THAT(read_text(dir.path() / "second"), Catch::StartsWith("endpoint tcp://127.0.0.1:"));
}
