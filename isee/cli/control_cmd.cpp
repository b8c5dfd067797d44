// `isee status --server E [--json]` and `isee ctl --server E pause|resume|reload|stop`: the
// operator's view of a running evosun (its --control endpoint, logged at start).
#include <cstdio>
#include <zmq.hpp>

#include "isee/cli/commands.hpp"
#include "proto/farm.pb.h"

namespace isee::cli {
namespace {

namespace fpb = isee::farm::v1;

fpb::ControlReply ask(const std::string& server, fpb::ControlRequest::Command command, int timeout_ms) {
  zmq::context_t ctx;
  zmq::socket_t req(ctx, zmq::socket_type::req);
  req.set(zmq::sockopt::linger, 0);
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
                     " ms (is it evosun's --control endpoint?)");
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
  auto server = std::make_shared<std::string>();
  auto timeout = std::make_shared<int>(5000);
  auto* st = program.add_command("status", "Print the live state of a running evosun (JSON)", [server, timeout] {
    const auto reply = ask(*server, fpb::ControlRequest::STATUS, *timeout);
    std::printf("%s\n", reply.status_json().c_str());
    return kExitOk;
  });
  st->add_option("--server", *server, "evosun's control endpoint")->required();
  st->add_option("--timeout-ms", *timeout, "How long to wait for an answer")->capture_default_str();

  auto command = std::make_shared<std::string>();
  auto* ctl = program.add_command("ctl", "Pause, resume, reload or stop a running evosun", [server, command, timeout] {
    const auto c = *command == "pause"    ? fpb::ControlRequest::PAUSE
                   : *command == "resume" ? fpb::ControlRequest::RESUME
                   : *command == "reload" ? fpb::ControlRequest::RELOAD
                                          : fpb::ControlRequest::STOP;
    const auto reply = ask(*server, c, *timeout);
    std::printf("%s\n", reply.text().c_str());
    return kExitOk;
  });
  ctl->add_option("command", *command, "pause, resume, reload or stop")
      ->required()
      ->check(CLI::IsMember({"pause", "resume", "reload", "stop"}));
  ctl->add_option("--server", *server, "evosun's control endpoint")->required();
  ctl->add_option("--timeout-ms", *timeout, "How long to wait for an answer")->capture_default_str();
}

}  // namespace isee::cli
