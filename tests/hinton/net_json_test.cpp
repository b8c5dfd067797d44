// Network files: protobuf JSON mapping, exact round trips, and clear errors for bad files.
#include "hinton/io/net_json.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "hinton/core/validate.hpp"
#include "hinton/io/json_keys.hpp"
#include "hinton/io/net_proto.hpp"
#include "hinton/io/network_error.hpp"
#include "tests/hinton/random_net.hpp"

using hinton::NetSpec;
using hinton::Role;

namespace {

const std::string kTestdata = ISEE_TESTDATA_DIR;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// NetSpec::operator== compares doubles with ==, which hides -0.0 vs 0.0; compare bits too.
void require_identical(const NetSpec& a, const NetSpec& b) {
  REQUIRE(a == b);
  for (std::size_t i = 0; i < a.neurons.size(); ++i) CHECK(same_bits(a.neurons[i].bias, b.neurons[i].bias));
  for (std::size_t i = 0; i < a.synapses.size(); ++i) {
    CHECK(same_bits(a.synapses[i].weight, b.synapses[i].weight));
  }
}

NetSpec awkward_values() {
  NetSpec spec;
  spec.name = "awkward \"values\"";
  spec.description = "line one\nline two, unicode: \xce\xb8 = bias";
  spec.metadata = {{"seed", "42"}, {"command", "evosun run --config x.yaml"}};
  spec.neurons = {{0, Role::Input, 0.0, "rf1.angle", "fore_leg"},
                  {1, Role::Hidden, 0.1, "", ""},
                  {2, Role::Hidden, -0.0, "h\"2", "cpg"},
                  {4294967295u, Role::Output, 1e-300, "rf1.cmd", "fore_leg"}};
  constexpr std::uint32_t kMax = 4294967295u;
  spec.synapses = {
      {0, 1, 0.1},          {0, 2, -0.0}, {0, kMax, 1e-300}, {1, 1, 5e-324}, {1, 2, std::numeric_limits<double>::max()},
      {1, kMax, 1.0 / 3.0}, {2, 2, -2.5}, {2, 1, -1e300}};
  return spec;
}

std::string load_error(const std::string& file) {
  try {
    hinton::load_net_file(kTestdata + "/" + file);
  } catch (const isee::InputError& e) {
    return e.what();
  }
  FAIL("no error loading " << file);
  return {};
}

}  // namespace

TEST_CASE("JSON round trip is bit exact (0.1, 1e-300, -0.0, denormals, max)", "[hinton][json]") {
  const NetSpec spec = awkward_values();
  REQUIRE(hinton::validation_errors(spec).empty());
  const std::string json = hinton::net_to_json(spec);
  const NetSpec back = hinton::net_from_json(json, "memory");
  require_identical(spec, back);
  CHECK(std::signbit(back.neurons[2].bias));
  CHECK(std::signbit(back.synapses[1].weight));
  CHECK(hinton::net_to_json(back) == json);  // printing is stable too
  // metadata keys come out sorted whatever protobuf's Map order is.
  CHECK(json.find("\"command\"") < json.find("\"seed\""));
}

TEST_CASE("JSON printing is deterministic: metadata keys sorted", "[hinton][json]") {
  NetSpec spec;
  for (int k = 0; k < 40; ++k) spec.metadata["key" + std::to_string(1000 + (k * 37) % 40)] = std::to_string(k);
  const std::string json = hinton::net_to_json(spec);
  std::size_t previous = 0;
  for (const auto& [key, value] : spec.metadata) {  // std::map: ascending keys
    const std::size_t at = json.find("\"" + key + "\"");
    REQUIRE(at != std::string::npos);
    CHECK(at > previous);
    previous = at;
  }
  CHECK(hinton::net_to_json(hinton::net_from_json(json, "memory")) == json);
}

TEST_CASE("JSON uses .proto field names, role names and prints every field", "[hinton][json]") {
  const std::string json = hinton::net_to_json(awkward_values());
  CHECK_THAT(json, Catch::Contains("\"role\": \"INPUT\"") && Catch::Contains("\"role\": \"HIDDEN\"") &&
                       Catch::Contains("\"role\": \"OUTPUT\""));
  CHECK_THAT(json, Catch::Contains("\"id\": 0") && Catch::Contains("\"bias\": 0,"));
  CHECK_THAT(json, Catch::Contains("\"weight\": 0.1\n") && Catch::Contains("\"weight\": 1e-300"));
  CHECK_THAT(json, Catch::Contains("\"weight\": -0.0"));
  CHECK_THAT(json, Catch::Contains("\"metadata\": {"));
  CHECK(json.back() == '\n');
}

