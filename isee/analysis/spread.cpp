#include "isee/analysis/spread.hpp"

#include <algorithm>
#include <vector>

namespace isee::analysis {

Spread spread(std::span<const double> values) {
  Spread s;
  s.n = values.size();
  if (values.empty()) return s;
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  s.median = v.size() % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
  s.min = v.front();
  s.max = v.back();
  return s;
}

std::optional<double> median_counting_misses(std::span<const double> reached, std::size_t replicates) {
  if (replicates == 0 || reached.size() > replicates) return std::nullopt;
  std::vector<double> v(reached.begin(), reached.end());
  std::sort(v.begin(), v.end());
  const std::size_t mid = replicates / 2;  // the misses sort after v's end
  if (mid >= v.size()) return std::nullopt;
  return replicates % 2 ? v[mid] : 0.5 * (v[mid - 1] + v[mid]);
}

}  // namespace isee::analysis
