// Every experiment file under experiments/ runs as it is: two generations of each, in process.
#include <catch2/catch.hpp>

#include <filesystem>

#include "tests/run/cli_util.hpp"

using Catch::Matchers::Contains;
using runtest::quoted;
using runtest::run_isee;
using runtest::ScratchDir;

TEST_CASE("every experiment under experiments/ runs two generations", "[run][experiments]") {
  ScratchDir tmp("experiments");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(ISEE_SOURCE_DIR) / "experiments"))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 5);  // the demo and the thesis experiments 3.3.1 ... 3.3.4
  for (const auto& f : files) {
    INFO(f.string());
    const auto dir = (tmp / f.stem()).string();
    const auto r =
        run_isee(tmp, "run " + quoted(f.string()) + " --run-dir " + quoted(dir) + " --inline --generations 2");
    INFO(r.err);
    CHECK(r.code == 0);
    CHECK_THAT(r.err, Contains("gen 1") && Contains("budget reached"));
    const auto stats = run_isee(tmp, "stats --json " + quoted(dir));
    CHECK_THAT(stats.out, Contains("\"index\": 1"));
  }
}
