// Episode basics: the start pose, standing still, command validation, joint limits, falling.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/rng.hpp"
#include "test_util.hpp"
#include "yars/core/joint_mapping.hpp"

using namespace yars;

TEST_CASE("episode: step 0 is the zero pose, resting on the paws", "[yars][episode]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.sensor_noise = 0.0;
  Episode e(m, spec);
  const Observation& o = e.observation();
  CHECK(o.step == 0);
  CHECK(o.t == 0.0);
  CHECK_FALSE(o.done);
  REQUIRE(o.sensors.size() == 16);
  REQUIRE(o.observables.size() == describe(*m).observables.size());
  for (int i = 0; i < 12; ++i) CHECK(o.sensors[i] == Approx(0.0).margin(1e-9));
  // Legs straight down: shoulder at the trunk centre, thigh 0.08, paw centre 0.07 below the knee,
  // paw radius 0.017, 1 mm clearance; the head shifts the centre of mass up by 0.08*0.03/1.08.
  CHECK(o.observables[2] == Approx(0.08 + 0.07 + 0.017 + 0.001 + 0.08 * 0.03 / 1.08).margin(1e-9));
  CHECK(o.observables[0] == Approx(0.08 * 0.175 / 1.08).margin(1e-9));  // x of the centre of mass
}

TEST_CASE("episode: paw positions are the paws' lowest points, 1 mm up at step 0, on the ground when standing",
          "[yars][episode][paws]") {
  const auto m = test::aibo();
  const auto d = describe(*m);
  const auto r = test::run(m, {}, 125, test::zero_script(*m), true);
  for (const char* leg : {"rf", "rh", "lh", "lf"}) {
    const std::size_t ix = test::index_of(d.observables, std::string(leg) + ".paw_x");
    CHECK(d.observables[ix + 1].name == std::string(leg) + ".paw_y");
    CHECK(d.observables[ix + 2].name == std::string(leg) + ".paw_z");
    CHECK(r.trace[0].observables[ix + 2] == Approx(0.001).margin(1e-9));  // start clearance
    const auto& v = r.last.observables;
    CHECK(std::abs(v[ix + 2]) < 0.002);  // resting on the ground (soft contact: a little below 0)
    CHECK(d.observables[ix + 3].name == std::string(leg) + ".paw_vx");
    CHECK(std::hypot(v[ix + 3], v[ix + 4]) < 1e-3);  // standing: the paw does not slide
    CHECK(v[test::index_of(d.observables, std::string(leg) + ".paw_slip")] < 1e-3);
    CHECK((std::string(leg)[1] == 'f') == (v[ix] > v[0]));      // fore paws ahead of the trunk
    CHECK((std::string(leg)[0] == 'r') == (v[ix + 1] < v[1]));  // right paws at negative y
  }
}

TEST_CASE("episode: paw slip is the horizontal paw speed of a loaded paw, 0 in the air", "[yars][episode][paws]") {
  const auto m = test::aibo();
  const auto d = describe(*m);
  const auto r = test::run(m, {}, 375, test::sine_script(*m), true);
  std::size_t loaded = 0, sliding = 0;
  for (const char* leg : {"rf", "rh", "lh", "lf"}) {
    const std::size_t slip = test::index_of(d.observables, std::string(leg) + ".paw_slip");
    const std::size_t vx = test::index_of(d.observables, std::string(leg) + ".paw_vx");
    const std::size_t force = test::index_of(d.observables, std::string(leg) + ".paw_force");
    CHECK(d.observables[slip].unit == "m/s");
    CHECK(r.trace[0].observables[slip] == 0.0);  // step 0: 1 mm above the ground
    for (const auto& o : r.trace) {
      const auto& v = o.observables;
      if (v[force] > m->contact.threshold_n) {
        ++loaded;
        sliding += v[slip] > 1e-3;
        REQUIRE(v[slip] == Approx(std::hypot(v[vx], v[vx + 1])).margin(1e-12));
      } else {
        REQUIRE(v[slip] == 0.0);
      }
    }
  }
  CHECK(loaded > 375);  // paws carry the robot most of the time
  CHECK(sliding > 0);   // and a sine gait slides a little somewhere
}

