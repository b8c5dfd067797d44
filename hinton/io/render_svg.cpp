// render_svg (declared in net_dot.hpp): pipes DOT text into Graphviz `dot -Tsvg -o FILE`.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "common/app.hpp"
#include "hinton/io/net_dot.hpp"

namespace hinton {
namespace {

// First executable `name` in $PATH, empty if none.
std::filesystem::path find_in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    std::filesystem::path candidate = std::filesystem::path(dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

}  // namespace

void render_svg(const std::string& dot, const std::filesystem::path& svg_path) {
  const std::filesystem::path dot_exe = find_in_path("dot");
  if (dot_exe.empty()) {
    throw isee::InputError("cannot render " + svg_path.string() +
                           ": Graphviz 'dot' is not installed (not found in PATH; Debian package graphviz)");
  }
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw isee::InputError(std::string("pipe failed: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw isee::InputError(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    ::dup2(pipe_fds[0], STDIN_FILENO);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    const std::string out = svg_path.string();
    ::execl(dot_exe.c_str(), "dot", "-Tsvg", "-o", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(pipe_fds[0]);
  // A dot that dies early must not kill us with SIGPIPE; write() reports EPIPE instead.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore, &previous);
  std::size_t written = 0;
  while (written < dot.size()) {
    const ssize_t n = ::write(pipe_fds[1], dot.data() + written, dot.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  ::close(pipe_fds[1]);
  ::sigaction(SIGPIPE, &previous, nullptr);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || written < dot.size()) {
    throw isee::InputError("Graphviz 'dot' failed to render " + svg_path.string() + " (exit status " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
}

std::string dot_to_svg(const std::string& dot) {
  char name[] = "/tmp/isee-dot-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) throw isee::InputError(std::string("cannot create a temporary file: ") + std::strerror(errno));
  ::close(fd);
  const std::filesystem::path path(name);
  std::string svg;
  try {
    render_svg(dot, path);
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    svg = text.str();
  } catch (...) {
    std::filesystem::remove(path);
    throw;
  }
  std::filesystem::remove(path);
  // Drop the XML prolog and DOCTYPE: the drawing is inlined into HTML.
  if (const auto at = svg.find("<svg"); at != std::string::npos) svg.erase(0, at);
  return svg;
}

}  // namespace hinton
