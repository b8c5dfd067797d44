// DOT output in the thesis' Fig. 2.2 conventions, and SVG rendering through Graphviz.
#include "hinton/io/net_dot.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/app.hpp"

using hinton::NetSpec;
using hinton::Role;

namespace {

NetSpec fig_2_2() {
  NetSpec spec;
  spec.name = "fig 2.2";
  spec.neurons = {{0, Role::Input, 0.0, "rf1.angle", ""},
                  {1, Role::Hidden, 0.25, "", "leg \"a\""},
                  {2, Role::Output, 0.0, "rf1.cmd", "leg \"a\""}};
  spec.synapses = {{0, 1, 0.123456}, {1, 2, -1.5}, {1, 1, 12345.0}, {2, 1, 0.0}};
  return spec;
}

}  // namespace

TEST_CASE("DOT colours neurons and synapses as in thesis Fig. 2.2", "[hinton][dot]") {
  const std::string dot = hinton::net_to_dot(fig_2_2());
  CHECK_THAT(dot, Catch::StartsWith("digraph \"fig 2.2\" {"));
  CHECK_THAT(dot, Catch::Contains("node [shape=circle, style=filled"));
  CHECK_THAT(dot, Catch::Contains("n0 [label=\"0\\nrf1.angle\", fillcolor=red"));
  CHECK_THAT(dot, Catch::Contains("n1 [label=\"1\", fillcolor=blue"));
  CHECK_THAT(dot, Catch::Contains("n2 [label=\"2\\nrf1.cmd\", fillcolor=green"));
  CHECK_THAT(dot, Catch::Contains("n0 -> n1 [color=red, fontcolor=red, label=\"0.123\"]"));
  CHECK_THAT(dot, Catch::Contains("n1 -> n2 [color=blue, fontcolor=blue, label=\"-1.5\"]"));
  CHECK_THAT(dot, Catch::Contains("n1 -> n1 [color=red, fontcolor=red, label=\"1.23e+04\"]"));  // self-loop
  CHECK_THAT(dot, Catch::Contains("n2 -> n1 [color=gray"));
}

TEST_CASE("DOT clusters neurons by module and escapes names", "[hinton][dot]") {
  const std::string dot = hinton::net_to_dot(fig_2_2());
  const auto cluster = dot.find("subgraph cluster_0 {");
  REQUIRE(cluster != std::string::npos);
  CHECK_THAT(dot, Catch::Contains("label=\"leg \\\"a\\\"\";"));
  // Both module members sit inside the cluster, the input outside it.
  const auto close = dot.find("  }\n", cluster);
  CHECK(dot.find("n1 [", cluster) < close);
  CHECK(dot.find("n2 [", cluster) < close);
  CHECK(dot.find("n0 [") < cluster);
  CHECK(dot.find("subgraph cluster_1") == std::string::npos);
}

TEST_CASE("render_svg writes an SVG with Graphviz, or says dot is missing", "[hinton][dot]") {
  const auto svg =
      std::filesystem::temp_directory_path() / ("hinton_net_dot_test_" + std::to_string(::getpid()) + ".svg");
  std::filesystem::remove(svg);
  if (std::system("command -v dot > /dev/null 2>&1") == 0) {
    hinton::render_svg(hinton::net_to_dot(fig_2_2()), svg);
    std::ifstream in(svg);
    std::stringstream text;
    text << in.rdbuf();
    CHECK_THAT(text.str(), Catch::Contains("<svg") && Catch::Contains("rf1.cmd"));
    std::filesystem::remove(svg);
    CHECK_THROWS_AS(hinton::render_svg("digraph { broken", svg), isee::InputError);
  }
  const char* old_path = std::getenv("PATH");
  const std::string saved = old_path ? old_path : "";
  ::setenv("PATH", "/nonexistent", 1);
  CHECK_THROWS_WITH(hinton::render_svg("digraph {}", svg), Catch::Contains("Graphviz 'dot' is not installed"));
  ::setenv("PATH", saved.c_str(), 1);
}
