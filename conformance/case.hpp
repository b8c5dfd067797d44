#pragma once
// One conformance case: a named, levelled check of an isee.sim simulator (docs/protocols/sim-conformance.md).
// A case body throws CaseFailure (with the reason) or CaseSkipped, or returns what it verified.
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "conformance/connection.hpp"

namespace conformance {

// Required = a MUST of docs/protocols/sim.md; Recommended = a SHOULD (or a MAY the farm relies on).
enum class Level { Required, Recommended };
enum class Outcome { Pass, Fail, Skip };

const char* level_name(Level level);
const char* outcome_name(Outcome outcome);

// The case cannot run against this simulator (e.g. a limit too large to exceed cheaply).
class CaseSkipped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Fails the running case with a formatted reason unless `condition` holds.
template <typename... Args>
void require(bool condition, fmt::format_string<Args...> format, Args&&... args) {
  if (!condition) throw CaseFailure(fmt::format(format, std::forward<Args>(args)...));
}

struct RunOptions {
  std::string endpoint;
  std::chrono::milliseconds timeout{5000};  // per reply
};

// What a case body gets: fresh connections, fresh episode ids and the simulator's description.
class CaseContext {
 public:
  CaseContext(const RunOptions& options, zmq::context_t& zmq, std::uint64_t& next_episode_id);

  const RunOptions& options() const { return options_; }

  // A new connection that has not said Hello yet.
  std::unique_ptr<Connection> connect(SocketKind kind = SocketKind::Dealer);
  // A new connection after a successful Hello (fails the case if the Hello is refused).
  std::unique_ptr<Connection> greeted();

  // An episode id never used before in this run (cases never share ids).
  std::uint64_t fresh_episode_id() { return next_episode_id_++; }

  // The Welcome of the last greeted() connection.
  const isee::sim::v1::Welcome& welcome() const { return welcome_; }
  std::size_t motor_count() const { return static_cast<std::size_t>(welcome_.robot().motors_size()); }

 private:
  const RunOptions& options_;
  zmq::context_t& zmq_;
  std::uint64_t& next_episode_id_;
  isee::sim::v1::Welcome welcome_;
};

struct Case {
  std::string name;  // e.g. "hello.wrong_major"
  Level level;
  std::string description;                       // one line: what is sent and expected
  std::function<std::string(CaseContext&)> run;  // returns what was verified
};

struct CaseResult {
  std::string name;
  Level level;
  Outcome outcome;
  std::string reason;
  double seconds = 0.0;
};

}  // namespace conformance
