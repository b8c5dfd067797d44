#include "common/curve_guard.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>

#include <cstring>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>
#include <zmq_addon.hpp>

#include "common/warn_limiter.hpp"

namespace isee::curve {
namespace {

constexpr const char* kZapEndpoint = "inproc://zeromq.zap.01";  // RFC 27: fixed, one per context

std::atomic<unsigned> g_monitor_serial{0};

// "host:port" of a TCP peer, "ipc peer pid N" of a local one, from an accepted descriptor.
std::string peer_of(int fd) {
  sockaddr_storage a{};
  socklen_t len = sizeof a;
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) return "an unknown peer";
  char host[INET6_ADDRSTRLEN] = "?";
  if (a.ss_family == AF_INET) {
    const auto* in = reinterpret_cast<const sockaddr_in*>(&a);
    ::inet_ntop(AF_INET, &in->sin_addr, host, sizeof host);
    return std::string(host) + ":" + std::to_string(ntohs(in->sin_port));
  }
  if (a.ss_family == AF_INET6) {
    const auto* in = reinterpret_cast<const sockaddr_in6*>(&a);
    ::inet_ntop(AF_INET6, &in->sin6_addr, host, sizeof host);
    return "[" + std::string(host) + "]:" + std::to_string(ntohs(in->sin6_port));
  }
  ucred cred{};
  socklen_t clen = sizeof cred;
  if (a.ss_family == AF_UNIX && ::getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &cred, &clen) == 0)
    return "ipc peer pid " + std::to_string(cred.pid);
  return "a local peer";
}

// Z85 keys with their terminating NUL (41 bytes): the form libzmq documents (40 is deprecated).
void set_key(zmq::socket_t& socket, int option, const std::string& z85) {
  if (zmq_setsockopt(socket.handle(), option, z85.c_str(), z85.size() + 1) != 0)
    throw std::runtime_error(std::string("cannot set a CURVE key: ") + zmq_strerror(zmq_errno()));
}

std::string handshake_failure(std::uint32_t code) {
  switch (code) {
    case ZMQ_PROTOCOL_ERROR_ZMTP_MECHANISM_MISMATCH: return "not a CURVE client (plaintext)";
    case ZMQ_PROTOCOL_ERROR_ZMTP_CRYPTOGRAPHIC: return "CURVE handshake does not decrypt (wrong server key?)";
    default:
      return "handshake failed (ZMQ protocol error 0x" + [&] {
        char b[16];
        std::snprintf(b, sizeof b, "%x", code);
        return std::string(b);
      }() + ")";
  }
}

}  // namespace

struct CurveGuard::State {
  std::string domain;
  std::map<std::string, std::string> allowed;
  zmq::socket_t zap;
  zmq::socket_t monitor;
  std::atomic<bool> stop{false};
  mutable std::mutex mutex;
  GuardCounters counters;
  std::map<int, std::string> peers;     // accepted descriptor -> address
  std::string pending;                  // why the handshake now ending failed
  std::optional<WarnLimiter> warnings;  // by peer host and reason

  // Refused clients reconnect every 100 ms or so: one warning per peer host and reason per
  // interval (ServerSecurity::refusal_warning_interval), the rest at debug level and counted in
  // the next warning.
  void refuse(const std::string& peer, const std::string& reason, std::uint64_t GuardCounters::*counter) {
    bump(counter);
    const std::string host =
        peer.substr(0, peer.rfind(':') == std::string::npos || peer[0] == '[' ? peer.size() : peer.rfind(':'));
    const auto v = warnings->note(host + "\n" + reason, WarnLimiter::Clock::now());
    if (!v.warn)
      spdlog::debug("{}: refused {}: {}", domain, peer, reason);
    else if (v.suppressed > 0)
      spdlog::warn("{}: refused {}: {} ({} more from {} since the last warning)", domain, peer, reason, v.suppressed,
                   host);
    else
      spdlog::warn("{}: refused {}: {}", domain, peer, reason);
  }

