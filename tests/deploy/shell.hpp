#pragma once
// Runs shell command lines for the deployment tests and captures what they print.
#include <filesystem>
#include <string>
#include <vector>

namespace deploytest {

struct Outcome {
  int code = -1;  // exit status; -1 when killed by a signal
  std::string out, err;
};

// Runs `command` with /bin/sh -c; stdout and stderr go to private temporary files.
Outcome sh(const std::string& command);

// `arg` single-quoted for /bin/sh.
std::string quote(const std::string& arg);
// Every argument quoted, separated by spaces.
std::string quote_all(const std::vector<std::string>& argv);

std::string read_text(const std::filesystem::path& path);
void write_text(const std::filesystem::path& path, const std::string& text);

// A fresh directory under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// Paths of the repository under test and of its built binaries (the test's compile definitions).
std::filesystem::path source_dir();
std::filesystem::path bin_dir();
std::filesystem::path deploy_dir();

}  // namespace deploytest
