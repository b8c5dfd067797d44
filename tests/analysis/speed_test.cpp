// The test course measurement on synthetic trajectories, and `isee speed` on the shipped
// hand-designed trot.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "isee/analysis/speed.hpp"
#include "tests/cli/run_binary.hpp"

using namespace isee::analysis;

namespace {

// Constant velocity v (m/s) along a heading that turns at w (rad/s), sampled every 8 ms.
std::vector<Pose> walk(double v, double w, double seconds, double x0 = 0) {
  std::vector<Pose> out;
  double x = x0, y = 0, yaw = 0;
  for (int k = 0; k * 0.008 <= seconds + 1e-9; ++k) {
    out.push_back({k * 0.008, x, y, yaw});
    x += v * std::cos(yaw) * 0.008;
    y += v * std::sin(yaw) * 0.008;
    yaw += w * 0.008;
  }
  return out;
}

}  // namespace

TEST_CASE("a steady walk of 0.25 m/s measures 25 cm/s over the course after the flying start", "[analysis][speed]") {
  auto traj = walk(0.25, 0.0, 10.0, 0.4);
  const auto r = measure_course(traj, CourseSpec{3.0, 1.0});
  CHECK(r.reached);
  CHECK(r.time_s == Approx(4.0).epsilon(1e-9));
  CHECK(r.speed_cm_s == Approx(25.0).epsilon(1e-9));
  CHECK(r.drift_deg_per_m == Approx(0.0).margin(1e-12));
  CHECK(r.lateral_m == Approx(0.0).margin(1e-12));
}

TEST_CASE("heading drift per metre and sideways displacement are reported", "[analysis][speed]") {
  const double w = 2.0 * M_PI / 180.0 * 0.3;  // 0.6 deg/s at 0.3 m/s: 2 deg per metre
  const auto r = measure_course(walk(0.3, w, 20.0), CourseSpec{1.0, 1.0});
  CHECK(r.reached);
  CHECK(r.drift_deg_per_m == Approx(2.0).epsilon(0.01));
  CHECK(r.lateral_m > 0);
}

TEST_CASE("a walk too slow for the course reports its speed as not reached", "[analysis][speed]") {
  const auto r = measure_course(walk(0.02, 0.0, 10.0), CourseSpec{3.0, 1.0});
  CHECK_FALSE(r.reached);
  CHECK(r.speed_cm_s == Approx(2.0).epsilon(1e-6));
  CHECK(r.time_s == Approx(7.0).epsilon(1e-6));
  CHECK_THROWS_WITH(measure_course(walk(0.3, 0.0, 2.0), CourseSpec{3.0, 1.0}), Catch::Contains("flying start"));
}

TEST_CASE("isee speed measures the shipped hand-designed trot as walking", "[analysis][speed][cli]") {
  const auto o = clitest::run(
      "isee", std::string("speed --net ") + ISEE_SOURCE_DIR + "/examples/gaits/cpg-trot.json --runs 2 --json");
  REQUIRE(o.code == 0);
  const std::string& json = o.out;
  CHECK_THAT(json, Catch::Contains("\"mean_cm_s\": ") && Catch::Contains("\"runs\": [") &&
                       Catch::Contains("\"drift_deg_per_m\": "));
  const double mean = std::stod(json.substr(json.find("\"mean_cm_s\": ") + 13));
  CHECK(mean > 30.0);  // measured 36.8 cm/s
  CHECK(mean < 60.0);
}
