#include "common/paths.hpp"

#include <cstdlib>

#include "common/app.hpp"

namespace isee {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("ISEE_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return ISEE_DATA_DIR_DEFAULT;
}

std::filesystem::path resolve_data_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return path;
  if (path.is_relative()) {
    const auto in_data = data_dir() / path;
    if (std::filesystem::exists(in_data, ec)) return in_data;
    throw InputError("file '" + path.string() + "' not found (looked in the working directory and in " +
                     data_dir().string() + "; set ISEE_DATA_DIR to change the latter)");
  }
  throw InputError("file '" + path.string() + "' not found");
}

std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return std::filesystem::current_path();
  return exe.parent_path();
}

std::filesystem::path sibling_executable(std::string_view name) { return executable_dir() / std::string(name); }

}  // namespace isee
