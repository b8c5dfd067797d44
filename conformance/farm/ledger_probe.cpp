#include "conformance/farm/ledger_probe.hpp"

#include <fmt/format.h>

#include <regex>

#include "conformance/farm/farm_case.hpp"
#include "proto/farm.pb.h"

namespace farmconf {

std::optional<Ledger> parse_ledger(const std::string& status_json) {
  const auto at = status_json.find("\"ledger\"");
  if (at == std::string::npos) return std::nullopt;
  const auto end = status_json.find('}', at);
  const std::string body = status_json.substr(at, end == std::string::npos ? std::string::npos : end - at);
  auto field = [&](const char* key) -> std::optional<std::uint64_t> {
    std::smatch m;
    if (!std::regex_search(body, m, std::regex(fmt::format("\"{}\"\\s*:\\s*([0-9]+)", key)))) return std::nullopt;
    return std::stoull(m[1].str());
  };
  const auto results = field("results"), duplicates = field("duplicates"), stale = field("stale"),
             reissued = field("reissued");
  if (!results || !duplicates || !stale || !reissued) return std::nullopt;
  return Ledger{*results, *duplicates, *stale, *reissued};
}

LedgerProbe::LedgerProbe(zmq::context_t& context, std::string endpoint, std::chrono::milliseconds timeout)
    : context_(context), endpoint_(std::move(endpoint)), timeout_(timeout) {}

Ledger LedgerProbe::read() {
  namespace fpb = isee::farm::v1;
  zmq::socket_t req(context_, zmq::socket_type::req);
  req.set(zmq::sockopt::linger, 0);
  req.connect(endpoint_);
  fpb::ControlRequest q;
  q.set_protocol("isee.control");
  q.set_major(1);
  q.set_command(fpb::ControlRequest::STATUS);
  req.send(zmq::buffer(q.SerializeAsString()), zmq::send_flags::none);
  zmq::pollitem_t item{req.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, timeout_) == 0)
    throw CaseFailure(
        fmt::format("the control endpoint {} did not answer STATUS within {} ms", endpoint_, timeout_.count()));
  zmq::message_t msg;
  (void)req.recv(msg, zmq::recv_flags::none);
  fpb::ControlReply reply;
  if (!reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())) || !reply.ok())
    throw CaseFailure(fmt::format("the control endpoint {} refused STATUS: '{}'", endpoint_, reply.text()));
  const auto ledger = parse_ledger(reply.status_json());
  if (!ledger)
    throw CaseFailure(
        fmt::format("the STATUS JSON of {} has no ledger with results, duplicates, stale, reissued", endpoint_));
  return *ledger;
}

}  // namespace farmconf
