// deploy/runtime-packages: the Debian packages the runtime image installs are the ones whose
// libraries the built programs load, libraries only.
#include <catch2/catch.hpp>

#include <set>

#include "tests/deploy/daemon_cli.hpp"
#include "tests/deploy/shell.hpp"

using namespace deploytest;

TEST_CASE("runtime-packages lists the library packages the programs load", "[deploy]") {
  std::string line = quote((deploy_dir() / "runtime-packages").string());
  for (const char* bin : {"evosun", "hinton", "yars"}) {
    line += ' ';
    line += quote((bin_dir() / bin).string());
  }
  const auto o = sh(line);
  INFO(o.err);
  REQUIRE(o.code == 0);
  const auto listed = lines_of(o.out);
  const std::set<std::string> packages(listed.begin(), listed.end());
  CHECK(packages.size() == listed.size());  // sorted, once each
  for (const char* expected : {"libode8", "libzmq5", "libprotobuf32", "libspdlog1.10", "libyaml-cpp0.7", "libsqlite3-0",
                               "liburdfdom-model3.0", "libc6", "libstdc++6"}) {
    INFO(expected);
    CHECK(packages.count(expected) == 1);
  }
  std::vector<std::string> query = {"dpkg-query", "-W"};
  for (const auto& p : packages) {
    INFO(p);
    CHECK(p.find("-dev") == std::string::npos);
    query.push_back(p);
  }
  const auto known = sh(quote_all(query));  // real package names, installable by apt
  INFO(known.err);
  CHECK(known.code == 0);
}

TEST_CASE("runtime-packages refuses what is not a dynamic executable", "[deploy]") {
  const auto tool = quote((deploy_dir() / "runtime-packages").string());
  const auto none = sh(tool);
  CHECK(none.code == 2);
  CHECK_THAT(none.err, Catch::Contains("usage"));
  const auto missing = sh(tool + " /no/such/program");
  CHECK(missing.code == 1);
  CHECK_THAT(missing.err, Catch::Contains("'/no/such/program' is not an executable file"));
  const auto script = sh(tool + " " + quote((deploy_dir() / "isee-evosun").string()));
  CHECK(script.code == 1);
  CHECK_THAT(script.err, Catch::Contains("ldd cannot read"));
}
