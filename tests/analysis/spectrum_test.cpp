// Spectra on synthetic signals, and `isee fft` on the shipped CPG trot.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "isee/analysis/spectrum.hpp"
#include "tests/cli/run_binary.hpp"

using namespace isee::analysis;

namespace {

std::vector<double> sine(double hz, double amplitude, double phase_rad, double offset, double seconds, double rate) {
  std::vector<double> v;
  for (int k = 0; k < static_cast<int>(seconds * rate); ++k)
    v.push_back(offset + amplitude * std::sin(2 * M_PI * hz * k / rate + phase_rad));
  return v;
}

}  // namespace

TEST_CASE("a synthetic sine gives its frequency, amplitude and phase shifts", "[analysis][fft]") {
  const double rate = 125.0;
  const auto a = sine(1.9, 0.42, 0.0, 0.1, 5.0, rate);
  const auto t = dominant_tone(a, rate);
  CHECK(t.frequency_hz == Approx(1.9).margin(0.02));  // bins are 0.2 Hz apart: interpolated
  CHECK(t.amplitude == Approx(0.42).epsilon(0.01));
  // Lagging by 90, 180 and 270 degrees.
  const std::vector<std::vector<double>> s{a, sine(1.9, 0.3, -M_PI / 2, 0, 5.0, rate),
                                           sine(1.9, 0.2, -M_PI, 0, 5.0, rate),
                                           sine(1.9, 0.42, -1.5 * M_PI, 0, 5.0, rate)};
  const auto shifts = phase_shifts_deg(s);
  REQUIRE(shifts.size() == 4);
  CHECK(shifts[0] == Approx(0.0).margin(1e-6));
  CHECK(shifts[1] == Approx(90.0).margin(1.0));
  CHECK(shifts[2] == Approx(180.0).margin(1.0));
  CHECK(shifts[3] == Approx(270.0).margin(1.0));
  CHECK_THROWS(dominant_tone(std::vector<double>{1, 2, 3}, rate));
}

TEST_CASE("isee fft reports the CPG trot's oscillator at about 4 Hz with quadrature outputs", "[analysis][fft][cli]") {
  const auto o = clitest::run("isee", std::string("fft --net ") + ISEE_SOURCE_DIR +
                                          "/examples/gaits/cpg-trot.json --neuron 0 --neuron 1 --json");
  REQUIRE(o.code == 0);
  const std::string& json = o.out;
  auto number_after = [&](const std::string& key, std::size_t from) {
    const auto p = json.find(key, from);
    REQUIRE(p != std::string::npos);
    return std::stod(json.substr(p + key.size()));
  };
  const double f = number_after("\"frequency_hz\": ", 0);
  CHECK(f == Approx(3.96).margin(0.1));  // phi = 2 pi 4/125 with alpha 1.05
  const auto second = json.find("\"id\": 1");
  const double shift = number_after("\"phase_shift_deg\": ", second);
  CHECK(std::min(std::abs(shift - 90), std::abs(shift - 270)) < 5.0);  // SO(2): quadrature
  CHECK(number_after("\"amplitude\": ", 0) > 0.35);
}
