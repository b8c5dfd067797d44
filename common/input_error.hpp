#pragma once
// The one exception for anything wrong with what the user gave us (file contents, values, flags);
// its message names the offending element and the binaries print it as "error: <message>" with
// exit code 1 (common/app.hpp). Its own header so libraries throw it without pulling in CLI11.
#include <stdexcept>

namespace isee {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace isee
