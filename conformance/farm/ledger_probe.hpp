#pragma once
// The server's ledger counters, read over isee.control STATUS (farm.md 7) when farm-conformance
// is given --control: the only way to observe from outside that a duplicate or an unknown result
// was dropped and counted rather than accepted.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include <zmq.hpp>

namespace farmconf {

struct Ledger {
  std::uint64_t results = 0, duplicates = 0, stale = 0, reissued = 0;
};

// The counters from a STATUS reply's JSON ("ledger": {"results": N, ...}); nullopt if absent.
std::optional<Ledger> parse_ledger(const std::string& status_json);

class LedgerProbe {
 public:
  // An empty endpoint makes an unavailable probe (available() false).
  LedgerProbe(zmq::context_t& context, std::string endpoint, std::chrono::milliseconds timeout);
  bool available() const { return !endpoint_.empty(); }
  // STATUS now; fails the case if the server does not answer or the reply has no ledger.
  Ledger read();

 private:
  zmq::context_t& context_;
  std::string endpoint_;
  std::chrono::milliseconds timeout_;
};

}  // namespace farmconf
