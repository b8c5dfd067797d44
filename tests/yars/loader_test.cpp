// Robot files: names and paths, the no-paw variant, the second robot, any URDF, and clear errors
// for bad URDF and side files.
#include <catch2/catch.hpp>

#include "common/app.hpp"
#include "test_util.hpp"

using namespace yars;
using Catch::Matchers::Contains;

namespace {

std::string data(const std::string& file) { return std::string(ISEE_TESTDATA_DIR) + "/" + file; }

// The message of the InputError that loading `file` throws.
std::string load_error(const std::string& file) {
  try {
    load_robot(file);
  } catch (const isee::InputError& e) {
    return e.what();
  }
  FAIL("loading " << file << " did not throw isee::InputError");
  return {};
}

}  // namespace

TEST_CASE("loader: shipped robots load by name", "[yars][load]") {
  const auto names = known_robots();
  CHECK(std::find(names.begin(), names.end(), "aibo") != names.end());
  CHECK(std::find(names.begin(), names.end(), "aibo-nopaws") != names.end());
  CHECK(std::find(names.begin(), names.end(), "arm") != names.end());
  for (const auto& n : names) {
    INFO(n);
    CHECK(load_robot(n)->name == n);
  }
  CHECK_THAT(load_error("no-such-robot"), Contains("unknown robot 'no-such-robot'") && Contains("aibo"));
}

TEST_CASE("loader: aibo-nopaws has no paw geometry, same mass, sensors on the lower legs", "[yars][load]") {
  const auto paws = load_robot("aibo");
  const auto nopaws = load_robot("aibo-nopaws");
  CHECK(nopaws->total_mass() == Approx(paws->total_mass()));
  CHECK(nopaws->geoms.size() == paws->geoms.size() - 4);
  for (const Geom& g : nopaws->geoms) CHECK(g.link.find("_paw") == std::string::npos);
  REQUIRE(nopaws->contact_sensors.size() == 4);
  CHECK(nopaws->contact_sensors[0].link == "rf_lower");
  // It stands on its lower legs: all four contacts closed after a second.
  const auto r = test::run(nopaws, {}, 125, test::zero_script(*nopaws));
  for (int c = 12; c < 16; ++c) CHECK(r.last.sensors[c] == 1.0);
}

TEST_CASE("loader: a URDF path without side file loads with defaults", "[yars][load]") {
  const auto m = load_robot(data("ok_minimal.urdf"));
  CHECK(m->name == "minimal");
  CHECK(m->bodies.size() == 2);
  REQUIRE(m->dofs.size() == 1);
  CHECK(m->dofs[0].name == "hinge");
  CHECK(m->joints[0].type == JointType::Hinge);
  CHECK(m->geoms[1].type == GeomType::Cylinder);  // no capsule_links: a plain cylinder
  CHECK(m->sensor_noise == RobotModel{}.sensor_noise);
  CHECK(m->contact_sensors.empty());
  // The side file overrides name, noise and adds a contact sensor.
  const auto tuned = load_robot(data("ok_minimal_side.yaml"));
  CHECK(tuned->name == "tuned-minimal");
  CHECK(tuned->sensor_noise == 0.05);
  REQUIRE(tuned->contact_sensors.size() == 1);
  CHECK(describe(*tuned).sensors.back().name == "pole.contact");
}

TEST_CASE("loader: bad URDF files name the file and the element", "[yars][load][errors]") {
  CHECK_THAT(load_error(data("bad_mesh.urdf")), Contains("bad_mesh.urdf") && Contains("'pole'") && Contains("mesh"));
  CHECK_THAT(load_error(data("bad_prismatic.urdf")), Contains("bad_prismatic.urdf") && Contains("'slide'"));
  CHECK_THAT(load_error(data("bad_effort.urdf")), Contains("'hinge'") && Contains("effort"));
  CHECK_THAT(load_error(data("bad_massless.urdf")), Contains("'pole'") && Contains("no mass"));
  CHECK_THAT(load_error(data("malformed.urdf")), Contains("malformed.urdf") && Contains("not a valid URDF"));
  CHECK_THAT(load_error(data("missing.urdf")), Contains("missing.urdf") && Contains("not found"));
}

TEST_CASE("loader: bad side files name the file and the key", "[yars][load][errors]") {
  CHECK_THAT(load_error(data("bad_unknown_key.yaml")),
             Contains("bad_unknown_key.yaml") && Contains("'servo.kq'") && Contains("known: kp, kd"));
  CHECK_THAT(load_error(data("bad_type.yaml")), Contains("'physics.substeps'") && Contains("wrong type"));
  CHECK_THAT(load_error(data("bad_motors.yaml")), Contains("2 motors") && Contains("1 revolute"));
  CHECK_THAT(load_error(data("bad_sensor_link.yaml")), Contains("contact sensor 'foot'") && Contains("'toe'"));
  CHECK_THAT(load_error(data("missing_urdf.yaml")), Contains("missing_urdf.yaml") && Contains("does_not_exist.urdf"));
  CHECK_THAT(load_error(data("bad_noise.yaml")), Contains("'sensors.noise_sigma'") && Contains(">= 0"));
}

TEST_CASE("arm: the second robot loads and moves", "[yars][load][arm]") {
  const auto arm = load_robot("arm");
  REQUIRE(arm->dofs.size() == 1);
  const RobotDescription d = describe(*arm);
  CHECK(d.sensors[0].name == "shoulder.angle");
  CHECK(d.sensors[1].name == "tip.contact");
  CHECK(d.motors[0].name == "shoulder.cmd");
  EpisodeSpec spec;
  spec.sensor_noise = 0.0;
  for (double cmd : {0.8, -0.6}) {
    const auto r = test::run(arm, spec, 250, [cmd](const Observation&) { return std::vector<double>{cmd}; });
    INFO("command " << cmd);
    CHECK(r.last.sensors[0] == Approx(cmd).margin(0.02));
    CHECK(r.last.observables[kObservablePoseCount] == Approx(1.5 * cmd).margin(0.03));  // shoulder.q
    CHECK(r.last.status == EpisodeStatus::StepLimit);
  }
}

TEST_CASE("loader: two revolute joints through a massless link fuse into a universal joint", "[yars][load]") {
  const auto u = load_robot(data("two_axis_universal.urdf"));
  CHECK(u->bodies.size() == 2);
  REQUIRE(u->joints.size() == 1);
  CHECK(u->joints[0].type == JointType::Universal);
  CHECK(u->dofs[0].name == "j1");
  CHECK(u->dofs[1].name == "j2");
  const auto h = load_robot(data("two_axis_hinges.urdf"));
  CHECK(h->bodies.size() == 3);
  REQUIRE(h->joints.size() == 2);
  CHECK(h->joints[0].type == JointType::Hinge);
  CHECK(h->joints[1].type == JointType::Hinge);
  // Both move alike: each axis follows its command.
  EpisodeSpec spec;
  spec.sensor_noise = 0.0;
  for (const auto& m : {u, h}) {
    INFO(m->name);
    const auto r = test::run(m, spec, 250, [](const Observation&) { return std::vector<double>{0.3, -0.4}; });
    CHECK(r.last.observables[kObservablePoseCount] == Approx(0.3).margin(0.02));
    CHECK(r.last.observables[kObservablePoseCount + 3] == Approx(-0.4).margin(0.02));
  }
  CHECK_THAT(load_error(data("bad_two_axis_skew.urdf")), Contains("'mid'") && Contains("no mass"));
}
