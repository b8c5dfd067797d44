// isee robust's conditions (axes, their grids, how a value sets the episode) and its heat map.
#include <catch2/catch.hpp>

#include "isee/analysis/robustness.hpp"
#include "isee/analysis/svg_heat_map.hpp"

using namespace isee::analysis;
using Catch::Matchers::Contains;

TEST_CASE("robust: the default grids span the conditions the issue names", "[analysis][robust]") {
  const auto grids = default_grids();
  REQUIRE(grids.size() == 6);
  auto range = [&](RobustAxis axis) {
    for (const auto& g : grids)
      if (g.axis == axis) return std::pair{g.values.front(), g.values.back()};
    FAIL("no grid");
    return std::pair{0.0, 0.0};
  };
  CHECK(range(RobustAxis::BodyMass) == std::pair{0.8, 1.2});
  CHECK(range(RobustAxis::MotorStrength) == std::pair{0.6, 1.2});
  CHECK(range(RobustAxis::GroundFriction) == std::pair{0.6, 1.4});
  CHECK(range(RobustAxis::SensorNoise) == std::pair{0.0, 0.05});
  CHECK(range(RobustAxis::BarrierHeight) == std::pair{0.0, 2.0});
  CHECK(range(RobustAxis::ServoSpeed) == std::pair{0.6, 1.5});
  for (const auto& g : grids) {
    INFO(axis_name(g.axis));
    CHECK(axis_named(axis_name(g.axis)) == g.axis);
    // Every grid holds the value that leaves the episode unchanged, the reference of its table.
    CHECK(std::find(g.values.begin(), g.values.end(), nominal_value(g.axis)) != g.values.end());
  }
}

TEST_CASE("robust: an axis value sets its one setting of the episode", "[analysis][robust]") {
  isee::EpisodeSettings s;
  apply_axis(RobustAxis::BodyMass, 1.2, s);
  apply_axis(RobustAxis::MotorStrength, 0.6, s);
  apply_axis(RobustAxis::GroundFriction, 1.4, s);
  apply_axis(RobustAxis::SensorNoise, 0.03, s);
  apply_axis(RobustAxis::ServoSpeed, 0.8, s);
  CHECK(s.scale_motor_speed == 0.8);
  CHECK(s.scale_body_mass == 1.2);
  CHECK(s.scale_motor_strength == 0.6);
  CHECK(s.scale_ground_friction == 1.4);
  CHECK(s.sensor_noise == 0.03);
  CHECK(s.terrain == isee::EpisodeSettings::Terrain::Flat);
  apply_axis(RobustAxis::BarrierHeight, 1.5, s);
  CHECK(s.terrain == isee::EpisodeSettings::Terrain::Barriers);
  CHECK(s.barrier_height_m == Approx(0.015));
  apply_axis(RobustAxis::BarrierHeight, 0.0, s);  // 0 cm: flat ground, not barriers of no height
  CHECK(s.terrain == isee::EpisodeSettings::Terrain::Flat);
  CHECK_FALSE(s.barrier_height_m);
  CHECK(isee::settings_problems(s).empty());
}

TEST_CASE("robust: --axis values are parsed, and a bad one is named", "[analysis][robust][errors]") {
  const auto g = parse_axis_grid("strength=0.5,0.75,1");
  CHECK(g.axis == RobustAxis::MotorStrength);
  CHECK(g.values == std::vector<double>{0.5, 0.75, 1.0});
  CHECK(parse_axis_grid("barrier_cm=0,3").values == std::vector<double>{0.0, 3.0});
  CHECK_THROWS_WITH(parse_axis_grid("speed=1"), Contains("unknown axis 'speed'") && Contains("barrier_cm"));
  CHECK_THROWS_WITH(parse_axis_grid("strength"), Contains("is not AXIS=v1,v2"));
  CHECK_THROWS_WITH(parse_axis_grid("mass=1,x"), Contains("'x'") && Contains("is not a number"));
  CHECK_THROWS_WITH(parse_axis_grid("mass=1,,2"), Contains("is not a number"));
  CHECK_THROWS_WITH(parse_axis_grid("mass=0"), Contains("scale.body_mass = 0 is outside (0, 10]"));
  CHECK_THROWS_WITH(parse_axis_grid("friction=11"), Contains("scale.ground_friction = 11 is outside [0, 10]"));
  CHECK_THROWS_WITH(parse_axis_grid("noise=2"), Contains("sensor_noise = 2 is outside [0, 1]"));
  CHECK_THROWS_WITH(parse_axis_grid("barrier_cm=200"), Contains("environment.barrier_height_m = 2 is outside (0, 1]"));
  CHECK_THROWS_WITH(parse_axis_grid("barrier_cm=-1"), Contains("must be >= 0"));
}

TEST_CASE("heat map: one coloured cell per value, its number written in it, labels escaped", "[analysis][robust]") {
  HeatMap m;
  m.title = "speed <of> a & b";
  m.row_label = "x motor strength";
  m.column_label = "x ground friction";
  m.value_label = "cm/s";
  m.rows = {0.6, 1.0};
  m.columns = {0.8, 1.0, 1.2};
  m.value = {{1.5, 2.5, 3.5}, {40.25, 41.0, 42.0}};
  m.note = {{"5 fell", "", ""}, {"", "", ""}};
  const auto svg = render_heat_map_svg(m);
  std::size_t cells = 0;
  for (auto at = svg.find("class=\"cell\""); at != std::string::npos; at = svg.find("class=\"cell\"", at + 1)) ++cells;
  CHECK(cells == 6);
  CHECK_THAT(svg, Contains(">40.2<") || Contains(">40.3<"));
  CHECK_THAT(svg, Contains(">5 fell<") && Contains("speed &lt;of&gt; a &amp; b"));
  // The lowest value is the darkest end of the scale, the highest the brightest.
  CHECK_THAT(svg, Contains("fill=\"#440154\"") && Contains("fill=\"#fde725\""));
  // The image is wide enough for a title longer than its grid.
  m.title = std::string(200, 't');
  const auto wide = render_heat_map_svg(m);
  CHECK_THAT(wide, Contains("width=\"" + std::to_string(8 * 200 + 40) + "\""));
  m.value[1].pop_back();
  CHECK_THROWS_AS(render_heat_map_svg(m), std::invalid_argument);
}
