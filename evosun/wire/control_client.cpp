#include "evosun/wire/control_client.hpp"

#include <zmq.hpp>

#include "common/input_error.hpp"
#include "common/transport.hpp"
#include "evosun/wire/run_control.hpp"

namespace evosun {

namespace fpb = isee::farm::v1;

struct ControlClient::Impl {
  zmq::context_t context{1};
};

ControlClient::ControlClient(std::string endpoint, isee::curve::ClientSecurity security,
                             std::chrono::milliseconds timeout)
    : endpoint_(std::move(endpoint)),
      security_(std::move(security)),
      timeout_(timeout),
      impl_(std::make_unique<Impl>()) {}

ControlClient::~ControlClient() = default;

fpb::ControlReply ControlClient::ask(fpb::ControlRequest::Command command) {
  // A status of many workers fits easily in 64 MiB.
  zmq::socket_t req = isee::transport::connect_client(impl_->context, zmq::socket_type::req, endpoint_,
                                                      std::int64_t{64} << 20, security_);
  fpb::ControlRequest r;
  r.set_protocol(kControlProtocol);
  r.set_major(kControlMajor);
  r.set_minor(kControlMinor);
  r.set_command(command);
  req.send(zmq::buffer(r.SerializeAsString()), zmq::send_flags::none);
  bool ready = false;
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  while (!ready) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    ready = isee::transport::wait_readable(req, left);
  }
  if (!ready)
    throw isee::InputError("no answer from " + endpoint_ + " within " + std::to_string(timeout_.count()) +
                           " ms (is it evosun's --control endpoint?" +
                           (security_.enabled() ? " Are these keys the right ones?)" : " Secured with CURVE?)"));
  zmq::message_t msg;
  (void)req.recv(msg, zmq::recv_flags::none);
  fpb::ControlReply reply;
  if (!reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())))
    throw isee::InputError(endpoint_ + " answered something that is not an isee.control reply");
  if (!reply.ok()) throw isee::InputError(endpoint_ + ": " + reply.text());
  return reply;
}

}  // namespace evosun
