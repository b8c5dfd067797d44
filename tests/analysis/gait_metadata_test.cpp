// Gait files run as they were evolved: `hinton eval` and `isee speed` take robot and simulator
// settings from the file's metadata unless a flag says otherwise.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "hinton/io/net_json.hpp"
#include "tests/cli/run_binary.hpp"

namespace {

std::string fitness_of(const std::string& json) {
  const auto at = json.find("\"fitness\": ");
  return at == std::string::npos ? "<none in " + json + ">" : json.substr(at + 11, json.find(',', at) - at - 11);
}

}  // namespace

TEST_CASE("hinton eval and isee speed use the settings recorded in the network file", "[analysis][gait]") {
  const std::string src = std::string(ISEE_SOURCE_DIR) + "/examples/networks/rf_reflex.json";
  auto net = hinton::load_net_file(src);
  net.metadata.erase("robot");
  const auto dir = std::filesystem::temp_directory_path() / ("isee-gait-meta-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto plain = (dir / "plain.json").string(), tagged = (dir / "tagged.json").string();
  std::ofstream(plain) << hinton::net_to_json(net);
  net.metadata["robot"] = "aibo";
  net.metadata["sim.sensor_noise"] = "0";
  net.metadata["sim.substeps"] = "4";
  net.metadata["sim.contact_sensors"] = "false";
  std::ofstream(tagged) << hinton::net_to_json(net);

  const std::string eval = "eval --steps 200 --seed 3 --json --net ";
  const auto as_recorded = clitest::run("hinton", eval + tagged);
  const auto by_flags = clitest::run("hinton", eval + plain + " --noise 0 --substeps 4 --contact off");
  const auto defaults = clitest::run("hinton", eval + plain);
  REQUIRE(as_recorded.code == 0);
  REQUIRE(by_flags.code == 0);
  REQUIRE(defaults.code == 0);
  CHECK(fitness_of(as_recorded.out) == fitness_of(by_flags.out));
  CHECK(fitness_of(as_recorded.out) != fitness_of(defaults.out));
  // A flag still wins over the file.
  CHECK(fitness_of(clitest::run("hinton", eval + tagged + " --noise 0.01 --substeps 2 --contact on").out) ==
        fitness_of(defaults.out));

  const std::string speed = "speed --runs 1 --flying-start-s 0.5 --max-s 1 --json --net ";
  const auto s1 = clitest::run("isee", speed + tagged);
  const auto s2 = clitest::run("isee", speed + plain + " --noise 0 --substeps 4 --contact off");
  REQUIRE(s1.code == 0);
  CHECK(s1.out.substr(s1.out.find("\"runs\"")) == s2.out.substr(s2.out.find("\"runs\"")));

  net.metadata["sim.substeps"] = "lots";
  std::ofstream(tagged) << hinton::net_to_json(net);
  const auto bad = clitest::run("hinton", eval + tagged);
  CHECK(bad.code == 1);
  CHECK_THAT(bad.err, Catch::Contains("'sim.substeps'") && Catch::Contains("'lots'"));
  const auto bad_speed = clitest::run("isee", speed + tagged);
  CHECK(bad_speed.code == 1);
  CHECK_THAT(bad_speed.err, Catch::Contains("'sim.substeps'"));
  std::filesystem::remove_all(dir);
}
