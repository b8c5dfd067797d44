#pragma once
// Running the built programs from the security tests: a command's exit code and output, and a
// daemon in the background whose first stdout lines announce its endpoints.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/security/security_fixture.hpp"

namespace sectest {

inline std::string bin(const std::string& name) { return std::string(ISEE_BIN_DIR) + "/" + name; }

inline std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int code = -1;
  std::string out, err;
};

// Runs `program args...` (each argument quoted), stdout and stderr captured in `scratch`.
inline Outcome run(const Scratch& scratch, const std::string& program, const std::vector<std::string>& args) {
  static int n = 0;
  const auto out = scratch / ("out-" + std::to_string(n)), err = scratch / ("err-" + std::to_string(n++));
  std::string cmd = quoted(bin(program));
  for (const auto& a : args) cmd += " " + quoted(a);
  const int status = std::system((cmd + " >" + quoted(out.string()) + " 2>" + quoted(err.string())).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

// A daemon started in the background; stops it (SIGTERM, then SIGKILL) when destroyed.
class Daemon {
 public:
  Daemon(const std::string& program, const std::vector<std::string>& args, const fs::path& stderr_file) {
    int p[2];
    if (::pipe(p) != 0) throw std::runtime_error("pipe");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(p[1], 1);
      ::close(p[0]);
      const auto err = ::open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(err, 2);
      std::vector<std::string> all{bin(program)};
      all.insert(all.end(), args.begin(), args.end());
      std::vector<char*> argv;
      for (auto& a : all) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(p[1]);
    out_ = ::fdopen(p[0], "r");
  }
  ~Daemon() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      for (int i = 0; i < 100 && ::waitpid(pid_, nullptr, WNOHANG) == 0; ++i) ::usleep(20000);
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_) std::fclose(out_);
  }
  // The next stdout line that starts with `prefix` + " ", without the prefix ("" at EOF).
  std::string announced(const std::string& prefix) {
    char line[512];
    while (std::fgets(line, sizeof line, out_)) {
      std::string s(line);
      if (!s.empty() && s.back() == '\n') s.pop_back();
      if (s.rfind(prefix + " ", 0) == 0) return s.substr(prefix.size() + 1);
    }
    return "";
  }

 private:
  pid_t pid_ = -1;
  FILE* out_ = nullptr;
};

}  // namespace sectest
