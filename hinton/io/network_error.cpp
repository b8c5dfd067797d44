#include "hinton/io/network_error.hpp"

namespace hinton {
namespace {

std::string join_problems(const std::string& source, const std::vector<std::string>& problems) {
  std::string text;
  for (const auto& p : problems) text += (text.empty() ? "" : "\n") + source + ": " + p;
  return text.empty() ? source + ": invalid network" : text;
}

}  // namespace

NetworkError::NetworkError(const std::string& source, std::vector<std::string> problems)
    : isee::InputError(join_problems(source, problems)), source_(source), problems_(std::move(problems)) {}

}  // namespace hinton