TEST_CASE("random networks round-trip through files and through binary protobuf", "[hinton][json]") {
  const auto dir = std::filesystem::temp_directory_path() / ("hinton_net_json_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const NetSpec spec = hinton::testing::random_net(seed, 3, 7, 4, 40);
    const auto path = dir / ("net" + std::to_string(seed) + ".json");
    hinton::save_net_file(spec, path);
    require_identical(spec, hinton::load_net_file(path));
    std::string wire;
    REQUIRE(hinton::to_proto(spec).SerializeToString(&wire));
    hinton::pb::Network message;
    REQUIRE(message.ParseFromString(wire));
    require_identical(spec, hinton::to_spec(message));
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("negative zero survives the binary wire format", "[hinton][json]") {
  NetSpec spec;
  spec.neurons = {{1, Role::Output, -0.0, "y", ""}};
  spec.synapses = {{1, 1, -0.0}};
  std::string wire;
  REQUIRE(hinton::to_proto(spec).SerializeToString(&wire));
  hinton::pb::Network message;
  REQUIRE(message.ParseFromString(wire));
  const NetSpec back = hinton::to_spec(message);
  CHECK(std::signbit(back.neurons[0].bias));
  CHECK(std::signbit(back.synapses[0].weight));
}

TEST_CASE("bad network files give errors naming the file and the element", "[hinton][json]") {
  CHECK_THAT(load_error("malformed.json"), Catch::Contains("malformed.json: not a valid network JSON file") &&
                                               Catch::Contains("Expected , or } after key:value pair"));
  CHECK_THAT(load_error("unknown_key.json"),
             Catch::Contains("unknown_key.json: ") && Catch::Contains("weight: Cannot find field"));
  CHECK_THAT(load_error("nan_weight.json"),
             Catch::Contains("nan_weight.json: synapse #0 (0 -> 0): weight is not finite (nan)"));
  CHECK_THAT(load_error("infinite_bias.json"),
             Catch::Contains("infinite_bias.json: neuron #0 (id 0, OUTPUT 'y'): bias is not finite (-inf)"));
  CHECK_THAT(load_error("duplicate_id.json"),
             Catch::Contains("duplicate_id.json: neuron #1 (id 3, OUTPUT 'y'): duplicate id 3"));
  CHECK_THAT(load_error("into_input.json"),
             Catch::Contains("into_input.json: synapse #1 (1 -> 0): target 0 is an INPUT neuron"));
  CHECK_THAT(load_error("unknown_id.json"),
             Catch::Contains("unknown_id.json: synapse #1 (7 -> 1): source 7 is not a neuron id"));
  CHECK_THAT(load_error("no_role.json"), Catch::Contains("no_role.json: neuron #0 (id 0): role unspecified"));
  CHECK_THAT(load_error("duplicate_key.json"),
             Catch::Contains("duplicate_key.json: synapses[0]: duplicate key 'weight'"));
  CHECK_THAT(load_error("does_not_exist.json"), Catch::Contains("does_not_exist.json: network file not found"));
}

TEST_CASE("NetworkError lists every problem", "[hinton][json]") {
  const std::string json = R"({"neurons": [{"id": 0, "role": "INPUT", "name": "x", "bias": 1},
                                           {"id": 0, "role": "OUTPUT"}]})";
  try {
    hinton::net_from_json(json, "inline.json");
    FAIL("accepted an invalid network");
  } catch (const hinton::NetworkError& e) {
    CHECK(e.source() == "inline.json");
    REQUIRE(e.problems().size() == 3);  // input bias, duplicate id, missing output name
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("inline.json: neuron #0"));
  }
}

TEST_CASE("other JSON mistakes are caught by the parser", "[hinton][json]") {
  auto error = [](const std::string& json) {
    try {
      hinton::net_from_json(json, "x.json");
    } catch (const hinton::NetworkError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(error(""), Catch::StartsWith("x.json: not a valid network JSON file"));
  CHECK_THAT(error("[]"), Catch::StartsWith("x.json: not a valid network JSON file"));
  CHECK_THAT(error(R"({"neurons": [{"id": -1}]})"), Catch::Contains("neurons[0].id"));
  CHECK_THAT(error(R"({"neurons": [{"role": "SENSOR"}]})"), Catch::Contains("SENSOR"));
  CHECK_THAT(error(R"({"neurons": [{"role": "OUTPUT", "name": "y", "bias": 1e999}]})"),
             Catch::Contains("exceeds the range of double"));
  CHECK(error("{}") == "accepted");  // the empty network is valid
}

TEST_CASE("repeated JSON keys are found at any depth", "[hinton][json]") {
  CHECK(hinton::duplicate_key_errors(R"({"a": {"b": [1, {"c": 1}]}, "d": "a"})").empty());
  CHECK(hinton::duplicate_key_errors(R"({"a": 1, "a": 2})") ==
        std::vector<std::string>{"top level: duplicate key 'a'"});
  CHECK(hinton::duplicate_key_errors(R"({"n": [{}, {"id": 1, "x\"y": 2, "id": 3}]})") ==
        std::vector<std::string>{"n[1]: duplicate key 'id'"});
  // Keys inside string values and equal keys in sibling objects are not duplicates.
  CHECK(hinton::duplicate_key_errors(R"({"s": "{\"k\": 1, \"k\": 2}", "m": [{"k": 1}, {"k": 2}]})").empty());
  CHECK(hinton::duplicate_key_errors(R"({"metadata": {"seed": "1", "seed": "2"}})") ==
        std::vector<std::string>{"metadata: duplicate key 'seed'"});
}
