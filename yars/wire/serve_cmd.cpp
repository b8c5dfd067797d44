// `yars serve --bind ENDPOINT [--robot NAME] [--threads N] [--realtime] [--curve-secret KEY --curve-allow CLIENTS]`
#include <cstdio>

#include <spdlog/spdlog.h>

#include "common/stop_signal.hpp"
#include "yars/load/robot_loader.hpp"
#include "yars/wire/serve_cmd.hpp"
#include "yars/wire/sim_server.hpp"

namespace yars::wire {
namespace {

struct ServeArgs {
  ServerOptions options;
  std::string robot = "aibo";
  std::string curve_secret, curve_allow;
};

}  // namespace

void add_serve_command(isee::Program& program) {
  auto args = std::make_shared<ServeArgs>();
  auto* cmd = program.add_command("serve", "Serve the isee.sim protocol over ZeroMQ", [args] {
    args->options.security = isee::curve::load_server_security(args->curve_secret, args->curve_allow);
    isee::curve::check_message_limit(args->options.max_message_bytes, args->options.security.enabled(),
                                     "--max-message-bytes");
    auto model = load_robot(args->robot);
    SimServer server(model, args->options);
    // The bound endpoint on stdout (one line) lets launchers use tcp://host:* (a free port).
    isee::announce_endpoint("endpoint", server.endpoint());
    spdlog::info("serving robot '{}' on {} with {} stepping thread(s){}{}", args->robot, server.endpoint(),
                 args->options.threads, args->options.realtime ? ", real time" : "",
                 args->options.security.enabled() ? ", CURVE" : "");
    server.run([] { return isee::stop_requested(); });
    return isee::kExitOk;
  });
  cmd->add_option("--bind", args->options.bind, "Endpoint to bind: tcp://HOST:PORT, tcp://HOST:* or ipc://PATH")
      ->capture_default_str();
  cmd->add_option("--robot", args->robot, "Robot name (aibo, aibo-nopaws, ...) or path to a URDF file")
      ->capture_default_str();
  cmd->add_option("--threads", args->options.threads, "Threads stepping the episodes of a batch")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  cmd->add_flag("--realtime", args->options.realtime, "Pace ticks to the wall clock (control period)");
  cmd->add_option("--max-message-bytes", args->options.max_message_bytes,
                  "Largest accepted request; a larger one makes ZeroMQ drop the connection")
      ->check(CLI::Range(std::int64_t{256}, std::int64_t{1} << 30))
      ->capture_default_str();
  cmd->add_option("--curve-secret", args->curve_secret, "CURVE secret key file of this simulator (isee keygen)");
  cmd->add_option("--curve-allow", args->curve_allow,
                  "Client public keys admitted: a file (one key per line) or a directory of .pub files");
  cmd->add_option("--max-episodes", args->options.limits.max_episodes, "Open episodes per connection")
      ->check(CLI::Range(1u, 1u << 20))
      ->capture_default_str();
}

}  // namespace yars::wire
