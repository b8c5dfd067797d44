#include "common/transport.hpp"

namespace isee::transport {

int poll(std::span<zmq::pollitem_t> items, std::chrono::milliseconds wait) {
  try {
    return zmq::poll(items.data(), items.size(), wait);
  } catch (const zmq::error_t& e) {
    if (e.num() == EINTR) return 0;
    throw;
  }
}

bool wait_readable(zmq::socket_t& socket, std::chrono::milliseconds wait) {
  zmq::pollitem_t item{socket.handle(), 0, ZMQ_POLLIN, 0};
  return poll({&item, 1}, wait) > 0 && (item.revents & ZMQ_POLLIN);
}

std::vector<std::string> receive_frames(zmq::socket_t& socket) {
  std::vector<std::string> frames;
  do {
    zmq::message_t msg;
    (void)socket.recv(msg, zmq::recv_flags::none);
    frames.push_back(msg.to_string());
  } while (socket.get(zmq::sockopt::rcvmore));
  return frames;
}

ServerSocket::ServerSocket(const ServerSocketOptions& options) : socket_(context_, options.type) {
  curve::check_message_limit(options.max_message_bytes, options.security.enabled(), options.limit_name);
  socket_.set(zmq::sockopt::linger, 0);
  socket_.set(zmq::sockopt::maxmsgsize, options.max_message_bytes);
  if (options.type == zmq::socket_type::router) {
    socket_.set(zmq::sockopt::router_mandatory, 1);
    socket_.set(zmq::sockopt::heartbeat_ivl, 1000);
    socket_.set(zmq::sockopt::heartbeat_timeout, 3000);
  }
  if (options.security.enabled())
    guard_ = std::make_unique<curve::CurveGuard>(context_, socket_, options.security, options.domain);
  socket_.bind(options.bind);
  endpoint_ = socket_.get(zmq::sockopt::last_endpoint);
}

zmq::socket_t connect_client(zmq::context_t& context, zmq::socket_type type, const std::string& endpoint,
                             std::int64_t max_message_bytes, const curve::ClientSecurity& security) {
  zmq::socket_t s(context, type);
  s.set(zmq::sockopt::linger, 0);
  s.set(zmq::sockopt::maxmsgsize, max_message_bytes);
  curve::make_curve_client(s, security);
  s.connect(endpoint);
  return s;
}

}  // namespace isee::transport
