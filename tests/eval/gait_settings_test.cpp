// The settings a gait file records (hinton/eval/gait_settings.hpp): round trip, validation naming
// the key, and flags winning over the file.
#include <catch2/catch.hpp>

#include "hinton/eval/gait_settings.hpp"

using namespace hinton;

TEST_CASE("gait settings: written to metadata and read back, unset ones absent", "[eval][gait]") {
  NetSpec net;
  net.metadata["evolved.seed"] = "7";  // other keys are left alone
  GaitSettings g;
  g.robot = "aibo-nopaws";
  g.sensor_noise = 0.01;
  g.contact_sensors = false;
  g.substeps = 4;
  g.net_updates_per_tick = 2;
  write_gait_settings(g, net);
  CHECK(net.metadata.at("robot") == "aibo-nopaws");
  CHECK(net.metadata.at("sim.sensor_noise") == "0.01");
  CHECK(net.metadata.at("sim.contact_sensors") == "false");
  CHECK(net.metadata.at("sim.substeps") == "4");
  CHECK(net.metadata.at("eval.net_updates_per_tick") == "2");
  CHECK(read_gait_settings(net) == g);
  CHECK(net.metadata.at("evolved.seed") == "7");

  write_gait_settings(GaitSettings{}, net);
  CHECK(net.metadata.size() == 1);
  CHECK(read_gait_settings(net) == GaitSettings{});
}

TEST_CASE("gait settings: a malformed value is an error naming the key and the value", "[eval][gait][errors]") {
  const std::vector<std::pair<std::string, std::string>> bad = {{"sim.sensor_noise", "loud"},
                                                                {"sim.sensor_noise", "-0.1"},
                                                                {"sim.sensor_noise", "0.01x"},
                                                                {"sim.contact_sensors", "yes"},
                                                                {"sim.substeps", "0"},
                                                                {"sim.substeps", "2.5"},
                                                                {"sim.substeps", "1001"},
                                                                {"eval.net_updates_per_tick", "-1"},
                                                                {"eval.net_updates_per_tick", "101"},
                                                                {"robot", ""}};
  for (const auto& [key, value] : bad) {
    INFO(key << " = " << value);
    NetSpec net;
    net.metadata[key] = value;
    CHECK_THROWS_WITH(read_gait_settings(net), Catch::Contains("'" + key + "'") && Catch::Contains("'" + value + "'"));
  }
}

TEST_CASE("gait settings: what the caller set wins, the rest comes from the file", "[eval][gait]") {
  GaitSettings g;
  g.robot = "arm";
  g.sensor_noise = 0.0;
  g.contact_sensors = false;
  g.substeps = 4;
  CHECK(gait_robot(g, "") == "arm");
  CHECK(gait_robot(g, "aibo") == "aibo");
  CHECK(gait_robot(GaitSettings{}, "") == "aibo");

  SimSettings sim;
  sim.sensor_noise = 0.05;  // a flag
  apply_gait_settings(g, sim);
  CHECK(sim.sensor_noise == 0.05);
  CHECK(sim.contact_sensors == false);
  CHECK(sim.substeps == 4u);
  SimSettings plain;
  apply_gait_settings(GaitSettings{}, plain);
  CHECK(plain == SimSettings{});
}
