// A secured local farm end to end: `isee run --keys DIR` makes the missing key pairs, starts
// evosun, yars and hinton with CURVE on every endpoint, and evolves exactly what the plaintext
// farm evolves.
#include <catch2/catch.hpp>

#include "tests/security/process_util.hpp"

using namespace sectest;

namespace {

// The "generations" array of `isee stats --json`: deterministic values only (17 digits).
std::string generations_json(const std::string& stats) {
  const auto from = stats.find("\"generations\":"), to = stats.find("\"timing\":");
  if (from == std::string::npos || to == std::string::npos || to < from) return "<no generations in: " + stats + ">";
  return stats.substr(from, to - from);
}

}  // namespace

TEST_CASE("isee run --keys evolves the same as the plaintext farm", "[security][farm][process]") {
  Scratch dir("farm");
  const std::string experiment = std::string(ISEE_SOURCE_DIR) + "/tests/run/testdata/tiny_aibo.yaml";
  const auto keys = (dir / "keys").string();
  REQUIRE(run(dir, "isee", {"keygen", "--out", keys, "--name", "evosun"}).code == 0);  // kept, the rest made
  const auto evosun_pub = curve::load_public_key(dir / "keys" / "evosun.pub");

  const auto plain = run(dir, "isee", {"run", experiment, "--run-dir", (dir / "plain").string(), "--workers", "2"});
  REQUIRE(plain.code == 0);
  const auto secure =
      run(dir, "isee", {"run", experiment, "--run-dir", (dir / "secure").string(), "--workers", "2", "--keys", keys});
  INFO(secure.err);
  REQUIRE(secure.code == 0);
  CHECK_THAT(secure.err, Catch::Contains("CURVE on tcp://127.0.0.1:") && Catch::Contains("control endpoint CURVE too"));
  CHECK(curve::load_public_key(dir / "keys" / "evosun.pub") == evosun_pub);
  for (const char* name : {"yars", "hinton", "operator"}) {
    INFO(name);
    CHECK(curve::load_secret_key(dir / "keys" / (std::string(name) + ".key")).public_key ==
          curve::load_public_key(dir / "keys" / (std::string(name) + ".pub")));
  }
  CHECK_THAT(secure.err, !Catch::Contains("refused"));  // every daemon had the keys it needed

  const auto a = run(dir, "isee", {"stats", (dir / "plain").string(), "--json"});
  const auto b = run(dir, "isee", {"stats", (dir / "secure").string(), "--json"});
  REQUIRE(a.code == 0);
  REQUIRE(b.code == 0);
  CHECK(generations_json(a.out).find("\"index\"") != std::string::npos);
  CHECK(generations_json(a.out) == generations_json(b.out));
}
