#pragma once
// What a --server case gets: fresh worker connections to the evolution server under test, its
// ledger counters (with --control) and the waits derived from the announced heartbeat.
#include <memory>
#include <string>

#include <zmq.hpp>

#include "conformance/farm/farm_case.hpp"
#include "conformance/farm/ledger_probe.hpp"
#include "conformance/farm/worker_link.hpp"

namespace farmconf {

struct ServerOptions {
  std::string endpoint;  // the server's ROUTER
  std::string control;   // its isee.control endpoint, optional
  std::string robot = "aibo";
  Ms timeout{5000};  // longest wait for one reply
};

class ServerContext {
 public:
  ServerContext(const ServerOptions& options, zmq::context_t& zmq, std::string case_name);

  const ServerOptions& options() const { return options_; }
  // A new connection that has not said Hello; `worker_id` empty picks a fresh one.
  std::unique_ptr<WorkerLink> link(const std::string& worker_id = "");
  LedgerProbe& ledger() { return ledger_; }
  // Long enough for a task to reach a new worker even if all pending tasks are leased to a
  // connection that must first be declared dead: the reply timeout plus two liveness intervals.
  Ms task_wait(const WorkerLink& l) const { return options_.timeout + 2 * l.dead_after(); }

 private:
  const ServerOptions& options_;
  zmq::context_t& zmq_;
  std::string case_name_;
  unsigned links_ = 0;
  LedgerProbe ledger_;
};

using ServerCase = FarmCase<ServerContext>;

std::vector<ServerCase> server_cases();

}  // namespace farmconf
