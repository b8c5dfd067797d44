#pragma once
// Child processes for the conformance tests: a simulator that announces "endpoint <ep>" on its
// first stdout line (stopped with SIGTERM at the end), and a command run to completion.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace conftest {

[[noreturn]] inline void exec_child(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  ::_exit(127);
}

class ServerProcess {
 public:
  explicit ServerProcess(const std::vector<std::string>& argv) {
    int out[2];
    if (::pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      ::close(out[0]);
      ::close(out[1]);
      exec_child(argv);
    }
    ::close(out[1]);
    stdout_ = ::fdopen(out[0], "r");
    char line[512] = {0};
    if (std::fgets(line, sizeof line, stdout_) == nullptr) throw std::runtime_error(argv[0] + " announced nothing");
    std::string announced(line);
    if (announced.rfind("endpoint ", 0) != 0) throw std::runtime_error("unexpected first line: " + announced);
    endpoint_ = announced.substr(9, announced.find_last_not_of('\n') - 8);
  }
  ~ServerProcess() {
    if (pid_ > 0) stop();
  }
  const std::string& endpoint() const { return endpoint_; }

  // The rest of the next stdout line, which must start with `prefix` (e.g. evosun's "control ").
  std::string next_line(const std::string& prefix) {
    char line[512] = {0};
    if (std::fgets(line, sizeof line, stdout_) == nullptr) throw std::runtime_error("no line '" + prefix + "...'");
    std::string text(line);
    if (text.rfind(prefix, 0) != 0) throw std::runtime_error("unexpected line: " + text);
    return text.substr(prefix.size(), text.find_last_not_of('\n') + 1 - prefix.size());
  }

  // SIGTERM, then the wait status of the child.
  int stop() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    std::fclose(stdout_);
    return status;
  }

 private:
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  std::string endpoint_;
};

struct RunResult {
  int exit_code = -1;  // -1 when the child did not exit normally
  std::string out;
  std::string err;
};

// Runs argv to completion; stdout through a pipe, stderr through a temporary file.
inline RunResult run(const std::vector<std::string>& argv) {
  char err_path[] = "/tmp/conformance-test-err-XXXXXX";
  const int err_fd = ::mkstemp(err_path);
  int out[2];
  if (err_fd < 0 || ::pipe(out) != 0) throw std::runtime_error("mkstemp/pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(out[1], 1);
    ::dup2(err_fd, 2);
    ::close(out[0]);
    exec_child(argv);
  }
  ::close(out[1]);
  ::close(err_fd);
  RunResult result;
  char buf[4096];
  for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) > 0;) result.out.append(buf, static_cast<std::size_t>(n));
  ::close(out[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  std::ifstream err_file(err_path);
  std::stringstream ss;
  ss << err_file.rdbuf();
  result.err = ss.str();
  ::unlink(err_path);
  return result;
}

inline std::string conformance_exe() { return std::string(ISEE_BIN_DIR) + "/yars-conformance"; }

}  // namespace conftest
