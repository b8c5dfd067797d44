#pragma once
// Fitness as configurable terms over the simulator's channels, so new fitness functions need no
// code. The thesis's functions are term lists:
//   eq. 3.1  F = sum_t x(t)^2, taken signed (x*|x|) so walking backwards does not pay:
//            {SignedSquareSum, "x", 1}
//   eq. 3.2  F = sum_t x(t)^2 - alpha * c, c = direction changes of the leg motor commands:
//            {SignedSquareSum, "x", 1}, {DirectionChanges, "*.cmd", -alpha}
// A term may also read a named neuron of the controller (e.g. "@cpg_*", the coordination module's
// ports), so a fitness can judge what a module sends, not only what the robot does.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hinton {

enum class TermKind : std::uint8_t {
  Sum,               // sum over ticks of v
  SumOfSquares,      // sum of v^2
  SignedSquareSum,   // sum of v*|v|
  Final,             // v at the last tick
  Mean,              // mean of v over the ticks
  DirectionChanges,  // number of sign changes of the first difference of v
  // The test course's speed (isee speed) in cm/s: from the first counted tick (the flying start,
  // warmup_steps), the time until v has grown by `distance`, interpolated between ticks; if it
  // never has, the growth over the time walked. One channel, e.g. "x".
  CourseSpeed,
};

std::string_view term_kind_name(TermKind kind);  // "sum", "sum_of_squares", ...
std::optional<TermKind> term_kind_from_name(std::string_view name);

struct FitnessTerm {
  TermKind kind = TermKind::Sum;
  std::string channel;    // observable, motor, sensor or neuron name; '*' matches any run of characters
  double weight = 1.0;    // the term contributes weight * value
  std::string name;       // label; empty = "<kind>(<channel>)"
  double deadband = 0.0;  // DirectionChanges: a move counts once it exceeds this (hysteresis)
  double distance = 0.0;  // CourseSpeed: the course's length in the channel's unit (m), > 0
  // DirectionChanges: a rhythm up to this frequency is free. Each channel may change direction
  // 2 * free_hz times per second of counted time; only the changes beyond that count (0 = all).
  double free_hz = 0.0;
  bool operator==(const FitnessTerm&) const = default;
};

std::string term_label(const FitnessTerm& term);

// The channel lists a term can read: the simulator's, in its order, and the controller's neuron
// names by dense position (an unnamed neuron has an empty name and matches nothing).
struct ChannelSet {
  std::vector<std::string> observables;
  std::vector<std::string> motors;
  std::vector<std::string> sensors;
  std::vector<std::string> neurons;
  double tick_s = 0.0;  // the simulator's control period (CourseSpeed's clock)
};

enum class ChannelSource : std::uint8_t { Observable, Motor, Sensor, Neuron };

// A term resolved against the channels: every matching channel of the first list (observables,
// then motors, then sensors, then neurons) that has a match. A term over several channels adds
// their values.
struct BoundTerm {
  FitnessTerm term;
  ChannelSource source = ChannelSource::Observable;
  std::vector<std::size_t> channels;
  double tick_s = 0.0;  // ChannelSet::tick_s
};

// Throws std::invalid_argument naming the term when its channel matches nothing.
std::vector<BoundTerm> bind_terms(std::span<const FitnessTerm> terms, const ChannelSet& channels);

bool glob_match(std::string_view pattern, std::string_view text);

// Accumulates the terms of one trial over the ticks it is shown.
class TrialFitness {
 public:
  explicit TrialFitness(const std::vector<BoundTerm>& terms);

  // One counted tick: the observation's observables and sensors, the motor commands that led to
  // it, and the neuron outputs (by dense position) that computed those commands.
  void add_tick(std::span<const double> observables, std::span<const double> motors, std::span<const double> sensors,
                std::span<const double> neurons = {});

  // Weighted value of each term, and their sum (the trial's fitness).
  std::vector<double> term_values() const;
  double total() const;
  std::uint64_t ticks() const { return ticks_; }

 private:
  struct Acc {
    double sum = 0.0;
    double last = 0.0;
    double start = 0.0, progress = 0.0;  // CourseSpeed: the value at the first tick, growth since
    std::optional<double> course_time;   // CourseSpeed: when `distance` was covered (s)
    std::vector<double> prev;            // DirectionChanges: previous value per channel
    std::vector<int> prev_sign;          // sign of the previous non-deadband difference (0 = none yet)
    std::vector<std::uint64_t> changes;  // DirectionChanges: per channel
  };
  const std::vector<BoundTerm>* terms_;
  std::vector<Acc> acc_;
  std::uint64_t ticks_ = 0;
};

}  // namespace hinton