  State(zmq::context_t& c) : zap(c, zmq::socket_type::rep), monitor(c, zmq::socket_type::pair) {}

  void bump(std::uint64_t GuardCounters::*field) {
    std::lock_guard<std::mutex> lock(mutex);
    ++(counters.*field);
  }

  // One ZAP 1.0 request: [version][request id][domain][address][identity][mechanism][credentials...]
  void answer_zap() {
    std::vector<zmq::message_t> f;
    if (!zmq::recv_multipart(zap, std::back_inserter(f), zmq::recv_flags::dontwait)) return;
    const std::string request_id = f.size() > 1 ? f[1].to_string() : "";
    std::string status = "400", text = "denied", user;
    if (f.size() < 6 || f[0].to_string_view() != "1.0") {
      status = "500";
      text = "malformed ZAP request";
      spdlog::error("{}: malformed ZAP request ({} frames)", domain, f.size());
    } else {
      const std::string address = f[3].to_string();
      const std::string who = address.empty() ? "a local peer" : address;
      const auto mechanism = f[5].to_string_view();
      if (mechanism != "CURVE" || f.size() != 7 || f[6].size() != 32) {
        refuse(who, "mechanism " + std::string(mechanism) + ", this endpoint needs CURVE",
               &GuardCounters::refused_keys);
      } else {
        char z85[kKeyChars + 1] = {0};
        zmq_z85_encode(z85, static_cast<const std::uint8_t*>(f[6].data()), 32);
        const auto it = allowed.find(z85);
        if (it == allowed.end()) {
          refuse(who, "client key " + std::string(z85) + " is not in the allowlist", &GuardCounters::refused_keys);
        } else {
          status = "200";
          text = "OK";
          user = it->second;
          spdlog::debug("{}: admitted {} as '{}'", domain, who, user);
        }
      }
    }
    // REP adds the empty delimiter back; ZAP replies are six frames.
    for (const std::string& s : {std::string("1.0"), request_id, status, text, user})
      zap.send(zmq::buffer(s), zmq::send_flags::sndmore);
    zap.send(zmq::message_t(), zmq::send_flags::none);
  }

  // One monitor event: [u16 event + u32 value][endpoint].
  void read_event() {
    std::vector<zmq::message_t> f;
    if (!zmq::recv_multipart(monitor, std::back_inserter(f), zmq::recv_flags::dontwait)) return;
    if (f.size() != 2 || f[0].size() != 6) return;
    std::uint16_t event = 0;
    std::uint32_t value = 0;
    std::memcpy(&event, f[0].data(), 2);
    std::memcpy(&value, static_cast<const char*>(f[0].data()) + 2, 4);
    const std::string endpoint = f[1].to_string();
    switch (event) {
      case ZMQ_EVENT_ACCEPTED: peers[static_cast<int>(value)] = peer_of(static_cast<int>(value)); break;
      case ZMQ_EVENT_HANDSHAKE_SUCCEEDED: bump(&GuardCounters::accepted); break;
      case ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL: pending = handshake_failure(value); break;
      case ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL:
        // A plaintext client often sees the mismatch first and hangs up; a TCP probe does too.
        pending = std::string("handshake broken off (") + std::strerror(static_cast<int>(value)) +
                  "): a plaintext client, or a port probe";
        break;
      case ZMQ_EVENT_DISCONNECTED: {
        // libzmq reports a protocol failure, then the disconnection of the same connection, from
        // the context's one I/O thread: the descriptor names the peer that failed.
        const auto it = peers.find(static_cast<int>(value));
        const std::string peer = it == peers.end() ? "a peer" : it->second;
        if (!pending.empty()) {
          refuse(peer, pending + " on " + endpoint, &GuardCounters::refused_handshakes);
          pending.clear();
        }
        if (it != peers.end()) peers.erase(it);
        break;
      }
      default: break;
    }
  }

