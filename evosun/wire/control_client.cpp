#include "evosun/wire/control_client.hpp"

#include <zmq.hpp>

#include "common/curve_guard.hpp"
#include "common/input_error.hpp"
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
  zmq::socket_t req(impl_->context, zmq::socket_type::req);
  req.set(zmq::sockopt::linger, 0);
  req.set(zmq::sockopt::maxmsgsize, std::int64_t{64} << 20);  // a status of many workers fits easily
  isee::curve::make_curve_client(req, security_);
  req.connect(endpoint_);
  fpb::ControlRequest r;
  r.set_protocol(kControlProtocol);
  r.set_major(kControlMajor);
  r.set_minor(kControlMinor);
  r.set_command(command);
  req.send(zmq::buffer(r.SerializeAsString()), zmq::send_flags::none);
  zmq::pollitem_t item{req.handle(), 0, ZMQ_POLLIN, 0};
  int ready = 0;
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  while (ready == 0) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    try {
      ready = zmq::poll(&item, 1, left);
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) throw;
    }
  }
  if (ready == 0)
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
