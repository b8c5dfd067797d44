#pragma once
// The worker under test as a child process (farm-conformance --worker ... -- COMMAND): "{endpoint}"
// in its arguments becomes the endpoint the case bound; stdout is discarded, stderr kept in a
// temporary file so a failing case can quote the worker's last words.
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace farmconf {

// `command` with every "{endpoint}" replaced.
std::vector<std::string> substitute_endpoint(const std::vector<std::string>& command, const std::string& endpoint);

class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);  // searched in PATH like a shell
  ~ChildProcess();                                              // SIGTERM, then SIGKILL if it does not exit within 2 s
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // The wait status once the child exited within `wait`, else nullopt.
  std::optional<int> wait_exit(std::chrono::milliseconds wait);
  bool running();
  // Asks the child to stop (SIGTERM) without waiting.
  void request_stop();
  // SIGTERM and the wait status (SIGKILL after `grace`).
  int terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(2000));
  // The last non-empty line the child wrote to stderr ("" if none).
  std::string last_stderr_line() const;
  // "exited with status 1" / "killed by signal 11".
  static std::string describe_status(int status);

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
  std::string err_path_;
};

}  // namespace farmconf