  void run() {
    zmq::pollitem_t items[] = {{zap.handle(), 0, ZMQ_POLLIN, 0}, {monitor.handle(), 0, ZMQ_POLLIN, 0}};
    while (!stop.load()) {
      try {
        if (zmq::poll(items, 2, std::chrono::milliseconds(100)) == 0) continue;
        if (items[0].revents & ZMQ_POLLIN) answer_zap();
        if (items[1].revents & ZMQ_POLLIN) read_event();
      } catch (const zmq::error_t& e) {
        if (e.num() == ETERM) break;  // the context is going away
        if (e.num() == EINTR) continue;
        // Never stop answering: without the handler libzmq would admit every client.
        spdlog::error("{}: ZAP handler: {}", domain, e.what());
      } catch (const std::exception& e) {
        spdlog::error("{}: ZAP handler: {}", domain, e.what());
      }
    }
    // Closing frees the endpoint only later (libzmq's reaper); unbinding frees it now, so a new
    // guard may take over in the same context.
    try {
      zap.unbind(kZapEndpoint);
    } catch (const zmq::error_t&) {}
  }
};

CurveGuard::CurveGuard(zmq::context_t& context, zmq::socket_t& server, const ServerSecurity& security,
                       std::string domain)
    : state_(std::make_unique<State>(context)) {
  if (!security.enabled()) throw std::logic_error("CurveGuard needs a key pair");
  State& s = *state_;
  s.domain = std::move(domain);
  s.allowed = security.allowed;
  s.warnings.emplace(security.refusal_warning_interval);
  s.zap.set(zmq::sockopt::linger, 0);
  try {
    s.zap.bind(kZapEndpoint);  // before the server binds: from now on every handshake asks us
  } catch (const zmq::error_t& e) {
    throw std::runtime_error("cannot bind the ZAP handler " + std::string(kZapEndpoint) + ": " + e.what() +
                             " (one CurveGuard per ZeroMQ context)");
  }
  const std::string monitor = "inproc://isee-curve-monitor-" + std::to_string(g_monitor_serial.fetch_add(1));
  if (zmq_socket_monitor(server.handle(), monitor.c_str(),
                         ZMQ_EVENT_ACCEPTED | ZMQ_EVENT_DISCONNECTED | ZMQ_EVENT_HANDSHAKE_SUCCEEDED |
                             ZMQ_EVENT_HANDSHAKE_FAILED_PROTOCOL | ZMQ_EVENT_HANDSHAKE_FAILED_NO_DETAIL) != 0)
    throw std::runtime_error(std::string("cannot monitor the server socket: ") + zmq_strerror(zmq_errno()));
  s.monitor.set(zmq::sockopt::linger, 0);
  s.monitor.connect(monitor);
  server.set(zmq::sockopt::curve_server, 1);
  set_key(server, ZMQ_CURVE_SECRETKEY, security.keys.secret_key);
  server.set(zmq::sockopt::zap_domain, s.domain);
#ifdef ZMQ_ZAP_ENFORCE_DOMAIN  // draft API: refuse even if the handler were gone
  server.set(zmq::sockopt::zap_enforce_domain, true);
#endif
  // Sockets move to the thread here (thread creation is the memory barrier libzmq asks for).
  thread_ = std::thread([&s] { s.run(); });
}

CurveGuard::~CurveGuard() {
  state_->stop.store(true);
  if (thread_.joinable()) thread_.join();
}

GuardCounters CurveGuard::counters() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->counters;
}

void make_curve_client(zmq::socket_t& client, const ClientSecurity& security) {
  if (!security.enabled()) return;
  set_key(client, ZMQ_CURVE_SERVERKEY, security.server_key);
  set_key(client, ZMQ_CURVE_PUBLICKEY, security.keys.public_key);
  set_key(client, ZMQ_CURVE_SECRETKEY, security.keys.secret_key);
}

}  // namespace isee::curve
