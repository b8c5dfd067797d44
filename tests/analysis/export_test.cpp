// `isee export`: the generated C header compiles as C99 with no dependency but libm and computes
// what the library computes (pre-processing, network, post-processing) to 1e-12.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "hinton/core/binding.hpp"
#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"
#include "hinton/core/step.hpp"
#include "isee/analysis/export_c.hpp"

using namespace isee::analysis;

namespace {

hinton::NetSpec recurrent_net() {
  hinton::NetSpec n;
  n.name = "test";
  n.neurons = {{0, hinton::Role::Input, 0, "j1.angle", ""},   {1, hinton::Role::Input, 0, "touch", ""},
               {5, hinton::Role::Hidden, 0.1, "", ""},        {6, hinton::Role::Hidden, -0.2, "", ""},
               {7, hinton::Role::Output, 0.05, "j1.cmd", ""}, {8, hinton::Role::Output, 0.0, "j2.cmd", ""}};
  n.synapses = {{0, 5, 1.3}, {1, 5, -0.7}, {5, 5, 0.9}, {5, 6, 1.1}, {6, 5, -0.8},
                {6, 7, 1.7}, {5, 8, -1.2}, {8, 8, 0.4}, {0, 7, 0.3}};
  return n;
}

// The robot's sensors in radians/raw units at tick k.
std::vector<double> sensors_at(int k) { return {0.8 * std::sin(0.3 * k), (k / 7) % 2 ? 1.0 : 0.0, 0.0}; }

double to_unit(double v, double lo, double hi) {
  const double u = v < 0 ? -v / lo : v / hi;
  return std::clamp(u, -1.0, 1.0);
}

}  // namespace

TEST_CASE("the exported C controller equals the library to 1e-12", "[analysis][export]") {
  ExportTarget t;
  t.robot = "test";
  t.sensors = {"j1.angle", "touch", "j2.angle"};
  t.motors = {"j2.cmd", "j1.cmd", "j3.cmd"};
  t.joints = {{"j1.angle", "j1.cmd", -2.0, 1.5}, {"j2.angle", "j2.cmd", -0.5, 1.0}, {"", "j3.cmd", -1.0, 1.0}};
  const auto net = recurrent_net();
  const std::string dir = "/tmp/isee-export-" + std::to_string(::getpid());
  std::system(("mkdir -p " + dir).c_str());
  {
    std::ofstream(dir + "/ctrl.h") << export_c_header(net, t, "ctrl");
    std::ofstream c(dir + "/main.c");
    c << "#include <stdio.h>\n#include <math.h>\n#include \"ctrl.h\"\nint main(void) {\n  double s[3], m[3];\n  int "
         "k;\n"
         "  ctrl_reset();\n  for (k = 0; k < 60; ++k) {\n    s[0] = 0.8 * sin(0.3 * k); s[1] = (k / 7) % 2 ? 1.0 : "
         "0.0; s[2] = 0.0;\n"
         "    ctrl_step(s, m);\n    printf(\"%.17g %.17g %.17g\\n\", m[0], m[1], m[2]);\n  }\n  return 0;\n}\n";
  }
  const std::string build = "cc -std=c99 -Wall -Wextra -pedantic -Werror -O2 -I" + dir + " " + dir + "/main.c -o " +
                            dir + "/ctrl -lm 2> " + dir + "/cc.log";
  REQUIRE(std::system(build.c_str()) == 0);
  REQUIRE(std::system((dir + "/ctrl > " + dir + "/out.txt").c_str()) == 0);
  std::ifstream in(dir + "/out.txt");

  // The same through the library: pre-process, step, post-process.
  const auto compiled = hinton::compile(net);
  const auto binding = hinton::bind_channels(compiled, t.sensors, t.motors);
  hinton::NetState state(compiled);
  std::vector<double> inputs(compiled.n_input()), motors(3, 0.0);
  for (int k = 0; k < 60; ++k) {
    auto raw = sensors_at(k);
    std::vector<double> unit{to_unit(raw[0], -2.0, 1.5), raw[1], to_unit(raw[2], -0.5, 1.0)};
    hinton::gather_inputs(binding, unit, inputs);
    hinton::step(compiled, state, inputs);
    std::fill(motors.begin(), motors.end(), 0.0);
    hinton::scatter_outputs(binding, compiled, state, motors);
    const double expect[3] = {motors[0] < 0 ? -motors[0] * -0.5 : motors[0] * 1.0,
                              motors[1] < 0 ? -motors[1] * -2.0 : motors[1] * 1.5, 0.0};
    double got[3];
    REQUIRE(in >> got[0] >> got[1] >> got[2]);
    for (int i = 0; i < 3; ++i) CHECK(got[i] == Approx(expect[i]).margin(1e-12));
  }
  std::system(("rm -rf " + dir).c_str());
}

TEST_CASE("export refuses a network that does not bind to the robot", "[analysis][export]") {
  ExportTarget t;
  t.sensors = {"a"};
  t.motors = {"b.cmd"};
  CHECK_THROWS_WITH(export_c_header(recurrent_net(), t, "x"), Catch::Contains("j1.angle"));
}
