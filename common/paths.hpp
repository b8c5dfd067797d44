#pragma once
// Where data files and sibling executables are, so every command works from any working directory
// and from any build directory.
#include <filesystem>
#include <string_view>

namespace isee {

// $ISEE_DATA_DIR if set, else the source tree compiled in at build time (CMake ISEE_DATA_DIR).
std::filesystem::path data_dir();

// Resolves a user-given path: as given if it exists (absolute or relative to the working
// directory), else relative to data_dir(). Throws InputError naming both places if neither exists.
std::filesystem::path resolve_data_file(const std::filesystem::path& path);

// Directory of the running executable (/proc/self/exe).
std::filesystem::path executable_dir();

// A sibling executable in executable_dir(), e.g. sibling_executable("yars").
std::filesystem::path sibling_executable(std::string_view name);

}  // namespace isee
