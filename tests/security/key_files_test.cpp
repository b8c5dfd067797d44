// CURVE key files and allowlists: what isee keygen writes loads back, file modes, overwrite
// protection, and an error naming the file for every kind of bad input.
#include <sys/stat.h>
#include <catch2/catch.hpp>

#include <fstream>

#include "common/app.hpp"
#include "tests/security/security_fixture.hpp"

using namespace sectest;

namespace {

void write(const fs::path& p, const std::string& text,
           fs::perms mode = fs::perms::owner_read | fs::perms::owner_write) {
  std::ofstream(p) << text;
  fs::permissions(p, mode, fs::perm_options::replace);
}

unsigned mode_of(const fs::path& p) {
  struct stat st {};
  REQUIRE(::stat(p.c_str(), &st) == 0);
  return st.st_mode & 0777;
}

}  // namespace

TEST_CASE("a written key pair loads back, secret 0600 and public 0644", "[security][keys]") {
  Scratch dir("pair");
  const auto keys = curve::generate_key_pair();
  CHECK(keys.public_key.size() == curve::kKeyChars);
  CHECK(keys.secret_key.size() == curve::kKeyChars);
  CHECK(keys.public_key != keys.secret_key);
  curve::write_key_pair(dir.path(), "evosun", keys, false);
  CHECK(mode_of(dir / "evosun.key") == 0600);
  CHECK(mode_of(dir / "evosun.pub") == 0644);
  const auto loaded = curve::load_secret_key(dir / "evosun.key");
  CHECK(loaded.secret_key == keys.secret_key);
  CHECK(loaded.public_key == keys.public_key);  // derived from the secret key
  CHECK(curve::load_public_key(dir / "evosun.pub") == keys.public_key);
}

TEST_CASE("key files are not overwritten unless forced", "[security][keys]") {
  Scratch dir("overwrite");
  const auto first = curve::generate_key_pair();
  curve::write_key_pair(dir.path(), "w", first, false);
  CHECK_THROWS_WITH(curve::write_key_pair(dir.path(), "w", curve::generate_key_pair(), false),
                    Catch::Contains((dir / "w.key").string()) && Catch::Contains("--force"));
  CHECK(curve::load_public_key(dir / "w.pub") == first.public_key);
  const auto second = curve::generate_key_pair();
  curve::write_key_pair(dir.path(), "w", second, true);
  CHECK(curve::load_public_key(dir / "w.pub") == second.public_key);
  CHECK(mode_of(dir / "w.key") == 0600);
  CHECK_THROWS_AS(curve::write_key_pair(dir.path(), "../x", second, false), isee::InputError);
}

