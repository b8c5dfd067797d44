#pragma once
// Running the built `isee` binary from tests: exit code, stdout and stderr of one command.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/run/run_fixture.hpp"

namespace runtest {

struct CommandResult {
  int code = -1;
  std::string out, err;
};

inline std::string isee_bin() { return std::string(ISEE_BIN_DIR) + "/isee"; }

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `isee <args>` (args already shell-quoted where needed) with stdout and stderr captured
// in files of `scratch`.
inline CommandResult run_isee(const ScratchDir& scratch, const std::string& args) {
  static int n = 0;
  const auto out = scratch / ("stdout-" + std::to_string(n));
  const auto err = scratch / ("stderr-" + std::to_string(n++));
  const std::string cmd = quoted(isee_bin()) + " " + args + " >" + quoted(out.string()) + " 2>" + quoted(err.string());
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

// The "generations" array of `isee stats --json` output, as text: it holds only deterministic
// values printed with 17 significant digits, so equal text means bit-identical statistics.
inline std::string generations_json(const std::string& stats_json) {
  const auto from = stats_json.find("\"generations\":");
  const auto to = stats_json.find("\"timing\":");
  if (from == std::string::npos || to == std::string::npos || to < from)
    return "<no generations in: " + stats_json + ">";
  return stats_json.substr(from, to - from);
}

}  // namespace runtest
