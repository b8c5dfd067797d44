#include "conformance/farm/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <thread>

namespace farmconf {

std::vector<std::string> substitute_endpoint(const std::vector<std::string>& command, const std::string& endpoint) {
  std::vector<std::string> out;
  for (auto arg : command) {
    for (std::size_t at; (at = arg.find("{endpoint}")) != std::string::npos;) arg.replace(at, 10, endpoint);
    out.push_back(std::move(arg));
  }
  return out;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::invalid_argument("no worker command given");
  char path[] = "/tmp/farm-conformance-worker-XXXXXX";
  const int err_fd = ::mkstemp(path);
  if (err_fd < 0) throw std::runtime_error("cannot create a temporary file for the worker's stderr");
  err_path_ = path;
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(err_fd);
    throw std::runtime_error("fork failed");
  }
  if (pid_ == 0) {
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 0);
    ::dup2(null_fd, 1);
    ::dup2(err_fd, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    const auto msg = fmt::format("cannot run '{}'\n", argv[0]);
    (void)!::write(2, msg.data(), msg.size());
    ::_exit(127);
  }
  ::close(err_fd);
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) (void)terminate();
  if (!err_path_.empty()) ::unlink(err_path_.c_str());
}

std::optional<int> ChildProcess::wait_exit(std::chrono::milliseconds wait) {
  const auto until = std::chrono::steady_clock::now() + wait;
  while (!status_) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      status_ = status;
      break;
    }
    if (std::chrono::steady_clock::now() >= until) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return status_;
}

bool ChildProcess::running() { return !wait_exit(std::chrono::milliseconds(0)).has_value(); }

void ChildProcess::request_stop() {
  if (!status_) ::kill(pid_, SIGTERM);
}

int ChildProcess::terminate(std::chrono::milliseconds grace) {
  if (!status_) {
    ::kill(pid_, SIGTERM);
    if (!wait_exit(grace)) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      status_ = status;
    }
  }
  return *status_;
}

std::string ChildProcess::last_stderr_line() const {
  std::ifstream in(err_path_);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string ChildProcess::describe_status(int status) {
  if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {}", WTERMSIG(status));
  return fmt::format("ended with wait status {}", status);
}

}  // namespace farmconf
