#pragma once
// The shape every isee executable shares: subcommands, --help, --version, --log-level, logging to
// stderr (stdout carries only a command's own output), and one mapping from failures to exit codes.
#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>

#include "common/input_error.hpp"

namespace isee {

// Exit codes of every binary.
inline constexpr int kExitOk = 0;       // success
inline constexpr int kExitFailure = 1;  // bad input file, runtime error, failed check
inline constexpr int kExitUsage = 2;    // bad command line

class Program {
 public:
  Program(std::string name, std::string description);

  CLI::App& app() { return app_; }
  // The --log-level given (or "info"), e.g. to pass on to child processes.
  const std::string& log_level() const { return log_level_; }

  // Registers a subcommand; `action` runs after a successful parse when it was chosen and returns
  // the exit code.
  CLI::App* add_command(const std::string& name, const std::string& description, std::function<int()> action);

  // Action when no subcommand is given (for daemons without subcommands); by default a subcommand
  // is required.
  void set_default_action(std::function<int()> action);

  // Parses, sets up logging, runs the chosen action; maps exceptions to exit codes.
  int run(int argc, char** argv);

 private:
  std::string name_;
  CLI::App app_;
  std::string log_level_ = "info";
  std::function<int()> action_;
  std::function<int()> default_action_;
};

// Configures the default spdlog logger: stderr sink named after the program, level from a name
// (trace, debug, info, warn, error, critical, off). Throws InputError for an unknown level.
void setup_logging(const std::string& program, const std::string& level);

}  // namespace isee
