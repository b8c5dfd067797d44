// The settings a Reset carries do what they say, over the wire (isee.sim through SimService, the
// settings as the EpisodeSettings message): barriers stop a walking robot, sensor_noise 0 gives
// noise-free sensors, contact sensors off read a constant 0, substeps change the trajectory, and
// the scales (1.4, motor_speed 1.5) change the robot.
#include <catch2/catch.hpp>

#include <algorithm>

#include "proto/settings_codec.hpp"
#include "tests/wire/sim_fixture.hpp"
#include "yars/core/sine_gait.hpp"
#include "yars/wire/sim_service.hpp"

using namespace simtest;
using yars::wire::SimService;

namespace {

struct Episode {
  std::vector<std::vector<double>> sensors, observables;  // per tick, the step-0 observation first
  pb::EpisodeStatus status = pb::RUNNING;                 // of the last observation
};

// One episode over the wire: reset with `settings`, then `steps` ticks of the sine trot (or of
// zero commands: standing), or fewer if it ends (a fall).
Episode run(const isee::EpisodeSettings& settings, std::uint64_t seed, int steps, bool walk) {
  SimService s(aibo(), 1);
  const std::string key = "effects";
  auto call = [&](const pb::Request& r) { return s.handle_parsed({key}, {r}).at(0); };
  REQUIRE(call(hello_request()).has_welcome());
  pb::Request reset;
  add_reset(reset, 1, seed);
  isee::encode_settings(settings, *reset.mutable_commands(0)->mutable_reset());
  Episode e;
  auto keep = [&](const pb::Reply& reply) {
    INFO((reply.results(0).has_error() ? reply.results(0).error().text() : ""));
    REQUIRE(reply.results(0).has_observation());
    const auto& o = reply.results(0).observation();
    e.sensors.emplace_back(o.sensors().begin(), o.sensors().end());
    e.observables.emplace_back(o.observables().begin(), o.observables().end());
    e.status = o.status();
  };
  keep(call(reset));
  const auto& model = *aibo();
  for (int k = 0; k < steps && e.status == pb::RUNNING; ++k) {
    pb::Request step;
    const auto motors = walk ? yars::sine_gait_commands(model, k * model.control_period_s)
                             : std::vector<double>(s.robot().motors.size(), 0.0);
    add_step(step, 1, static_cast<std::uint64_t>(k), motors);
    keep(call(step));
  }
  return e;
}

std::size_t index_of(const std::vector<yars::ChannelInfo>& channels, const std::string& name) {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].name == name) return i;
  FAIL("no channel " << name);
  return 0;
}

}  // namespace

TEST_CASE("reset over the wire: a barrier stops a walking robot, flat ground does not", "[wire][effects]") {
  const auto ix = index_of(yars::describe(*aibo()).observables, "x");
  isee::EpisodeSettings flat;
  flat.sensor_noise = 0.0;
  const auto free = run(flat, 1, 625, true);
  CHECK(free.observables.back()[ix] > 0.8);
  auto wall = flat;
  wall.terrain = isee::EpisodeSettings::Terrain::Barriers;
  wall.barrier_height_m = 0.12;  // a wall, 12 cm high, its near face at 0.35 m
  wall.barrier_count = 1;
  wall.barrier_first_x_m = 0.35;
  const auto blocked = run(wall, 1, 625, true);
  double max_x = -1;
  for (const auto& o : blocked.observables) max_x = std::max(max_x, o[ix]);
  CHECK(max_x < 0.35);
}

TEST_CASE("reset over the wire: sensor_noise 0 gives noise-free sensors, noise gives noisy ones", "[wire][effects]") {
  isee::EpisodeSettings quiet;
  quiet.sensor_noise = 0.0;
  CHECK(run(quiet, 1, 50, false).sensors == run(quiet, 2, 50, false).sensors);  // the seed does not matter
  auto noisy = quiet;
  noisy.sensor_noise = 0.05;
  const auto a = run(noisy, 1, 50, false), b = run(noisy, 2, 50, false);
  CHECK(a.sensors != b.sensors);
  // The noise is on the sensors, not in the physics: the trunk stands the same.
  CHECK(a.observables == run(quiet, 1, 50, false).observables);
}

TEST_CASE("reset over the wire: contact sensors off read 0 while the paws carry the robot", "[wire][effects]") {
  const auto d = yars::describe(*aibo());
  std::vector<std::size_t> contacts;
  for (const auto* leg : {"rf", "rh", "lh", "lf"})
    contacts.push_back(index_of(d.sensors, std::string(leg) + ".contact"));
  isee::EpisodeSettings on;
  on.sensor_noise = 0.0;
  on.contact_sensors = true;
  auto off = on;
  off.contact_sensors = false;
  const auto with = run(on, 1, 250, false), without = run(off, 1, 250, false);
  double felt = 0;
  for (auto c : contacts) felt += with.sensors.back()[c];
  CHECK(felt >= 3.0);  // standing, (nearly) every paw switch closed
  for (const auto& tick : without.sensors)
    for (auto c : contacts) CHECK(tick[c] == 0.0);
  CHECK(with.observables == without.observables);  // the sensors are gone, not the paws
}

TEST_CASE("reset over the wire: substeps change the trajectory, the same substeps repeat it", "[wire][effects]") {
  isee::EpisodeSettings two, four;
  two.sensor_noise = four.sensor_noise = 0.0;
  two.substeps = 2;
  four.substeps = 4;
  const auto a = run(two, 1, 200, true), b = run(four, 1, 200, true);
  CHECK(a.observables != b.observables);
  CHECK(run(four, 1, 200, true).observables == b.observables);
}

TEST_CASE("reset over the wire: the scales of 1.4 change the robot", "[wire][effects]") {
  const auto iz = index_of(yars::describe(*aibo()).observables, "z");
  isee::EpisodeSettings nominal;
  nominal.sensor_noise = 0.0;
  auto limp = nominal;
  limp.scale_motor_strength = 0.0;
  const auto standing = run(nominal, 1, 250, false);
  const double stands = standing.observables.back()[iz];
  CHECK(standing.status == pb::RUNNING);
  const auto collapsed = run(limp, 1, 250, false);  // no torque: it sinks until it counts as fallen
  CHECK(collapsed.status == pb::FELL);
  CHECK(collapsed.observables.back()[iz] < stands - 0.03);
  auto heavy = nominal;
  heavy.scale_body_mass = 1.5;
  CHECK(run(heavy, 1, 250, false).observables.back()[iz] < stands);  // more weight on the servos
}

TEST_CASE("reset over the wire: scale.motor_speed (1.5) slows or speeds the servos", "[wire][effects]") {
  isee::EpisodeSettings nominal;
  nominal.sensor_noise = 0.0;
  auto slow = nominal, fast = nominal;
  slow.scale_motor_speed = 0.25;
  fast.scale_motor_speed = 4.0;
  // The same walking gait: slower servos lag its commands and cover less ground, faster ones
  // follow them at least as well; the same scale repeats itself.
  const auto ix = index_of(yars::describe(*aibo()).observables, "x");
  const double walked = run(nominal, 1, 300, true).observables.back()[ix];
  const double lagging = run(slow, 1, 300, true).observables.back()[ix];
  const auto quick = run(fast, 1, 300, true);
  CHECK(walked > 0.05);
  CHECK(lagging < 0.5 * walked);
  CHECK(quick.observables.back()[ix] > 0.8 * walked);
  CHECK(quick.observables != run(nominal, 1, 300, true).observables);
  CHECK(run(fast, 1, 300, true).observables == quick.observables);
}
