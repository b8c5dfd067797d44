#pragma once
// Median and range of a measurement over replicates (seeds), as a paper reports it.
#include <cstddef>
#include <optional>
#include <span>

namespace isee::analysis {

struct Spread {
  std::size_t n = 0;  // values it summarises
  double median = 0, min = 0, max = 0;
};

// The median (the mean of the two middle values for an even count), minimum and maximum; n = 0
// and zeros for no values.
Spread spread(std::span<const double> values);

// The median over `replicates` of which only those in `reached` reached an event (a first gait, a
// solution), the others counting as slower than every one that did, as a paper reports a time
// to an event with failures; nullopt when the median falls on a replicate that did not reach it.
std::optional<double> median_counting_misses(std::span<const double> reached, std::size_t replicates);

}  // namespace isee::analysis
