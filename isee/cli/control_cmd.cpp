// `isee status --server E [--json]` and `isee ctl --server E pause|resume|reload|stop`: the
// operator's view of a running evosun (its --control endpoint, logged at start). Against an
// endpoint secured with evosun --control-allow: --server-key EVOSUN.pub --curve-secret OPERATOR.key.
#include <cstdio>
#include <zmq.hpp>

#include "common/curve_guard.hpp"
#include "isee/cli/commands.hpp"
#include "proto/farm.pb.h"

namespace isee::cli {
namespace {

namespace fpb = isee::farm::v1;

struct Target {
  std::string server;
  std::string server_key, curve_secret;
  int timeout_ms = 5000;
};

void add_target_options(CLI::App* cmd, Target& t) {
  cmd->add_option("--server", t.server, "evosun's control endpoint")->required();
  cmd->add_option("--timeout-ms", t.timeout_ms, "How long to wait for an answer")->capture_default_str();
  cmd->add_option("--server-key", t.server_key, "evosun's CURVE public key file (endpoint secured with --control-allow)");
  cmd->add_option("--curve-secret", t.curve_secret, "The operator's CURVE secret key file (its public key in --control-allow)");
}

fpb::ControlReply ask(const Target& t, fpb::ControlRequest::Command command) {
  const auto& server = t.server;
  const int timeout_ms = t.timeout_ms;
  const auto security = curve::load_client_security(t.server_key, t.curve_secret);
  zmq::context_t ctx;
  zmq::socket_t req(ctx, zmq::socket_type::req);
  req.set(zmq::sockopt::linger, 0);
  req.set(zmq::sockopt::maxmsgsize, std::int64_t{64} << 20);  // a status of many workers fits easily
  curve::make_curve_client(req, security);
  req.connect(server);
  fpb::ControlRequest r;
  r.set_protocol("isee.control");
  r.set_major(1);
  r.set_minor(0);
  r.set_command(command);
  req.send(zmq::buffer(r.SerializeAsString()), zmq::send_flags::none);
  zmq::pollitem_t item{req.handle(), 0, ZMQ_POLLIN, 0};
  if (zmq::poll(&item, 1, std::chrono::milliseconds(timeout_ms)) == 0)
    throw InputError("no answer from " + server + " within " + std::to_string(timeout_ms) +
                     " ms (is it evosun's --control endpoint?" +
                     (security.enabled() ? " Are these keys the right ones?)" : " Secured with CURVE?)"));
  zmq::message_t msg;
  (void)req.recv(msg, zmq::recv_flags::none);
  fpb::ControlReply reply;
  if (!reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())))
    throw InputError(server + " answered something that is not an isee.control reply");
  if (!reply.ok()) throw InputError(server + ": " + reply.text());
  return reply;
}

}  // namespace

void add_control_commands(Program& program) {
  auto target = std::make_shared<Target>();
  auto* st = program.add_command("status", "Print the live state of a running evosun (JSON)", [target] {
    const auto reply = ask(*target, fpb::ControlRequest::STATUS);
    std::printf("%s\n", reply.status_json().c_str());
    return kExitOk;
  });
  add_target_options(st, *target);

  auto command = std::make_shared<std::string>();
  auto* ctl = program.add_command("ctl", "Pause, resume, reload or stop a running evosun", [target, command] {
    const auto c = *command == "pause"    ? fpb::ControlRequest::PAUSE
                   : *command == "resume" ? fpb::ControlRequest::RESUME
                   : *command == "reload" ? fpb::ControlRequest::RELOAD
                                          : fpb::ControlRequest::STOP;
    const auto reply = ask(*target, c);
    std::printf("%s\n", reply.text().c_str());
    return kExitOk;
  });
  ctl->add_option("command", *command, "pause, resume, reload or stop")
      ->required()
      ->check(CLI::IsMember({"pause", "resume", "reload", "stop"}));
  add_target_options(ctl, *target);
}

}  // namespace isee::cli
