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

TEST_CASE("median counting misses: a replicate without the event is slower than every one with it",
          "[analysis][spread]") {
  using isee::analysis::median_counting_misses;
  const std::vector<double> two{205, 125};
  CHECK(median_counting_misses(two, 3) == 205.0);           // 125, 205, miss
  CHECK(median_counting_misses(two, 2) == 165.0);           // no miss: the plain median
  CHECK_FALSE(median_counting_misses(two, 4).has_value());  // 125, 205, miss, miss: the middle is a miss
  CHECK_FALSE(median_counting_misses(two, 5).has_value());
  const std::vector<double> three{3, 1, 2};
  CHECK(median_counting_misses(three, 4) == 2.5);  // 1, 2, 3, miss
  CHECK_FALSE(median_counting_misses({}, 3).has_value());
  CHECK_FALSE(median_counting_misses(three, 0).has_value());
  CHECK_FALSE(median_counting_misses(three, 2).has_value());  // more reached than replicates: no answer
}
