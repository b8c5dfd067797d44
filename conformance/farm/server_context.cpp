#include "conformance/farm/server_context.hpp"

#include <fmt/format.h>
#include <unistd.h>

namespace farmconf {

ServerContext::ServerContext(const ServerOptions& options, zmq::context_t& zmq, std::string case_name)
    : options_(options), zmq_(zmq), case_name_(std::move(case_name)), ledger_(zmq, options.control, options.timeout) {}

std::unique_ptr<WorkerLink> ServerContext::link(const std::string& worker_id) {
  const auto id =
      worker_id.empty() ? fmt::format("farm-conformance/{}/{}/{}", ::getpid(), case_name_, ++links_) : worker_id;
  return std::make_unique<WorkerLink>(zmq_, options_.endpoint, options_.timeout, id, options_.robot);
}

}  // namespace farmconf
