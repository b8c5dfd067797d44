#include "isee/launch/supervisor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <thread>

namespace isee::launch {

int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

Supervisor::~Supervisor() { stop_all(std::chrono::seconds(3)); }

void Supervisor::launch(Child& c, std::chrono::milliseconds timeout) {
  int out[2] = {-1, -1};
  if (c.spec.announces_endpoint && ::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  std::vector<char*> argv;
  for (auto& a : c.spec.argv) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed for " + c.spec.name);
  if (pid == 0) {
    ::setpgid(0, 0);                     // Ctrl-C in the terminal reaches only the launcher
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // ... and the child dies with the launcher
    if (::getppid() != parent) ::_exit(1);
    if (out[1] >= 0) ::dup2(out[1], 1);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  c.pid = pid;
  c.started = std::chrono::steady_clock::now();
  if (!c.spec.announces_endpoint) return;
  ::close(out[1]);
  c.stdout_fd = out[0];
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (line.find('\n') == std::string::npos) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{c.stdout_fd, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) <= 0)
      throw std::runtime_error(c.spec.name + " did not announce its endpoint in time");
    char buf[256];
    const auto n = ::read(c.stdout_fd, buf, sizeof buf);
    if (n <= 0) throw std::runtime_error(c.spec.name + " exited before announcing its endpoint (see its log above)");
    line.append(buf, static_cast<std::size_t>(n));
  }
  line = line.substr(0, line.find('\n'));
  if (line.rfind("endpoint ", 0) != 0)
    throw std::runtime_error(c.spec.name + " printed '" + line + "', not its endpoint");
  c.endpoint = line.substr(9);
}

Child& Supervisor::start(ChildSpec spec, std::chrono::milliseconds timeout) {
  Child child;
  child.spec = std::move(spec);
  children_.push_back(std::move(child));
  Child& c = children_.back();
  launch(c, timeout);
  spdlog::debug("started {} (pid {}){}", c.spec.name, c.pid, c.endpoint.empty() ? "" : " at " + c.endpoint);
  return c;
}

std::vector<std::pair<std::string, int>> Supervisor::poll() {
  std::vector<std::pair<std::string, int>> ended;
  for (auto& c : children_) {
    if (c.pid <= 0) continue;
    int status = 0;
    if (::waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
    if (c.stdout_fd >= 0) ::close(c.stdout_fd);
    c.stdout_fd = -1;
    c.pid = -1;
    if (!c.spec.restart) {
      ended.emplace_back(c.spec.name, status);
      continue;
    }
    spdlog::warn("{} died (exit {}); restarting", c.spec.name, exit_code(status));
    // At most one restart per second, so a child that cannot start does not spin.
    if (std::chrono::steady_clock::now() - c.started < std::chrono::seconds(1))
      std::this_thread::sleep_for(std::chrono::seconds(1));
    ++c.restarts;
    try {
      launch(c, std::chrono::seconds(20));
    } catch (const std::exception& e) {
      spdlog::error("restart of {} failed: {}", c.spec.name, e.what());
    }
  }
  return ended;
}

void Supervisor::signal(const std::string& name, int sig) {
  for (auto& c : children_)
    if (c.spec.name == name && c.pid > 0) ::kill(c.pid, sig);
}

int Supervisor::wait_for(const std::string& name, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (auto& c : children_) {
    if (c.spec.name != name) continue;
    while (c.pid > 0) {
      int status = 0;
      if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
        c.pid = -1;
        return status;
      }
      if (std::chrono::steady_clock::now() > deadline) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  return -1;
}

void Supervisor::stop_all(std::chrono::milliseconds grace) {
  for (auto& c : children_)
    if (c.pid > 0) ::kill(c.pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + grace;
  for (auto& c : children_) {
    while (c.pid > 0) {
      int status = 0;
      if (::waitpid(c.pid, &status, WNOHANG) == c.pid) {
        c.pid = -1;
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(c.pid, SIGKILL);
        ::waitpid(c.pid, &status, 0);
        c.pid = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (c.stdout_fd >= 0) ::close(c.stdout_fd);
    c.stdout_fd = -1;
  }
}

}  // namespace isee::launch
