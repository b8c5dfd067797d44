#pragma once
// The conditions of isee robust: where does a gait break? Each axis moves one setting of the
// episode away from the nominal robot (heavier, weaker motors as with low batteries - thesis
// 2.4.1 - another floor, noisier sensors, barriers, slower or faster servos); a map crosses two axes. Pure: naming,
// default grids and how a value sets the episode; the measuring is the caller's.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/episode_settings.hpp"

namespace isee::analysis {

enum class RobustAxis { BodyMass, MotorStrength, GroundFriction, SensorNoise, BarrierHeight, ServoSpeed };

struct AxisGrid {
  RobustAxis axis;
  std::vector<double> values;
};

// mass, strength, friction, noise, barrier_cm.
std::string_view axis_name(RobustAxis axis);
std::optional<RobustAxis> axis_named(std::string_view name);
std::string axis_names();  // "mass, strength, friction, noise, barrier_cm", for messages
// What a value means, for a table's header: "x body mass", "cm barrier height", ...
std::string_view axis_meaning(RobustAxis axis);
// The value that leaves the episode as it was: 1 for the scales, 0 cm of barriers (flat ground);
// for sensor noise 0, although the nominal noise is the robot's or the gait file's.
double nominal_value(RobustAxis axis);

// Body mass x0.8 ... 1.2, motor strength x0.6 ... 1.2, ground friction x0.6 ... 1.4, sensor noise
// 0 ... 5 %, barrier height 0 ... 2 cm.
std::vector<AxisGrid> default_grids();
AxisGrid default_grid(RobustAxis axis);

// Sets the axis's setting in `s` to `value`: a scale, the sensor noise sigma, or barriers of that
// height in cm (0 = flat ground).
void apply_axis(RobustAxis axis, double value, EpisodeSettings& s);

// "strength=0.6,0.8,1" -> the axis and its values; throws std::invalid_argument naming the problem
// (an unknown axis, a value that is not a number, a value its setting refuses).
AxisGrid parse_axis_grid(const std::string& text);

}  // namespace isee::analysis
