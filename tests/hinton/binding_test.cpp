// Binding input/output neurons to a robot's sensor and motor channels by name.
#include "hinton/core/binding.hpp"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "hinton/core/step.hpp"

using hinton::NetSpec;
using hinton::Role;

namespace {

NetSpec reflex() {
  NetSpec spec;
  spec.neurons = {{4, Role::Input, 0.0, "rf1.angle", ""},
                  {2, Role::Input, 0.0, "lh2.angle", ""},
                  {7, Role::Output, 0.0, "rf1.cmd", ""},
                  {9, Role::Output, 0.0, "lh2.cmd", ""}};
  spec.synapses = {{4, 7, -1.0}, {2, 9, 2.0}};
  return spec;
}

const std::vector<std::string> kSensors{"rf1.angle", "rf2.angle", "lh2.angle", "lh3.angle"};
const std::vector<std::string> kMotors{"lh2.cmd", "rf1.cmd", "rf2.cmd"};

}  // namespace

TEST_CASE("neurons bind to channels by name, extra channels are fine", "[hinton][binding]") {
  const auto net = hinton::compile(reflex());
  CHECK(hinton::binding_errors(net, kSensors, kMotors).empty());
  const auto binding = hinton::bind_channels(net, kSensors, kMotors);
  // Inputs in id order: 2 'lh2.angle' -> sensor 2, 4 'rf1.angle' -> sensor 0.
  CHECK(binding.input_sensor == std::vector<std::size_t>{2, 0});
  // Outputs in id order: 7 'rf1.cmd' -> motor 1, 9 'lh2.cmd' -> motor 0.
  CHECK(binding.output_motor == std::vector<std::size_t>{1, 0});
  CHECK(binding.n_sensor == 4);
  CHECK(binding.n_motor == 3);
}

TEST_CASE("gather and scatter move values through the binding", "[hinton][binding]") {
  const auto net = hinton::compile(reflex());
  const auto binding = hinton::bind_channels(net, kSensors, kMotors);
  hinton::NetState state(net);
  const std::vector<double> sensors{0.25, 9.0, -0.5, 9.0};
  std::vector<double> inputs(net.n_input());
  hinton::gather_inputs(binding, sensors, inputs);
  CHECK(inputs == std::vector<double>{-0.5, 0.25});
  hinton::step(net, state, inputs);
  std::vector<double> motors{7.0, 7.0, 7.0};
  hinton::scatter_outputs(binding, net, state, motors);
  CHECK(motors[0] == std::tanh(2.0 * -0.5));   // lh2.cmd
  CHECK(motors[1] == std::tanh(-1.0 * 0.25));  // rf1.cmd
  CHECK(motors[2] == 7.0);                     // rf2.cmd: no neuron, untouched
  std::vector<double> wrong(2);
  CHECK_THROWS_AS(hinton::scatter_outputs(binding, net, state, wrong), std::invalid_argument);
  CHECK_THROWS_AS(hinton::gather_inputs(binding, std::vector<double>(3), inputs), std::invalid_argument);
}

TEST_CASE("a neuron without its channel is an error naming it and the choices", "[hinton][binding]") {
  const auto net = hinton::compile(reflex());
  const std::vector<std::string> sensors{"rf2.angle", "lh2.angle"};
  const std::vector<std::string> motors{"rf1.cmd"};
  const auto errors = hinton::binding_errors(net, sensors, motors);
  REQUIRE(errors.size() == 2);
  CHECK(errors[0] == "input neuron 4 'rf1.angle' binds to no sensor channel; available: rf2.angle, lh2.angle");
  CHECK(errors[1] == "output neuron 9 'lh2.cmd' binds to no motor channel; available: rf1.cmd");
  CHECK_THROWS_WITH(hinton::bind_channels(net, sensors, motors),
                    Catch::Contains("input neuron 4 'rf1.angle'") && Catch::Contains("output neuron 9 'lh2.cmd'"));
  const std::vector<std::string> none;
  CHECK_THAT(hinton::binding_errors(net, none, motors)[0], Catch::EndsWith("available: (none)"));
}

TEST_CASE("duplicate channel names in the robot's lists are errors", "[hinton][binding]") {
  const auto net = hinton::compile(reflex());
  const std::vector<std::string> sensors{"rf1.angle", "lh2.angle", "rf1.angle"};
  const auto errors = hinton::binding_errors(net, sensors, kMotors);
  REQUIRE(errors.size() == 1);
  CHECK(errors[0] == "sensor channel #2 'rf1.angle' duplicates channel #0");
}