TEST_CASE("episode: standing still with zero commands for 10 s", "[yars][episode][stand]") {
  const auto m = test::aibo();
  const auto r = test::run(m, {}, 1250, test::zero_script(*m), true);
  REQUIRE(r.last.status == EpisodeStatus::StepLimit);
  const double x0 = r.trace[0].observables[0], y0 = r.trace[0].observables[1];
  for (std::size_t k = 25; k < r.trace.size(); ++k) {  // after touching down
    const auto& v = r.trace[k].observables;
    REQUIRE(v[2] > 0.160);
    REQUIRE(v[2] < 0.172);
    REQUIRE(std::abs(v[3]) < 0.02);  // roll
    REQUIRE(std::abs(v[4]) < 0.02);  // pitch
  }
  const auto& end = r.last.observables;
  CHECK(std::hypot(end[0] - x0, end[1] - y0) < 0.005);  // no sliding
  CHECK(std::abs(end[5]) < 0.01);                       // no turning
  CHECK(std::hypot(end[6], end[7]) < 1e-3);             // at rest
}

TEST_CASE("episode: commands are validated and clamped", "[yars][episode][errors]") {
  const auto m = test::aibo();
  Episode e(m, {});
  std::vector<double> c(12, 0.0);
  CHECK_THROWS_AS(e.step(std::vector<double>(11, 0.0)), std::invalid_argument);
  CHECK_THROWS_WITH(e.step(std::vector<double>(13, 0.0)), Catch::Contains("expected 12") && Catch::Contains("13"));
  c[4] = std::nan("");
  CHECK_THROWS_WITH(e.step(c), Catch::Contains("rh2.cmd") && Catch::Contains("not finite"));
  c[4] = INFINITY;
  CHECK_THROWS_AS(e.step(c), std::invalid_argument);
  CHECK(e.observation().step == 0);  // rejected commands do not advance the episode
  c[4] = 1e9;                        // out of range: clamped to +1
  CHECK(e.step(c).step == 1);
}

TEST_CASE("episode: a done episode refuses further steps", "[yars][episode]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.max_steps = 3;
  Episode e(m, spec);
  const std::vector<double> c(12, 0.0);
  for (int k = 0; k < 3; ++k) e.step(c);
  CHECK(e.observation().done);
  CHECK(e.observation().status == EpisodeStatus::StepLimit);
  CHECK(e.observation().t == Approx(3 * 0.008));
  CHECK_THROWS_AS(e.step(c), std::logic_error);
  Episode moved = std::move(e);  // movable; the observation moves along
  CHECK(moved.observation().step == 3);
}

TEST_CASE("episode: bad specs are rejected naming the field", "[yars][episode][errors]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.randomization.body_mass = -0.1;
  CHECK_THROWS_WITH(Episode(m, spec), Catch::Contains("randomization.body_mass"));
  spec = {};
  spec.substeps = 0;
  CHECK_THROWS_WITH(Episode(m, spec), Catch::Contains("substeps"));
  spec = {};
  spec.sensor_noise = NAN;
  CHECK_THROWS_WITH(Episode(m, spec), Catch::Contains("sensor_noise"));
  spec = {};
  spec.fall_min_height_m = -1;
  CHECK_THROWS_WITH(Episode(m, spec), Catch::Contains("fall_min_height_m"));
  spec = {};
  spec.fall_max_tilt_rad = 4;
  CHECK_THROWS_WITH(Episode(m, spec), Catch::Contains("fall_max_tilt_rad"));
  spec = {};
  spec.environment.terrain = Terrain::Barriers;
  spec.environment.barriers.height_m = 0;
  CHECK_THROWS_WITH(Episode(m, spec), Catch::Contains("environment.barrier_height_m"));
  CHECK_THROWS_AS(Episode(nullptr, {}), std::invalid_argument);
}

