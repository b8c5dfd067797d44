#include "common/app.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "common/version.hpp"

namespace isee {

Program::Program(std::string name, std::string description)
    : name_(std::move(name)), app_(std::move(description), name_) {
  app_.set_version_flag("--version", std::string(name_) + " " + kVersion);
  app_.add_option("--log-level", log_level_, "Log verbosity on stderr: trace, debug, info, warn, error, critical, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  // Lets --log-level follow a subcommand too: `hinton run-net ... --log-level debug`.
  app_.fallthrough();
}

CLI::App* Program::add_command(const std::string& name, const std::string& description, std::function<int()> action) {
  CLI::App* sub = app_.add_subcommand(name, description);
  sub->fallthrough();
  sub->callback([this, action = std::move(action)] { action_ = action; });
  return sub;
}

void Program::set_default_action(std::function<int()> action) { default_action_ = std::move(action); }

int Program::run(int argc, char** argv) {
  if (!default_action_) app_.require_subcommand(1);
  try {
    app_.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app_.exit(e);  // prints help/version to stdout, errors to stderr
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    setup_logging(name_, log_level_);
    if (action_) return action_();
    if (default_action_) return default_action_();
    return kExitUsage;
  } catch (const InputError& e) {
    spdlog::error("{}", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kExitFailure;
  }
}

void setup_logging(const std::string& program, const std::string& level) {
  const auto lvl = spdlog::level::from_str(level);
  if (lvl == spdlog::level::off && level != "off") throw InputError("unknown log level '" + level + "'");
  spdlog::drop(program);  // allows set-up more than once per process (tests)
  auto logger = spdlog::stderr_color_mt(program);
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ [" + program + "] %v");
  logger->set_level(lvl);
  spdlog::set_default_logger(logger);
}

}  // namespace isee
