// Sizes counted both ways: as the thesis counts (used inputs + hidden + outputs, its 22/44) and
// hidden + outputs, on hand-built networks.
#include <catch2/catch.hpp>

#include "isee/analysis/net_size.hpp"

using hinton::Role;
using isee::analysis::net_size;

TEST_CASE("net size: an unused input is not counted as the thesis counts, an input that feeds a synapse is",
          "[analysis]") {
  hinton::NetSpec net;
  net.neurons = {{1, Role::Input, 0, "rf1.angle", ""}, {2, Role::Input, 0, "rh1.angle", ""},
                 {3, Role::Input, 0, "@cpg_rf", ""},   {4, Role::Hidden, 0.1, "", ""},
                 {5, Role::Hidden, 0, "", ""},         {6, Role::Output, 0, "rf1.cmd", ""},
                 {7, Role::Output, 0, "rh1.cmd", ""}};
  net.synapses = {{1, 4, 0.5}, {3, 4, 1.0}, {3, 5, 0.1}, {4, 5, -0.2}, {5, 6, 1}, {4, 7, 1}, {6, 6, 0.3}};
  const auto s = net_size(net);
  CHECK(s.inputs == 3);
  CHECK(s.used_inputs == 2);  // input 2 feeds nothing
  CHECK(s.hidden == 2);
  CHECK(s.outputs == 2);
  CHECK(s.synapses == 7);
  CHECK(s.thesis_neurons() == 6);
  CHECK(s.hidden_and_outputs() == 4);
  CHECK(isee::analysis::describe_size(s) ==
        "6 neurons as the thesis counts (2 used inputs + 2 hidden + 2 outputs), 4 hidden + outputs, 7 synapses");
}

TEST_CASE("net size: an empty network and one with only outputs", "[analysis]") {
  CHECK(net_size({}).thesis_neurons() == 0);
  hinton::NetSpec net;
  net.neurons = {{0, Role::Output, 0.2, "shoulder.cmd", ""}};
  CHECK(net_size(net).thesis_neurons() == 1);
  CHECK(net_size(net).hidden_and_outputs() == 1);
}