TEST_CASE("episode: joints stay inside their stops under random and extreme commands", "[yars][episode][limits]") {
  const auto m = test::aibo();
  constexpr double kTolerance = 0.03;  // rad: stops are stiff constraints, not exact walls
  std::uint64_t ticks = 0;
  for (std::uint64_t seed = 1; ticks < 3000; ++seed) {
    isee::Rng rng(seed);
    const bool extreme = seed % 2 == 0;  // bang-bang at +-1 (and beyond) vs uniform random
    EpisodeSpec spec;
    spec.seed = seed;
    spec.max_steps = 500;
    Episode e(m, spec);
    while (!e.observation().done) {
      std::vector<double> c(12);
      for (double& v : c) v = extreme ? (rng.chance(0.5) ? 5.0 : -5.0) : rng.uniform(-1.0, 1.0);
      const Observation& o = e.step(c);
      ++ticks;
      for (int i = 0; i < 12; ++i) {
        const Dof& d = m->dofs[i];
        const double q = o.observables[kObservablePoseCount + 3 * i];
        INFO(d.name << " q " << q << " seed " << seed << " step " << o.step);
        REQUIRE(q >= d.stop_lower - kTolerance);
        REQUIRE(q <= d.stop_upper + kTolerance);
        REQUIRE(std::abs(o.sensors[i]) <= 1.0);
      }
      REQUIRE(o.status != EpisodeStatus::Diverged);
    }
  }
}

TEST_CASE("episode: splaying all legs makes the robot fall", "[yars][episode][fall]") {
  const auto m = test::aibo();
  // Motor 1 at +1 swings fore legs forward and hind legs backward: the trunk drops to the ground.
  const auto r = test::run(m, {}, 1000, [](const Observation&) {
    std::vector<double> c(12, 0.0);
    for (int leg = 0; leg < 4; ++leg) c[3 * leg] = 1.0;
    return c;
  });
  CHECK(r.last.status == EpisodeStatus::Fell);
  CHECK(r.last.done);
  CHECK(r.last.observables.back() == 1.0);  // "fell"
  CHECK(r.last.step < 1000);
  CHECK(r.last.observables[2] < m->fall.min_height_m);
}

TEST_CASE("episode: a start yaw far beyond the tilt threshold is not a fall, a tilted trunk is",
          "[yars][episode][fall]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.randomization.start_yaw_rad = M_PI;  // yaw is not tilt
  const auto r = test::run(m, spec, 100, test::zero_script(*m));
  CHECK(r.last.status == EpisodeStatus::StepLimit);
  // Left legs abducted fully, right legs straight: the robot rolls over to the right.
  const auto rolled = test::run(m, {}, 1000, [](const Observation&) {
    std::vector<double> c(12, 0.0);
    c[7] = c[10] = 1.0;  // lh2, lf2
    c[0] = c[9] = -1.0;  // fore legs back
    c[3] = c[6] = -1.0;  // hind legs forward
    return c;
  });
  CHECK(rolled.last.status == EpisodeStatus::Fell);
}

TEST_CASE("episode: the spec's fall thresholds replace the robot's", "[yars][episode][fall]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.fall_min_height_m = 0.18;  // above the standing height (0.17): standing counts as fallen
  Episode e(m, spec);
  const std::vector<double> zero(12, 0.0);
  Observation o = e.observation();
  for (int k = 0; k < 50 && !o.done; ++k) o = e.step(zero);
  CHECK(o.status == EpisodeStatus::Fell);
  spec = {};
  spec.fall_max_tilt_rad = 1e-6;  // any tilt at all
  Episode tilted(m, spec);
  o = tilted.observation();
  for (int k = 0; k < 200 && !o.done; ++k) o = tilted.step(zero);
  CHECK(o.status == EpisodeStatus::Fell);
  Episode plain(m, {});  // the robot's thresholds: standing is no fall
  o = plain.observation();
  for (int k = 0; k < 200; ++k) o = plain.step(zero);
  CHECK_FALSE(o.done);
}
