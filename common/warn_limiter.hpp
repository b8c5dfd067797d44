#pragma once
// One warning per key and interval, the rest counted: for refusals that repeat every few hundred
// milliseconds (a host of workers holding a key the server does not know), so the log names the
// problem once per interval instead of flooding. Time is passed in, so it is tested without a
// clock.
#include <chrono>
#include <map>
#include <string>

namespace isee {

class WarnLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  explicit WarnLimiter(Clock::duration interval) : interval_(interval) {}

  struct Verdict {
    bool warn = false;        // log it as a warning now (else at debug level)
    unsigned suppressed = 0;  // with warn: how many of this key were not warned about since the last
  };

  Verdict note(const std::string& key, Clock::time_point now) {
    auto& r = recent_[key];
    if (r.warned && now - r.last < interval_) {
      ++r.suppressed;
      return {false, 0};
    }
    const Verdict v{true, r.suppressed};
    r = {now, 0, true};
    return v;
  }

 private:
  struct Recent {
    Clock::time_point last;
    unsigned suppressed = 0;
    bool warned = false;
  };
  Clock::duration interval_;
  std::map<std::string, Recent> recent_;
};

}  // namespace isee
