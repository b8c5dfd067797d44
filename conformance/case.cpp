#include "conformance/case.hpp"

namespace conformance {

const char* level_name(Level level) { return level == Level::Required ? "Required" : "Recommended"; }

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::Pass: return "PASS";
    case Outcome::Fail: return "FAIL";
    case Outcome::Skip: return "SKIP";
  }
  return "?";
}

CaseContext::CaseContext(const RunOptions& options, zmq::context_t& zmq, std::uint64_t& next_episode_id)
    : options_(options), zmq_(zmq), next_episode_id_(next_episode_id) {}

std::unique_ptr<Connection> CaseContext::connect(SocketKind kind) {
  return std::make_unique<Connection>(zmq_, options_.endpoint, options_.timeout, kind);
}

std::unique_ptr<Connection> CaseContext::greeted() {
  auto c = connect();
  welcome_ = c->greet();
  return c;
}

}  // namespace conformance
