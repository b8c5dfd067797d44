// `isee status --server E [--json]` and `isee ctl --server E pause|resume|reload|stop`: the
// operator's view of a running evosun (its --control endpoint, logged at start). Against an
// endpoint secured with evosun --control-allow: --server-key EVOSUN.pub --curve-secret OPERATOR.key.
#include <cstdio>

#include "common/curve_keys.hpp"
#include "evosun/wire/control_client.hpp"
#include "isee/cli/commands.hpp"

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
  cmd->add_option("--server-key", t.server_key,
                  "evosun's CURVE public key file (endpoint secured with --control-allow)");
  cmd->add_option("--curve-secret", t.curve_secret,
                  "The operator's CURVE secret key file (its public key in --control-allow)");
}

fpb::ControlReply ask(const Target& t, fpb::ControlRequest::Command command) {
  evosun::ControlClient client(t.server, curve::load_client_security(t.server_key, t.curve_secret),
                               std::chrono::milliseconds(t.timeout_ms));
  return client.ask(command);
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
