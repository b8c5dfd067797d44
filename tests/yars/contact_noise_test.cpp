// Sensors: Gaussian noise on the joint angles, the [-1, 1] mapping in the running simulation, and
// the paw contact switches.
#include <catch2/catch.hpp>

#include <cmath>

#include "test_util.hpp"
#include "yars/core/joint_mapping.hpp"

using namespace yars;

namespace {

// Sensor value minus the exact normalised angle, over all joint sensors of all steps.
std::vector<double> noise_samples(const test::RunResult& r, const RobotModel& m) {
  std::vector<double> out;
  for (const auto& o : r.trace)
    for (int i = 0; i < m.n_dof(); ++i)
      out.push_back(o.sensors[i] - to_normalised(m.dofs[i], o.observables[kObservablePoseCount + 3 * i]));
  return out;
}

}  // namespace

TEST_CASE("noise: mean 0 and sigma 0.01 (robot file default) while standing", "[yars][sensors][noise]") {
  const auto m = test::aibo();
  REQUIRE(m->sensor_noise == 0.01);
  EpisodeSpec spec;
  spec.seed = 17;
  const auto r = test::run(m, spec, 2000, test::zero_script(*m), true);
  const auto s = noise_samples(r, *m);
  REQUIRE(s.size() == 12 * 2001);
  double sum = 0, sq = 0;
  for (double v : s) sum += v;
  const double mean = sum / s.size();
  for (double v : s) sq += (v - mean) * (v - mean);
  const double sigma = std::sqrt(sq / (s.size() - 1));
  CHECK(std::abs(mean) < 3 * 0.01 / std::sqrt(static_cast<double>(s.size())) + 1e-5);
  CHECK(sigma == Approx(0.01).epsilon(0.02));
  // Consecutive samples are independent.
  double lag = 0;
  for (std::size_t k = 12; k < s.size(); ++k) lag += (s[k] - mean) * (s[k - 12] - mean);
  CHECK(std::abs(lag / sq) < 0.03);
}

TEST_CASE("noise: override sigma - 0 gives the exact mapping", "[yars][sensors][noise]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.sensor_noise = 0.05;
  auto s = noise_samples(test::run(m, spec, 500, test::zero_script(*m), true), *m);
  double sq = 0;
  for (double v : s) sq += v * v;
  CHECK(std::sqrt(sq / s.size()) == Approx(0.05).epsilon(0.05));
  spec.sensor_noise = 0.0;
  const auto exact = test::run(m, spec, 300, test::sine_script(*m), true);
  for (double v : noise_samples(exact, *m)) REQUIRE(v == 0.0);
}

TEST_CASE("mapping: a knee commanded to -0.5 / +0.5 reads -0.5 / +0.5", "[yars][sensors][mapping]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.sensor_noise = 0.0;
  for (double cmd : {-0.5, 0.5}) {
    INFO("command " << cmd);
    const auto r = test::run(m, spec, 250, [cmd](const Observation&) {
      std::vector<double> c(12, 0.0);
      c[2] = cmd;  // rf3: -25 .. 122 deg, asymmetric, so both halves are checked
      return c;
    });
    const Dof& knee = m->dofs[2];
    const double q = r.last.observables[kObservablePoseCount + 3 * 2];
    CHECK(q == Approx(to_angle(knee, cmd)).margin(0.02));  // servo error under load
    CHECK(r.last.sensors[2] == Approx(cmd).margin(0.03));
    CHECK((cmd < 0 ? q / knee.lower : q / knee.upper) == Approx(0.5).margin(0.03));
  }
}

TEST_CASE("contact: all paws closed while standing, forces carry the weight", "[yars][sensors][contact]") {
  const auto m = test::aibo();
  const auto r = test::run(m, {}, 250, test::zero_script(*m));
  const int first = test::index_of(describe(*m).observables, "rf.paw_force");
  double total = 0;
  for (int c = 0; c < 4; ++c) {
    CHECK(r.last.sensors[12 + c] == 1.0);
    CHECK(r.last.observables[first + c] > m->contact.threshold_n);
    total += r.last.observables[first + c];
  }
  CHECK(total == Approx(m->total_mass() * 9.81).epsilon(0.02));
}

TEST_CASE("contact: a raised paw opens its switch - in the air at step 0 all are open", "[yars][sensors][contact]") {
  const auto m = test::aibo();
  Episode e(m, {});
  for (int c = 0; c < 4; ++c) CHECK(e.observation().sensors[12 + c] == 0.0);  // 1 mm above the ground
  // Right hind knee bent 61 deg: the paw leaves the ground, the robot stands on the other three
  // (its centre of mass is ahead of the middle, inside the rf-lf-lh triangle).
  std::vector<double> c(12, 0.0);
  c[5] = 0.5;  // rh3
  for (int k = 0; k < 250; ++k) e.step(c);
  const Observation& o = e.observation();
  CHECK(o.sensors[13] == 0.0);
  CHECK(o.observables[test::index_of(describe(*m).observables, "rh.paw_force")] < m->contact.threshold_n);
  CHECK(o.sensors[12] == 1.0);
  CHECK(o.sensors[14] == 1.0);
  CHECK(o.sensors[15] == 1.0);
}

TEST_CASE("contact: switched off, the channels stay and read 0 - forces remain observable",
          "[yars][sensors][contact]") {
  const auto m = test::aibo();
  EpisodeSpec spec;
  spec.contact_sensors = false;
  const auto r = test::run(m, spec, 250, test::zero_script(*m));
  REQUIRE(r.last.sensors.size() == 16);
  for (int c = 0; c < 4; ++c) CHECK(r.last.sensors[12 + c] == 0.0);
  CHECK(r.last.observables[test::index_of(describe(*m).observables, "rf.paw_force")] > 1.0);
}
