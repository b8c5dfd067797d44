#pragma once
// CurveGuard: what makes a CURVE server socket authenticate. libzmq 4.3.4 admits any client that
// knows the server's public key unless a ZAP handler (RFC 27) answers in the socket's context, and
// ZMQ_ZAP_ENFORCE_DOMAIN, which would refuse when none answers, is a draft option missing from
// Debian's libzmq. So the guard binds the handler (inproc://zeromq.zap.01) in the server's context
// before the server binds, and keeps it answering for as long as the guard lives. Keep the guard
// alive until the server socket is closed: hold it in a member declared between the context and
// the socket (members are destroyed in reverse order: socket, guard, context).
//
// The handler's thread also watches the socket (zmq_socket_monitor) to log handshakes that fail
// before ZAP is asked: plaintext clients (mechanism mismatch) and clients holding the wrong
// server key (cryptographic error). Every refusal is logged (warn) with the peer address.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "common/curve_keys.hpp"

namespace isee::curve {

struct GuardCounters {
  std::uint64_t accepted = 0;            // handshakes completed (ZAP said 200)
  std::uint64_t refused_keys = 0;        // ZAP said 400: key not in the allowlist
  std::uint64_t refused_handshakes = 0;  // plaintext peers, wrong server key, broken handshakes
};

class CurveGuard {
 public:
  // Binds the ZAP handler in `context`, makes `server` a CURVE server of ZAP domain `domain`
  // (e.g. "farm", "sim") with `security`'s secret key, and monitors it. Call before server.bind().
  // Throws std::runtime_error if another ZAP handler already runs in this context.
  CurveGuard(zmq::context_t& context, zmq::socket_t& server, const ServerSecurity& security, std::string domain);
  ~CurveGuard();  // stops the thread (within ~100 ms)
  CurveGuard(const CurveGuard&) = delete;
  CurveGuard& operator=(const CurveGuard&) = delete;

  GuardCounters counters() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::thread thread_;
};

// Makes `client` a CURVE client of the server whose public key `security` holds. Call before
// client.connect().
void make_curve_client(zmq::socket_t& client, const ClientSecurity& security);

}  // namespace isee::curve
