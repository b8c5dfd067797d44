#include "hinton/eval/gait_settings.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/parse_number.hpp"

namespace hinton {
namespace {

constexpr const char* kRobot = "robot";
constexpr const char* kNoise = "sim.sensor_noise";
constexpr const char* kContact = "sim.contact_sensors";
constexpr const char* kSubsteps = "sim.substeps";
constexpr const char* kUpdates = "eval.net_updates_per_tick";

[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& why) {
  throw std::invalid_argument("metadata '" + key + "' = '" + value + "': " + why);
}

std::optional<std::uint32_t> read_count(const NetSpec& net, const char* key, std::uint32_t max) {
  const auto it = net.metadata.find(key);
  if (it == net.metadata.end()) return std::nullopt;
  const std::string& v = it->second;
  if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 9)
    bad(key, v, "must be a whole number");
  const auto n = static_cast<std::uint32_t>(std::stoul(v));
  if (n < 1 || n > max) bad(key, v, "must be in [1, " + std::to_string(max) + "]");
  return n;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

GaitSettings read_gait_settings(const NetSpec& net) {
  GaitSettings g;
  if (auto it = net.metadata.find(kRobot); it != net.metadata.end()) {
    if (it->second.empty()) bad(kRobot, it->second, "must name a robot");
    g.robot = it->second;
  }
  if (auto it = net.metadata.find(kNoise); it != net.metadata.end()) {
    const auto v = isee::parse_number(it->second);
    if (!v || !(*v >= 0.0 && *v <= 1.0)) bad(kNoise, it->second, "must be a number in [0, 1]");
    g.sensor_noise = *v;
  }
  if (auto it = net.metadata.find(kContact); it != net.metadata.end()) {
    if (it->second != "true" && it->second != "false") bad(kContact, it->second, "must be true or false");
    g.contact_sensors = it->second == "true";
  }
  g.substeps = read_count(net, kSubsteps, 1000);
  g.net_updates_per_tick = read_count(net, kUpdates, 100);
  return g;
}

void write_gait_settings(const GaitSettings& g, NetSpec& net) {
  auto put = [&](const char* key, const std::optional<std::string>& v) {
    if (v)
      net.metadata[key] = *v;
    else
      net.metadata.erase(key);
  };
  put(kRobot, g.robot);
  put(kNoise, g.sensor_noise ? std::optional(number_text(*g.sensor_noise)) : std::nullopt);
  put(kContact, g.contact_sensors ? std::optional<std::string>(*g.contact_sensors ? "true" : "false") : std::nullopt);
  put(kSubsteps, g.substeps ? std::optional(std::to_string(*g.substeps)) : std::nullopt);
  put(kUpdates, g.net_updates_per_tick ? std::optional(std::to_string(*g.net_updates_per_tick)) : std::nullopt);
}

std::string gait_robot(const GaitSettings& g, const std::string& explicit_robot) {
  if (!explicit_robot.empty()) return explicit_robot;
  return g.robot.value_or("aibo");
}

void apply_gait_settings(const GaitSettings& g, SimSettings& sim) {
  if (!sim.sensor_noise) sim.sensor_noise = g.sensor_noise;
  if (!sim.contact_sensors) sim.contact_sensors = g.contact_sensors;
  if (!sim.substeps) sim.substeps = g.substeps;
}

}  // namespace hinton
