// isee gait's rejection paths on real networks: the shipped gait, changed into what evolution has
// found before instead of gaits (docs/results.md), is refused for the right reason each time.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_binary.hpp"

using Catch::Matchers::Contains;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kGait = std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json";

// evolved.json with `change` applied, written next to the test's scratch files; its isee gait
// verdict as JSON.
template <class Change>
json verdict_of(const std::string& name, Change change) {
  auto net = json::parse(clitest::slurp(kGait));
  change(net);
  const auto path = (fs::temp_directory_path() / ("isee-gait-" + name + "-" + std::to_string(::getpid()) + ".json"));
  std::ofstream(path) << net.dump();
  const auto o = clitest::run("isee", "gait --net " + path.string() + " --json");
  fs::remove(path);
  INFO(o.err);
  CHECK(o.code != 0);  // not a gait: isee gait fails
  return json::parse(o.out);
}

// Every run's problems, joined.
std::string problems(const json& v) {
  std::string all;
  for (const auto& r : v["runs"])
    for (const auto& p : r["problems"]) all += p.get<std::string>() + "; ";
  return all;
}

void add_to_knee_biases(json& net, double delta) {
  for (auto& n : net["neurons"])
    if (n.value("name", "").size() > 5 && n["name"].get<std::string>().ends_with("3.cmd"))
      n["bias"] = n.value("bias", 0.0) + delta;
}

}  // namespace

TEST_CASE("isee gait rejects a vibration that depends on the physics step", "[cli][gait]") {
  // The CPG's four coupling weights at |0.5| instead of |0.14|: an 8.7 Hz rhythm (isee fft) that
  // the legs turn into vibration, as the coordination module of 3.3.4 did at 14 Hz.
  const auto v = verdict_of("vibrator", [](json& net) {
    for (auto& s : net["synapses"]) {
      const int a = s["source"], b = s["target"];
      if ((a == 45 && b == 44) || (a == 44 && b == 45) || (a == 47 && b == 46) || (a == 46 && b == 47))
        s["weight"] = s["weight"].get<double>() > 0 ? 0.5 : -0.5;
    }
  });
  CHECK(v["pass"] == false);
  CHECK(v["step"]["ok"] == false);
  // It moves only by the physics' step: halved, most of the speed is gone.
  CHECK(v["step"]["halved_speed_cm_s"].get<double>() < 0.5 * v["step"]["speed_cm_s"].get<double>());
}

TEST_CASE("isee gait rejects crawling with the trunk low", "[cli][gait]") {
  const auto v = verdict_of("crawler", [](json& net) { add_to_knee_biases(net, 3.0); });  // knees folded
  CHECK(v["pass"] == false);
  CHECK_THAT(problems(v), Contains("trunk height fell"));
}

TEST_CASE("isee gait rejects skating: speed made by paws sliding over the ground", "[cli][gait]") {
  // A crouched version that still covers the course at 25 cm/s, its paws sliding.
  const auto v = verdict_of("skater", [](json& net) { add_to_knee_biases(net, 1.0); });
  CHECK(v["pass"] == false);
  CHECK(v["step"]["speed_cm_s"].get<double>() > 15);  // fast enough to look like walking
  CHECK_THAT(problems(v), Contains("stance slip"));
}
