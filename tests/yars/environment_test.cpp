// Environments and per-episode randomisation.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "test_util.hpp"
#include "yars/core/joint_mapping.hpp"

using namespace yars;

TEST_CASE("barriers: a wall the robot cannot climb stops it - low barriers change the walk", "[yars][environment]") {
  const auto m = test::aibo();
  EpisodeSpec flat;
  const auto free_run = test::run(m, flat, 625, test::sine_script(*m), true);
  REQUIRE(free_run.last.observables[0] > 0.8);  // walks 0.8+ m in 5 s on flat ground

  EpisodeSpec wall;
  wall.environment.terrain = Terrain::Barriers;
  wall.environment.barriers = {0.12, 0.05, 0.5, 1, 0.35};  // 12 cm high at x = 0.35 m
  const auto blocked = test::run(m, wall, 625, test::sine_script(*m), true);
  double max_x = -1;
  for (const auto& o : blocked.trace) max_x = std::max(max_x, o.observables[0]);
  CHECK(max_x < 0.35);  // the trunk's centre never passes the wall's near face

  EpisodeSpec low;
  low.environment.terrain = Terrain::Barriers;  // defaults: 1 cm high, every 25 cm from 0.3 m
  const auto bumpy = test::run(m, low, 625, test::sine_script(*m), true);
  CHECK(bumpy.hash != free_run.hash);
  // Identical to the flat run until the front paws reach the first barrier (paws are at most
  // ~0.1 m ahead of the centre of mass), different afterwards: the barriers act only by contact.
  std::size_t first_difference = 0;
  while (first_difference < bumpy.trace.size() &&
         bumpy.trace[first_difference].observables == free_run.trace[first_difference].observables)
    ++first_difference;
  REQUIRE(first_difference < bumpy.trace.size());
  CHECK(free_run.trace[first_difference].observables[0] > 0.3 - 0.1 - 0.017);
}

TEST_CASE("randomisation: same seed same outcome, other seed other outcome", "[yars][randomization]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.sensor_noise = 0.0;  // so only the randomisation can differ
  spec.randomization = {0.2, 0.2, 0.3, 0.05, 0.3, 0.1};
  spec.seed = 1;
  const auto a = test::run(m, spec, 300, test::sine_script(*m));
  const auto b = test::run(m, spec, 300, test::sine_script(*m));
  spec.seed = 2;
  const auto c = test::run(m, spec, 300, test::sine_script(*m));
  CHECK(a.hash == b.hash);
  CHECK(a.hash != c.hash);
  // Without randomisation and noise the seed does not matter at all.
  EpisodeSpec plain;
  plain.sensor_noise = 0.0;
  plain.seed = 1;
  const auto p1 = test::run(m, plain, 300, test::sine_script(*m));
  plain.seed = 2;
  CHECK(test::run(m, plain, 300, test::sine_script(*m)).hash == p1.hash);
}

TEST_CASE("randomisation: start pose offsets stay inside their bounds", "[yars][randomization]") {
  const auto m = test::aibo();
  const double x_zero = Episode(m, {}).observation().observables[0];
  bool any_joint_offset = false;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    EpisodeSpec spec;
    spec.seed = seed;
    spec.sensor_noise = 0.0;
    spec.randomization.start_position_m = 0.1;
    spec.randomization.start_yaw_rad = 0.5;
    spec.randomization.start_joint_rad = 0.2;
    Episode e(m, spec);
    const auto& o = e.observation();
    INFO("seed " << seed);
    CHECK(std::abs(o.observables[5]) <= 0.5);  // yaw
    CHECK(std::abs(o.observables[3]) < 0.3);   // roll/pitch come only from the joint offsets
    // The centre of mass moved by at most the position offset plus what yaw and joints shift.
    CHECK(std::abs(o.observables[0] - x_zero) < 0.1 * std::sqrt(2.0) + 0.03);
    for (int i = 0; i < 12; ++i) {
      const double q = o.observables[kObservablePoseCount + 3 * i];
      CHECK(std::abs(q) <= 0.2 + 1e-9);                             // joint offsets in [-r, r]
      CHECK(q >= m->dofs[i].lower - 1e-9);                          // and inside the range
      CHECK(o.sensors[i] == Approx(to_normalised(m->dofs[i], q)));  // read back by the sensors
      any_joint_offset = any_joint_offset || std::abs(q) > 0.05;
    }
  }
  CHECK(any_joint_offset);
}

