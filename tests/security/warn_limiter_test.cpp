// The guard's one warning per peer host and reason per 10 s, with time passed in: no clock raced.
#include <catch2/catch.hpp>

#include "common/warn_limiter.hpp"

using isee::WarnLimiter;
using std::chrono::milliseconds;
using std::chrono::seconds;

TEST_CASE("warn limiter: the first of a key warns, the rest of its interval are counted", "[security][zap]") {
  WarnLimiter limiter(seconds(10));
  const WarnLimiter::Clock::time_point t0{seconds(1000)};
  auto v = limiter.note("host\nkey", t0);
  CHECK(v.warn);
  CHECK(v.suppressed == 0);
  for (int i = 1; i <= 3; ++i) CHECK_FALSE(limiter.note("host\nkey", t0 + milliseconds(100 * i)).warn);
  // Another key (another host or reason) has its own interval.
  CHECK(limiter.note("other\nkey", t0 + milliseconds(500)).warn);
  CHECK_FALSE(limiter.note("host\nkey", t0 + seconds(10) - milliseconds(1)).warn);
  // After the interval the next one warns again, with the count of those held back.
  v = limiter.note("host\nkey", t0 + seconds(10));
  CHECK(v.warn);
  CHECK(v.suppressed == 4);
  v = limiter.note("host\nkey", t0 + seconds(25));
  CHECK(v.warn);
  CHECK(v.suppressed == 0);
}

TEST_CASE("warn limiter: a key first seen at the clock's epoch still warns", "[security][zap]") {
  WarnLimiter limiter(seconds(10));
  CHECK(limiter.note("k", WarnLimiter::Clock::time_point{}).warn);
  CHECK_FALSE(limiter.note("k", WarnLimiter::Clock::time_point{} + seconds(1)).warn);
}
