// SVG charts: well-formed XML with one polyline per series, labelled; `isee plot neurons`.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "isee/analysis/svg_plot.hpp"

using namespace isee::analysis;

namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}
bool well_formed(const std::string& path) {
  const std::string cmd =
      "/usr/bin/python3 -c \"import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])\" " + path;
  return std::system(cmd.c_str()) == 0;
}
}  // namespace

TEST_CASE("a chart renders as well-formed SVG with a polyline and a legend entry per series", "[analysis][plot]") {
  Chart c{"fitness <run> & co", "generation", "fitness", {}, true};
  c.series.push_back({"legs best", {0, 1, 2, 3}, {1, 4, 9, 16}});
  c.series.push_back({"legs mean", {0, 1, 2, 3}, {0.5, 1, 3, 5}});
  const auto svg = render_svg(c);
  CHECK(count(svg, "<polyline") == 2);
  CHECK(count(svg, "<circle") == 8);
  CHECK_THAT(svg, Catch::Contains("fitness &lt;run&gt; &amp; co") && Catch::Contains("legs mean"));
  const std::string path = "/tmp/isee-plot-" + std::to_string(::getpid()) + ".svg";
  std::ofstream(path) << svg;
  CHECK(well_formed(path));
  std::remove(path.c_str());
  CHECK_THROWS(render_svg(Chart{"", "", "", {{"bad", {1, 2}, {1}}}, false}));
  CHECK_THROWS(render_svg(Chart{}));
}

TEST_CASE("isee plot neurons draws the CPG's four outputs", "[analysis][plot][cli]") {
  const std::string path = "/tmp/isee-plot-cpg-" + std::to_string(::getpid()) + ".svg";
  const std::string cmd =
      std::string(ISEE_BIN_DIR) + "/isee plot neurons --net " + ISEE_SOURCE_DIR +
      "/experiments/networks/cpg-so2.json --neuron 0 --neuron 1 --neuron 2 --neuron 3 --seconds 2 --out " + path +
      " --log-level warn";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  CHECK(count(ss.str(), "<polyline") == 4);
  CHECK(well_formed(path));
  std::remove(path.c_str());
  const std::string bad = std::string(ISEE_BIN_DIR) + "/isee plot neurons --net " + ISEE_SOURCE_DIR +
                          "/experiments/networks/cpg-so2.json --neuron 99 --out /tmp/x.svg > /dev/null 2>&1";
  CHECK(WEXITSTATUS(std::system(bad.c_str())) == 1);
}
