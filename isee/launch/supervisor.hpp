#pragma once
// Starts the farm's processes on this machine and keeps them alive: children run in their own
// process group (Ctrl-C reaches only the launcher, which stops them in order) and die with the
// launcher even when it is killed (PR_SET_PDEATHSIG). A child that should stay up is restarted.
#include <sys/types.h>

#include <chrono>
#include <deque>
#include <string>
#include <vector>

namespace isee::launch {

struct ChildSpec {
  std::string name;                 // for logs, e.g. "yars-0"
  std::vector<std::string> argv;    // argv[0] = executable path
  bool announces_endpoint = false;  // first stdout line is "endpoint <ep>"
  bool restart = true;              // restart when it dies
};

struct Child {
  ChildSpec spec;
  pid_t pid = -1;
  int stdout_fd = -1;
  std::string endpoint;
  unsigned restarts = 0;
  std::chrono::steady_clock::time_point started;
};

class Supervisor {
 public:
  ~Supervisor();  // stops every child still running

  // Starts a child; with announces_endpoint waits up to `timeout` for its endpoint line
  // (throws std::runtime_error naming the child if it exits or stays silent).
  Child& start(ChildSpec spec, std::chrono::milliseconds timeout = std::chrono::seconds(20));

  // Reaps dead children and restarts the ones marked restart (at most every second per child).
  // Returns the children that died and were not restarted (name, exit status as from waitpid).
  std::vector<std::pair<std::string, int>> poll();

  void signal(const std::string& name, int sig);
  // Sends SIGTERM to all, waits up to `grace`, then SIGKILL.
  void stop_all(std::chrono::milliseconds grace = std::chrono::seconds(5));
  // Waits for one child to exit (up to timeout); returns its status, or -1 on timeout.
  int wait_for(const std::string& name, std::chrono::milliseconds timeout);

  std::deque<Child>& children() { return children_; }

 private:
  void launch(Child& c, std::chrono::milliseconds timeout);
  std::deque<Child> children_;  // deque: references stay valid as children are added
};

// Exit code of a waitpid status (128 + signal for a signalled child).
int exit_code(int status);

}  // namespace isee::launch
