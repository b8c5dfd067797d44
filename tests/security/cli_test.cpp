// The command lines: isee keygen, the daemons' key flags (each bad file named, flags in pairs,
// limits CURVE cannot live with), and evosun's operator endpoint secured with --control-allow.
#include <sys/stat.h>
#include <catch2/catch.hpp>

#include "tests/security/process_util.hpp"

using namespace sectest;

namespace {

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 0777;
}

const std::string kExperiment = std::string(ISEE_SOURCE_DIR) + "/tests/run/testdata/tiny_aibo.yaml";

}  // namespace

TEST_CASE("isee keygen writes key pairs and refuses to overwrite them", "[security][cli]") {
  Scratch dir("keygen");
  const auto keys = (dir / "keys").string();
  const auto r = run(dir, "isee", {"keygen", "--out", keys, "--name", "evosun", "--name", "worker"});
  REQUIRE(r.code == 0);
  for (const char* name : {"evosun", "worker"}) {
    INFO(name);
    const auto pair = curve::load_secret_key(dir / "keys" / (std::string(name) + ".key"));
    CHECK(curve::load_public_key(dir / "keys" / (std::string(name) + ".pub")) == pair.public_key);
    CHECK(mode_of(dir / "keys" / (std::string(name) + ".key")) == 0600);
    CHECK_THAT(r.out, Catch::Contains(std::string(name) + " " + pair.public_key + "\n"));
  }
  const auto before = curve::load_public_key(dir / "keys" / "worker.pub");
  const auto again = run(dir, "isee", {"keygen", "--out", keys, "--name", "other", "--name", "worker"});
  CHECK(again.code == 1);
  CHECK_THAT(again.err, Catch::Contains("worker.key' exists") && Catch::Contains("--force"));
  CHECK_FALSE(fs::exists(dir / "keys" / "other.key"));  // nothing written when one name is refused
  CHECK(curve::load_public_key(dir / "keys" / "worker.pub") == before);
  CHECK(run(dir, "isee", {"keygen", "--out", keys, "--name", "worker", "--force"}).code == 0);
  CHECK(curve::load_public_key(dir / "keys" / "worker.pub") != before);
  CHECK(run(dir, "isee", {"keygen", "--out", keys}).code == 2);  // --name is required
}

TEST_CASE("daemons name the bad key file or the missing flag, and start nothing", "[security][cli]") {
  Scratch dir("flags");
  const auto k = [&](const std::string& f) { return (dir / f).string(); };
  REQUIRE(run(dir, "isee", {"keygen", "--out", dir.path().string(), "--name", "a", "--name", "b"}).code == 0);

  const auto missing = run(
      dir, "evosun",
      {"--config", kExperiment, "--run-dir", k("run"), "--curve-secret", k("nope.key"), "--curve-allow", k("b.pub")});
  CHECK(missing.code == 1);
  CHECK_THAT(missing.err, Catch::Contains(k("nope.key")));
  CHECK_FALSE(fs::exists(dir / "run"));  // refused before the run was created

  const auto alone = run(dir, "yars", {"serve", "--curve-secret", k("a.key")});
  CHECK(alone.code == 1);
  CHECK_THAT(alone.err, Catch::Contains("--curve-secret needs --curve-allow"));

  const auto public_as_secret = run(dir, "yars", {"serve", "--curve-secret", k("a.pub"), "--curve-allow", k("b.pub")});
  CHECK(public_as_secret.code == 1);
  CHECK_THAT(public_as_secret.err, Catch::Contains(k("a.pub")) && Catch::Contains("other users"));

  const auto bad_allow = run(dir, "yars", {"serve", "--curve-secret", k("a.key"), "--curve-allow", k("a.key")});
  CHECK(bad_allow.code == 1);  // a secret key is Z85 text too: refused by its name
  CHECK_THAT(bad_allow.err, Catch::Contains(k("a.key")) && Catch::Contains("secret key file"));

  const auto small = run(
      dir, "yars", {"serve", "--curve-secret", k("a.key"), "--curve-allow", k("b.pub"), "--max-message-bytes", "512"});
  CHECK(small.code == 1);
  CHECK_THAT(small.err, Catch::Contains("--max-message-bytes of 512 bytes") && Catch::Contains("handshake"));

  const auto no_secret = run(dir, "hinton", {"worker", "--server", "tcp://127.0.0.1:1", "--server-key", k("a.pub")});
  CHECK(no_secret.code == 1);
  CHECK_THAT(no_secret.err, Catch::Contains("--server-key needs --curve-secret"));
  const auto sim_key =
      run(dir, "hinton",
          {"worker", "--server", "tcp://127.0.0.1:1", "--curve-secret", k("b.key"), "--sim-key", k("a.pub")});
  CHECK(sim_key.code == 1);
  CHECK_THAT(sim_key.err, Catch::Contains("--sim-key needs --sim"));

  const auto control =
      run(dir, "evosun", {"--config", kExperiment, "--run-dir", k("run"), "--control-allow", k("b.pub")});
  CHECK(control.code == 1);
  CHECK_THAT(control.err, Catch::Contains("--control-allow needs --curve-secret"));
}

TEST_CASE("evosun's operator endpoint with --control-allow answers only the operator's key", "[security][cli]") {
  Scratch dir("control");
  const auto k = [&](const std::string& f) { return (dir / f).string(); };
  REQUIRE(run(dir, "isee",
              {"keygen", "--out", dir.path().string(), "--name", "evosun", "--name", "worker", "--name", "operator"})
              .code == 0);
  Daemon evosun("evosun",
                {"--config", kExperiment, "--run-dir", k("run"), "--bind", "tcp://127.0.0.1:*", "--curve-secret",
                 k("evosun.key"), "--curve-allow", k("worker.pub"), "--control-allow", k("operator.pub")},
                dir / "evosun.log");
  REQUIRE_FALSE(evosun.announced("endpoint").empty());
  const auto control = evosun.announced("control");
  REQUIRE_FALSE(control.empty());
  const auto status =
      run(dir, "isee",
          {"status", "--server", control, "--server-key", k("evosun.pub"), "--curve-secret", k("operator.key")});
  CHECK(status.code == 0);
  CHECK_THAT(status.out, Catch::Contains("\"run_id\""));
  // A worker's key is admitted to the farm, not to the operator's endpoint; plaintext neither.
  const auto worker = run(dir, "isee",
                          {"status", "--server", control, "--server-key", k("evosun.pub"), "--curve-secret",
                           k("worker.key"), "--timeout-ms", "500"});
  CHECK(worker.code == 1);
  CHECK_THAT(worker.err, Catch::Contains("no answer"));
  CHECK(run(dir, "isee", {"ctl", "stop", "--server", control, "--timeout-ms", "500"}).code == 1);
  const auto log = slurp(dir / "evosun.log");
  CHECK_THAT(log, Catch::Contains("control: refused 127.0.0.1") && Catch::Contains("not in the allowlist"));
  CHECK_THAT(log, Catch::Contains("plaintext"));
}
