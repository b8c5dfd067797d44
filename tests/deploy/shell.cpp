#include "tests/deploy/shell.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace deploytest {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "isee-deploy-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary directory");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string quote(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) {
    if (c == '\'')
      q += "'\\''";  // close, an escaped quote, reopen
    else
      q += c;
  }
  q += '\'';
  return q;
}

std::string quote_all(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& a : argv) {
    if (!line.empty()) line += ' ';
    line += quote(a);
  }
  return line;
}

Outcome sh(const std::string& command) {
  TempDir capture;
  const auto out = capture.path() / "out", err = capture.path() / "err";
  const std::string line =
      "( " + command + " ) > " + quote(out.string()) + " 2> " + quote(err.string()) + " < /dev/null";
  const int status = std::system(line.c_str());
  Outcome o;
  o.code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = read_text(out);
  o.err = read_text(err);
  return o;
}

std::filesystem::path source_dir() { return ISEE_SOURCE_DIR; }
std::filesystem::path bin_dir() { return ISEE_BIN_DIR; }
std::filesystem::path deploy_dir() { return source_dir() / "deploy"; }

}  // namespace deploytest
