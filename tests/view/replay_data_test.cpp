// A replay's data is the episode `hinton eval` runs: the trunk pose of every tick is the trace's
// x, y, z bit for bit; every body, shape, paw contact and chart is there.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "common/input_error.hpp"
#include "hinton/io/net_json.hpp"
#include "isee/view/recording.hpp"
#include "isee/view/replay_data.hpp"
#include "yars/load/robot_loader.hpp"

using namespace isee::view;

namespace {

hinton::EvalTask walk_task(const hinton::NetSpec& net, std::uint32_t steps, std::uint64_t seed) {
  hinton::EvalTask t;
  t.network = net;
  t.spec.steps = steps;
  t.spec.trial_seeds = {seed};
  t.spec.sim.contact_sensors = false;  // as the gait was evolved (its metadata)
  t.spec.sim.sensor_noise = 0.01;
  return t;
}

std::vector<unsigned char> unbase64(const std::string& text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<unsigned char> out;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : text) {
    const int v = value(c);
    if (v < 0) break;
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buffer >> bits) & 0xff));
    }
  }
  return out;
}

template <typename T>
std::vector<T> decode(const std::string& text) {
  const auto bytes = unbase64(text);
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

}  // namespace

TEST_CASE("base64: the RFC 4648 test vectors", "[view]") {
  const char* cases[][2] = {{"", ""},
                            {"f", "Zg=="},
                            {"fo", "Zm8="},
                            {"foo", "Zm9v"},
                            {"foob", "Zm9vYg=="},
                            {"fooba", "Zm9vYmE="},
                            {"foobar", "Zm9vYmFy"}};
  for (const auto& c : cases) CHECK(base64(c[0], std::strlen(c[0])) == c[1]);
  const unsigned char high[] = {0xff, 0xfe, 0x00};
  CHECK(base64(high, 3) == "//4A");
}

