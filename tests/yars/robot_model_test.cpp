// The loaded Aibo against the thesis (Table 2.1, section 2.4.2) and docs/robot.md; the [-1, 1]
// mapping of section 2.5.2; describe().
#include <catch2/catch.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "test_util.hpp"
#include "yars/core/joint_mapping.hpp"

using namespace yars;

namespace {

const Geom& geom_of(const RobotModel& m, const std::string& link) {
  for (const Geom& g : m.geoms)
    if (g.link == link) return g;
  throw std::out_of_range(link);
}

const Dof& dof_of(const RobotModel& m, const std::string& name) {
  for (const Dof& d : m.dofs)
    if (d.name == name) return d;
  throw std::out_of_range(name);
}

}  // namespace

TEST_CASE("aibo: total mass 1.70 +- 0.05 kg, paws and shoulders included", "[yars][model]") {
  const auto m = test::aibo();
  CHECK(m->total_mass() == Approx(1.70).margin(0.05));
  CHECK(describe(*m).mass_kg == Approx(m->total_mass()));
  // Rigid parts are geometry, not bodies: trunk(+head) and per leg thigh and lower leg(+paw).
  CHECK(m->bodies.size() == 9);
  CHECK(m->joints.size() == 8);  // per leg one universal shoulder joint and one knee hinge
  CHECK(m->bodies[0].name == "trunk");
  CHECK(m->bodies[0].mass == Approx(1.08));  // trunk 1 kg + head 0.08 kg
}

TEST_CASE("aibo: body part dimensions follow thesis Table 2.1", "[yars][model]") {
  const auto m = test::aibo();
  const Geom& trunk = geom_of(*m, "trunk");
  CHECK(trunk.type == GeomType::Box);
  CHECK(trunk.size.x() == Approx(0.23));
  CHECK(trunk.size.y() == Approx(0.09));
  CHECK(trunk.size.z() == Approx(0.09));
  const Geom& head = geom_of(*m, "head");
  CHECK(head.size.x() == Approx(0.12));
  CHECK(head.size.y() == Approx(0.065));
  CHECK(head.size.z() == Approx(0.04));
  for (const char* leg : {"rf", "rh", "lh", "lf"}) {
    const Geom& thigh = geom_of(*m, std::string(leg) + "_thigh");
    CHECK(thigh.size.z() == Approx(0.08));
    CHECK(thigh.size.y() == Approx(0.03));
    CHECK(thigh.size.x() == Approx(0.04));
    const Geom& lower = geom_of(*m, std::string(leg) + "_lower");
    CHECK(lower.type == GeomType::Capsule);
    CHECK(lower.size.x() == Approx(0.02));  // radius
    CHECK(lower.size.y() == Approx(0.04));  // length
    CHECK(geom_of(*m, std::string(leg) + "_paw").type == GeomType::Sphere);
  }
  double thigh_mass = 0, lower_mass = 0;
  for (const Body& b : m->bodies) {
    if (b.name.find("_thigh") != std::string::npos) thigh_mass += b.mass;
    if (b.name.find("_lower") != std::string::npos) lower_mass += b.mass;
  }
  CHECK(thigh_mass == Approx(4 * 0.08));
  CHECK(lower_mass == Approx(4 * 0.075));
}

TEST_CASE("aibo: channel order, joint ranges and motor limits", "[yars][model]") {
  const auto m = test::aibo();
  const std::vector<std::string> order = {"rf1", "rf2", "rf3", "rh1", "rh2", "rh3",
                                          "lh1", "lh2", "lh3", "lf1", "lf2", "lf3"};
  REQUIRE(m->dofs.size() == order.size());
  for (std::size_t i = 0; i < order.size(); ++i) CHECK(m->dofs[i].name == order[i]);
  constexpr double kDeg = M_PI / 180.0;
  for (const Dof& d : m->dofs) {
    const bool fore = d.name[1] == 'f';
    const char motor = d.name[2];
    if (motor == '1') {
      CHECK(d.lower == Approx((fore ? -115 : -130) * kDeg).margin(1e-4));
      CHECK(d.upper == Approx((fore ? 130 : 115) * kDeg).margin(1e-4));
    } else if (motor == '2') {
      CHECK(d.lower == Approx(-0.1745));
      CHECK(d.upper == Approx(1.535));
    } else {
      CHECK(d.lower == Approx(-25 * kDeg).margin(1e-4));
      CHECK(d.upper == Approx(122 * kDeg).margin(1e-4));
    }
    CHECK(d.max_torque == Approx(0.43));
    CHECK(d.max_speed == Approx(286 * kDeg).margin(1e-4));
    CHECK(d.stop_lower < d.lower);
    CHECK(d.stop_upper > d.upper);
  }
}