TEST_CASE("bad key files are refused with the file and the reason", "[security][keys]") {
  Scratch dir("bad");
  const auto keys = curve::generate_key_pair();
  const auto missing = dir / "missing.key";
  CHECK_THROWS_WITH(curve::load_secret_key(missing), Catch::Contains(missing.string()));
  CHECK_THROWS_WITH(curve::load_public_key(dir / "missing.pub"), Catch::Contains((dir / "missing.pub").string()));

  write(dir / "short.pub", "# comment\n" + keys.public_key.substr(0, 39) + "\n");
  CHECK_THROWS_WITH(curve::load_public_key(dir / "short.pub"), Catch::Contains("short.pub' line 2") &&
                                                                   Catch::Contains("40 Z85 characters") &&
                                                                   Catch::Contains("found 39"));
  write(dir / "z85.pub", std::string(40, '"') + "\n");  // '"' is not in the Z85 alphabet
  CHECK_THROWS_WITH(curve::load_public_key(dir / "z85.pub"), Catch::Contains("z85.pub") && Catch::Contains("not Z85"));
  write(dir / "empty.pub", "# nothing here\n\n");
  CHECK_THROWS_WITH(curve::load_public_key(dir / "empty.pub"),
                    Catch::Contains("empty.pub") && Catch::Contains("no key"));
  write(dir / "two.pub", keys.public_key + "\n" + keys.public_key + "\n");
  CHECK_THROWS_WITH(curve::load_public_key(dir / "two.pub"),
                    Catch::Contains("two.pub") && Catch::Contains("exactly one"));

  write(dir / "open.key", keys.secret_key + "\n",
        fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  CHECK_THROWS_WITH(curve::load_secret_key(dir / "open.key"),
                    Catch::Contains("open.key") && Catch::Contains("other users") && Catch::Contains("644"));
  // Group-readable is allowed (Kubernetes Secrets with fsGroup), with a warning.
  write(dir / "group.key", keys.secret_key + "\n", fs::perms::owner_read | fs::perms::group_read);
  LogCapture log;
  CHECK(curve::load_secret_key(dir / "group.key").public_key == keys.public_key);
  CHECK(log.contains("readable by its group"));
}

TEST_CASE("an allowlist is a file of keys with names or a directory of .pub files", "[security][keys]") {
  Scratch dir("allow");
  const auto a = curve::generate_key_pair(), b = curve::generate_key_pair();
  write(dir / "list", "# workers\n" + a.public_key + "  host-a   # first\n\n" + b.public_key + "\n");
  const auto list = curve::load_allowlist(dir / "list");
  REQUIRE(list.size() == 2);
  CHECK(list.at(a.public_key) == "host-a");
  CHECK(list.at(b.public_key) == "list:4");  // unnamed: file and line
  fs::create_directories(dir / "keys");
  curve::write_key_pair(dir / "keys", "w1", a, false);
  curve::write_key_pair(dir / "keys", "w2", b, false);
  const auto from_dir = curve::load_allowlist(dir / "keys");  // *.key files are not read
  REQUIRE(from_dir.size() == 2);
  CHECK(from_dir.at(b.public_key) == "w2");
  CHECK(curve::load_allowlist(dir / "keys" / "w1.pub").size() == 1);  // a .pub is a list of one

  write(dir / "bad", a.public_key + "\nnot-a-key\n");
  CHECK_THROWS_WITH(curve::load_allowlist(dir / "bad"), Catch::Contains("bad' line 2"));
  write(dir / "none", "# nobody\n");
  CHECK_THROWS_WITH(curve::load_allowlist(dir / "none"), Catch::Contains("none") && Catch::Contains("no public keys"));
  fs::create_directories(dir / "emptydir");
  CHECK_THROWS_WITH(curve::load_allowlist(dir / "emptydir"), Catch::Contains("no *.pub files"));
}

TEST_CASE("'#' inside a key is a Z85 digit, not a comment", "[security][keys]") {
  Scratch dir("hash");
  auto pair = curve::generate_key_pair();
  for (int i = 0; i < 1000 && pair.secret_key.find('#') == std::string::npos; ++i) pair = curve::generate_key_pair();
  REQUIRE(pair.secret_key.find('#') != std::string::npos);  // about one key in three has one
  write(dir / "h.key", "# comment line\n  " + pair.secret_key + "   # trailing comment\n");
  CHECK(curve::load_secret_key(dir / "h.key").public_key == pair.public_key);
  auto other = curve::generate_key_pair();
  for (int i = 0; i < 1000 && other.public_key.find('#') == std::string::npos; ++i) other = curve::generate_key_pair();
  write(dir / "list", "#comment\n" + other.public_key + " hashed # its name\n");
  const auto list = curve::load_allowlist(dir / "list");
  REQUIRE(list.size() == 1);
  CHECK(list.at(other.public_key) == "hashed");
}

TEST_CASE("server and client flags come in pairs", "[security][keys]") {
  Scratch dir("flags");
  curve::write_key_pair(dir.path(), "s", curve::generate_key_pair(), false);
  const auto key = (dir / "s.key").string(), pub = (dir / "s.pub").string();
  CHECK_FALSE(curve::load_server_security("", "").enabled());
  CHECK_THROWS_WITH(curve::load_server_security(key, ""), Catch::Contains("--curve-secret needs --curve-allow"));
  CHECK_THROWS_WITH(curve::load_server_security("", pub), Catch::Contains("--curve-allow needs --curve-secret"));
  const auto server = curve::load_server_security(key, pub);
  CHECK(server.enabled());
  CHECK(server.allowed.size() == 1);
  CHECK_FALSE(curve::load_client_security("", "").enabled());
  CHECK_THROWS_WITH(curve::load_client_security(pub, ""), Catch::Contains("--server-key needs --curve-secret"));
  CHECK(curve::load_client_security(pub, key).server_key == server.keys.public_key);
}

TEST_CASE("message limits that CURVE handshakes would not survive are refused", "[security][limits]") {
  CHECK_NOTHROW(curve::check_message_limit(300, false, "limit"));
  CHECK_NOTHROW(curve::check_message_limit(curve::kMinMessageBytes, true, "limit"));
  CHECK_THROWS_WITH(curve::check_message_limit(512, true, "--max-message-bytes"),
                    Catch::Contains("--max-message-bytes of 512 bytes") && Catch::Contains("handshake"));
  CHECK_THROWS_AS(curve::check_message_limit(0, false, "limit"), isee::InputError);
}
