#pragma once
// Median and range of a measurement over replicates (seeds), as a paper reports it.
#include <cstddef>
#include <span>

namespace isee::analysis {

struct Spread {
  std::size_t n = 0;  // values it summarises
  double median = 0, min = 0, max = 0;
};

// The median (the mean of the two middle values for an even count), minimum and maximum; n = 0
// and zeros for no values.
Spread spread(std::span<const double> values);

}  // namespace isee::analysis
