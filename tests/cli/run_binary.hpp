#pragma once
// Runs a built binary with a shell command line; captures stdout, stderr and the exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace clitest {

struct Outcome {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Any shell command line (e.g. a script under scripts/).
inline Outcome run_command(const std::string& command) {
  const std::string base = "/tmp/isee-cli-" + std::to_string(::getpid());
  const std::string cmd = command + " > " + base + ".out 2> " + base + ".err";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = slurp(base + ".out");
  o.err = slurp(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return o;
}

inline Outcome run(const std::string& binary, const std::string& args) {
  return run_command(std::string(ISEE_BIN_DIR) + "/" + binary + " " + args);
}

}  // namespace clitest