TEST_CASE("replay data: trunk poses equal the trace bit for bit, bodies, contacts, charts and neurons complete",
          "[view]") {
  const auto net = hinton::load_net_file(std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json");
  const auto model = yars::load_robot("aibo");
  const auto rec = record_episode(model, walk_task(net, 250, 7), "flat");
  REQUIRE(rec.t.size() == 251);  // step 0 (the start pose) to step 250
  REQUIRE(rec.poses.size() == rec.t.size());
  const auto& obs = rec.layout.observables;
  const auto ix = static_cast<std::size_t>(std::find(obs.begin(), obs.end(), "x") - obs.begin());
  for (std::size_t k = 0; k < rec.t.size(); ++k) {
    CHECK(rec.t[k] == Approx(0.008 * static_cast<double>(k)));
    CHECK(rec.poses[k][0].pos.x() == rec.observables[k][ix]);
    CHECK(rec.poses[k][0].pos.z() == rec.observables[k][ix + 2]);
  }

  ReplayOptions options;
  options.title = "test walk";
  options.network_svg = "<svg><g class=\"node\"><title>n0</title></g></svg>";
  const auto data = replay_data(rec, net, options);
  CHECK(data["format"] == "isee.replay");
  CHECK(data["version"] == 1);
  CHECK(data["ticks"] == rec.t.size());
  CHECK(data["seed"] == 7);
  REQUIRE(data["bodies"].size() == model->bodies.size());
  CHECK(data["bodies"][0]["name"] == "trunk");
  std::size_t geoms = 0, paws = 0;
  for (const auto& b : data["bodies"])
    for (const auto& g : b["geoms"]) {
      ++geoms;
      paws += g["paw"].is_string();
      CHECK(g["quat"].size() == 4);
      CHECK(g["rgba"].size() == 4);
    }
  CHECK(geoms == model->geoms.size());
  CHECK(paws == model->contact_sensors.size());

  const auto pos = decode<double>(data["poses"]["pos"]);
  const auto quat = decode<float>(data["poses"]["quat"]);
  const std::size_t nb = model->bodies.size();
  REQUIRE(pos.size() == rec.t.size() * nb * 3);
  REQUIRE(quat.size() == rec.t.size() * nb * 4);
  for (std::size_t k = 0; k < rec.t.size(); ++k) {
    CHECK(pos[k * nb * 3 + 0] == rec.observables[k][ix]);
    CHECK(pos[k * nb * 3 + 1] == rec.observables[k][ix + 1]);
    CHECK(pos[k * nb * 3 + 2] == rec.observables[k][ix + 2]);
  }

  REQUIRE(data["contacts"].size() == 4);
  const auto iforce = static_cast<std::size_t>(std::find(obs.begin(), obs.end(), "rf.paw_force") - obs.begin());
  const auto rf = decode<unsigned char>(data["contacts"][0]["on"]);
  REQUIRE(rf.size() == rec.t.size());
  std::size_t on = 0;
  for (std::size_t k = 0; k < rf.size(); ++k) {
    CHECK(rf[k] == (rec.observables[k][iforce] > model->contact.threshold_n ? 1 : 0));
    on += rf[k];
  }
  CHECK(on > 10);              // the paw touches the ground
  CHECK(on < rf.size() - 10);  // and lifts off

  std::vector<std::string> titles;
  for (const auto& c : data["charts"]) {
    titles.push_back(c["title"]);
    for (const auto& s : c["series"]) CHECK(decode<float>(s["data"]).size() == rec.t.size());
  }
  CHECK(titles == std::vector<std::string>{"Trunk position and speed", "Motor commands", "Joint angles", "Paw forces",
                                           "Neuron outputs"});
  CHECK(data["charts"][1]["series"].size() == model->dofs.size());
  std::size_t outputs = 0;
  for (const auto& n : net.neurons) outputs += n.role == hinton::Role::Output;
  CHECK(data["charts"][4]["series"].size() == outputs);
  CHECK(data["network"]["neurons"].size() == net.neurons.size());
  CHECK(data["network"]["svg"] == options.network_svg);
}

TEST_CASE("replay data: chosen neurons are plotted, an unknown one is an input error naming it", "[view]") {
  const auto net = hinton::load_net_file(std::string(ISEE_SOURCE_DIR) + "/examples/gaits/evolved.json");
  const auto rec = record_episode(yars::load_robot("aibo"), walk_task(net, 20, 1), "flat");
  ReplayOptions options;
  options.chart_neurons = {net.neurons.front().id, net.neurons.back().id};
  const auto data = replay_data(rec, net, options);
  CHECK(data["charts"].back()["series"].size() == 2);
  CHECK(data["network"].is_null());
  options.chart_neurons = {99999};
  CHECK_THROWS_WITH(replay_data(rec, net, options), Catch::Contains("no neuron 99999"));
}

TEST_CASE("replay data: any robot yars loads (the arm: two bodies, default colours) and barriers", "[view]") {
  hinton::NetSpec net;
  net.neurons = {{1, hinton::Role::Output, 0.3, "shoulder.cmd", ""}};
  auto model = yars::load_robot("arm");
  hinton::EvalTask t;
  t.network = net;
  t.spec.steps = 50;
  t.spec.trial_seeds = {1};
  t.spec.sim.terrain = hinton::SimSettings::Terrain::Barriers;
  const auto rec = record_episode(model, t, "barriers");
  const auto data = replay_data(rec, net, {});
  CHECK(data["bodies"].size() == 2);
  CHECK(data["barriers"].size() == 8);
  CHECK(data["barriers"][0]["size"].size() == 3);
  CHECK(data["ticks"] == 51);
}

TEST_CASE("replay data: the cart-pole (cart and poles drawn, its own charts, poses follow the state)", "[view]") {
  hinton::NetSpec net;
  net.neurons = {{0, hinton::Role::Input, 0, "pole1.angle", ""}, {1, hinton::Role::Output, 0, "cart.cmd", ""}};
  net.synapses = {{0, 1, 2.0}};
  auto model = yars::load_robot("double-pole");
  hinton::EvalTask t;
  t.network = net;
  t.spec.steps = 30;
  t.spec.trial_seeds = {1};
  const auto rec = record_episode(model, t, "flat");
  const auto data = replay_data(rec, net, {});
  REQUIRE(data["bodies"].size() == 3);
  CHECK(data["bodies"][0]["name"] == "cart");
  CHECK(data["bodies"][2]["geoms"][0]["type"] == "capsule");
  std::vector<std::string> titles;
  for (const auto& c : data["charts"]) titles.push_back(c["title"]);
  CHECK(titles ==
        std::vector<std::string>{"Cart position and speed", "Pole angles", "Motor commands", "Neuron outputs"});
  // The cart's pose is the x observable of every tick.
  const auto pos = decode<double>(data["poses"]["pos"]);
  const std::size_t ticks = data["ticks"];
  REQUIRE(pos.size() == ticks * 3 * 3);
  const auto x = hinton::observable_index(rec.layout.observables, "x");
  for (std::size_t k = 0; k < ticks; ++k) CHECK(pos[k * 9] == rec.observables[k][x]);
}
