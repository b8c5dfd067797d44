// What yars gives viewers: every body's pose (the root's is the observation's x, y, z), the
// barriers the environment places, and each geometry's colour from the URDF.
#include <catch2/catch.hpp>

#include <cmath>

#include "tests/yars/test_util.hpp"
#include "yars/core/robot_description.hpp"

using namespace yars;

TEST_CASE("body poses: one per body, the root's position is the observation's x, y, z at every tick", "[yars][view]") {
  const auto model = test::aibo();
  EpisodeSpec spec;
  spec.seed = 3;
  Episode episode(model, spec);
  const auto d = describe(*model);
  const int ix = test::index_of(d.observables, "x");
  std::vector<double> cmd(model->dofs.size(), 0.0);
  for (int k = 0; k < 200; ++k) {
    const auto poses = episode.body_poses();
    REQUIRE(poses.size() == model->bodies.size());
    const auto& o = episode.observation();
    CHECK(poses[0].pos.x() == o.observables[ix]);
    CHECK(poses[0].pos.y() == o.observables[ix + 1]);
    CHECK(poses[0].pos.z() == o.observables[ix + 2]);
    for (const auto& p : poses) CHECK(std::abs(p.quat.norm() - 1.0) < 1e-9);
    for (std::size_t m = 0; m < cmd.size(); ++m) cmd[m] = 0.5 * std::sin(0.1 * k + static_cast<double>(m));
    episode.step(cmd);
  }
}

TEST_CASE("body poses: a joint's motion moves its child body relative to the trunk", "[yars][view]") {
  const auto model = load_robot("arm");
  Episode episode(model, EpisodeSpec{});
  const auto before = episode.body_poses();
  std::vector<double> cmd(model->dofs.size(), 1.0);
  for (int k = 0; k < 100; ++k) episode.step(cmd);
  const auto after = episode.body_poses();
  REQUIRE(before.size() == 2);
  // The arm tilts towards +x: its centre moves forward of the base.
  CHECK(after[1].pos.x() - after[0].pos.x() > before[1].pos.x() - before[0].pos.x() + 0.05);
  CHECK(after[1].quat.angularDistance(before[1].quat) > 0.5);
}

TEST_CASE("barrier boxes: none on flat ground, on barriers the count, spacing and size of the spec", "[yars][view]") {
  EnvironmentSpec flat;
  CHECK(barrier_boxes(flat).empty());
  EnvironmentSpec env;
  env.terrain = Terrain::Barriers;
  env.barriers.count = 3;
  env.barriers.first_x_m = 0.5;
  env.barriers.spacing_m = 0.2;
  env.barriers.depth_m = 0.04;
  env.barriers.height_m = 0.02;
  const auto boxes = barrier_boxes(env);
  REQUIRE(boxes.size() == 3);
  for (int i = 0; i < 3; ++i) {
    CHECK(boxes[i].center[0] == Approx(0.5 + 0.2 * i + 0.02));
    CHECK(boxes[i].center[2] == Approx(0.01));
    CHECK(boxes[i].size[0] == Approx(0.04));
    CHECK(boxes[i].size[2] == Approx(0.02));
  }
}

TEST_CASE("geometry colours: the URDF's visual materials, a neutral grey without them", "[yars][view][loader]") {
  const auto aibo = test::aibo();
  bool trunk_white = false, paw_dark = false;
  for (const auto& g : aibo->geoms) {
    if (g.link == "trunk") trunk_white = g.rgba[0] > 0.9 && g.rgba[1] > 0.9 && g.rgba[3] == 1.0;
    if (g.link == "rf_paw") paw_dark = g.rgba[0] < 0.3;
  }
  CHECK(trunk_white);
  CHECK(paw_dark);
  for (const auto& g : load_robot("arm")->geoms) CHECK(g.rgba == Eigen::Vector4d(0.7, 0.7, 0.7, 1.0));
}