TEST_CASE("randomisation: heavier bodies and weaker motors change the standing height", "[yars][randomization]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.sensor_noise = 0.0;
  spec.randomization.ground_friction = 0.5;
  spec.randomization.body_mass = 0.5;
  spec.randomization.motor_strength = 0.5;
  std::set<double> forces;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    spec.seed = seed;
    const auto r = test::run(m, spec, 250, test::zero_script(*m));
    const int first = test::index_of(describe(*m).observables, "rf.paw_force");
    double total = 0;
    for (int c = 0; c < 4; ++c) total += r.last.observables[first + c];
    forces.insert(std::round(total * 100) / 100);
    CHECK(total > 0.5 * m->total_mass() * 9.81);  // masses scaled within [0.5, 1.5]
    CHECK(total < 1.5 * m->total_mass() * 9.81);
  }
  CHECK(forces.size() == 4);  // the weight differs per seed
}

TEST_CASE("gravity_scale: without gravity the robot keeps its start height, with half it settles slower",
          "[yars][environment]") {
  const auto m = test::aibo();
  auto z_after = [&](std::optional<double> scale, int ticks) {
    EpisodeSpec spec;
    spec.gravity_scale = scale;
    Episode e(m, spec);
    const double z0 = e.observation().observables[2];
    std::vector<double> cmd(m->dofs.size(), 0.0);
    for (int k = 0; k < ticks; ++k) e.step(cmd);
    return z0 - e.observation().observables[2];  // how far the trunk sank
  };
  CHECK(std::abs(z_after(0.0, 10)) < 1e-9);
  // Standing still for 2 s, the robot drops through its start clearance and then presses into the
  // ground contact and its servos by an amount that goes with the weight it carries.
  const double full = z_after(std::nullopt, 250), half = z_after(0.5, 250);
  const double gap = m->start_clearance_m;
  CHECK(full - gap > 1e-4);
  const double ratio = (half - gap) / (full - gap);
  CHECK(ratio > 0.35);
  CHECK(ratio < 0.65);
  CHECK(z_after(1.0, 250) == full);  // 1 is the default
  EpisodeSpec bad;
  bad.gravity_scale = 11;
  CHECK_THROWS_WITH(Episode(m, bad), Catch::Contains("gravity_scale = 11 is outside [0, 10]"));
}

TEST_CASE("scale: a fixed heavier robot, weaker motors and a slippery floor do what they say", "[yars][environment]") {
  const auto m = test::aibo();
  const int first_force = test::index_of(describe(*m).observables, "rf.paw_force");
  auto standing = [&](const EpisodeSpec& spec) {  // total paw force and trunk height after 2 s
    const auto r = test::run(m, spec, 250, test::zero_script(*m));
    double total = 0;
    for (int c = 0; c < 4; ++c) total += r.last.observables[first_force + c];
    return std::pair{total, r.last.observables[2]};
  };
  EpisodeSpec nominal;
  nominal.sensor_noise = 0.0;
  const auto [weight, height] = standing(nominal);
  CHECK(weight == Approx(m->total_mass() * 9.81).epsilon(0.05));
  EpisodeSpec heavy = nominal;
  heavy.scale_body_mass = 1.5;
  CHECK(standing(heavy).first == Approx(1.5 * weight).epsilon(0.05));  // every body, exactly 1.5 times
  // Motors without strength cannot hold the pose: the robot sinks far below its standing height.
  EpisodeSpec limp = nominal;
  limp.scale_motor_strength = 0.0;
  CHECK(standing(limp).second < height - 0.03);
  EpisodeSpec one = nominal;
  one.scale_body_mass = 1.0;
  one.scale_motor_strength = 1.0;
  one.scale_ground_friction = 1.0;
  CHECK(test::run(m, one, 300, test::sine_script(*m)).hash == test::run(m, nominal, 300, test::sine_script(*m)).hash);
  // The sine gait walks on the nominal floor; on one without friction its paws slip in place.
  EpisodeSpec ice = nominal;
  ice.scale_ground_friction = 0.0;
  const double walked = test::run(m, nominal, 625, test::sine_script(*m), true).last.observables[0];
  const double slid = test::run(m, ice, 625, test::sine_script(*m), true).last.observables[0];
  CHECK(walked > 0.5);
  CHECK(std::abs(slid) < 0.5 * walked);
  EpisodeSpec bad = nominal;
  bad.scale_body_mass = 0.0;
  CHECK_THROWS_WITH(Episode(m, bad), Catch::Contains("scale.body_mass = 0 is outside (0, 10]"));
}