TEST_CASE("mapping: negative half of the range onto [-1, 0], positive half onto [0, 1]", "[yars][mapping]") {
  const Dof& d = dof_of(*test::aibo(), "rf2");  // -0.1745 .. 1.535 rad
  CHECK(to_angle(d, -1.0) == Approx(-0.1745));
  CHECK(to_angle(d, -0.5) == Approx(-0.08725));
  CHECK(to_angle(d, 0.0) == 0.0);
  CHECK(to_angle(d, 0.5) == Approx(0.7675));
  CHECK(to_angle(d, 1.0) == Approx(1.535));
  CHECK(to_angle(d, 7.0) == Approx(1.535));  // clamped
  CHECK(to_angle(d, -7.0) == Approx(-0.1745));
  CHECK(to_normalised(d, -0.08725) == Approx(-0.5));
  CHECK(to_normalised(d, 0.7675) == Approx(0.5));
  for (double v = -1.0; v <= 1.0; v += 0.125) CHECK(to_normalised(d, to_angle(d, v)) == Approx(v).margin(1e-12));
  // A range that does not contain 0 maps linearly.
  Dof offset = d;
  offset.lower = 0.5;
  offset.upper = 1.5;
  CHECK(to_angle(offset, -1.0) == Approx(0.5));
  CHECK(to_angle(offset, 0.0) == Approx(1.0));
  CHECK(to_normalised(offset, 1.25) == Approx(0.5));
}

TEST_CASE("describe: channel names and layout", "[yars][model]") {
  const RobotDescription d = describe(*test::aibo());
  CHECK(d.robot == "aibo");
  CHECK(d.control_period_s == 0.008);
  REQUIRE(d.sensors.size() == 16);
  CHECK(d.sensors[0].name == "rf1.angle");
  CHECK(d.sensors[3].name == "rh1.angle");
  CHECK(d.sensors[11].name == "lf3.angle");
  CHECK(d.sensors[12].name == "rf.contact");
  CHECK(d.sensors[15].name == "lf.contact");
  REQUIRE(d.motors.size() == 12);
  CHECK(d.motors[0].name == "rf1.cmd");
  CHECK(d.motors[1].min_rad == Approx(-0.1745));
  CHECK(d.motors[1].max_rad == Approx(1.535));
  std::set<std::string> names;
  for (const auto& c : d.sensors) names.insert(c.name);
  for (const auto& c : d.motors) CHECK(names.insert(c.name).second);  // sensor and motor names distinct
  const std::vector<std::string> head = {"x", "y", "z", "roll", "pitch", "yaw", "vx", "vy", "vz"};
  for (std::size_t i = 0; i < head.size(); ++i) CHECK(d.observables[i].name == head[i]);
  CHECK(d.observables[kObservablePoseCount].name == "rf1.q");
  CHECK(d.observables[kObservablePoseCount + 1].name == "rf1.qd");
  CHECK(d.observables[kObservablePoseCount + 2].name == "rf1.torque");
  CHECK(test::index_of(d.observables, "rf.paw_force") == kObservablePoseCount + 36);
  CHECK(test::index_of(d.observables, "rf.paw_x") == kObservablePoseCount + 40);
  CHECK(test::index_of(d.observables, "lf.paw_vy") == kObservablePoseCount + 40 + 19);
  CHECK(test::index_of(d.observables, "rf.paw_slip") == kObservablePoseCount + 40 + 20);
  CHECK(test::index_of(d.observables, "lf.paw_slip") == kObservablePoseCount + 40 + 23);
  CHECK(d.observables[d.observables.size() - 2].name == "t");
  CHECK(d.observables.back().name == "fell");
}

// docs/robot.md's joint table is the spec: it must list the model's ranges.
TEST_CASE("docs/robot.md joint table equals the model", "[yars][model][docs]") {
  std::ifstream in(std::string(ISEE_SOURCE_DIR) + "/docs/robot.md");
  REQUIRE(in);
  std::map<std::string, std::pair<double, double>> table;
  std::string line;
  while (std::getline(in, line)) {
    // | rf1 | ... | lower rad | upper rad | ...
    if (line.rfind("| ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|')) {
      cell.erase(0, cell.find_first_not_of(' '));
      cell.erase(cell.find_last_not_of(' ') + 1);
      cells.push_back(cell);
    }
    if (cells.size() >= 4 && cells[0].size() == 5 && cells[0].front() == '`' && cells[0].back() == '`') {
      const std::string name = cells[0].substr(1, 3);
      table[name] = {std::stod(cells[2]), std::stod(cells[3])};
    }
  }
  const auto m = test::aibo();
  REQUIRE(table.size() == m->dofs.size());
  for (const Dof& d : m->dofs) {
    INFO(d.name);
    REQUIRE(table.count(d.name) == 1);
    CHECK(table[d.name].first == Approx(d.lower).margin(5e-5));
    CHECK(table[d.name].second == Approx(d.upper).margin(5e-5));
  }
}
