#include "isee/analysis/spread.hpp"

#include <catch2/catch.hpp>

#include <vector>

TEST_CASE("spread: median and range over replicates, in any order", "[analysis][spread]") {
  const std::vector<double> odd{43.7, 39.1, 45.2};
  const auto s = isee::analysis::spread(odd);
  CHECK(s.n == 3);
  CHECK(s.median == 43.7);
  CHECK(s.min == 39.1);
  CHECK(s.max == 45.2);
  const std::vector<double> even{4, 1, 3, 2};
  const auto e = isee::analysis::spread(even);
  CHECK(e.median == 2.5);
  CHECK(e.min == 1);
  CHECK(e.max == 4);
  const std::vector<double> one{7};
  CHECK(isee::analysis::spread(one).median == 7);
  const auto none = isee::analysis::spread({});
  CHECK(none.n == 0);
  CHECK(none.median == 0);
}
