#pragma once
// NetworkError: a network (file or message) that cannot be used, with every problem listed.
#include <string>
#include <vector>

#include "common/app.hpp"

namespace hinton {

class NetworkError : public isee::InputError {
 public:
  // `source` names where the network came from (a file name, "message from evosun"); each problem
  // becomes one line "<source>: <problem>" of what().
  NetworkError(const std::string& source, std::vector<std::string> problems);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::string source_;
  std::vector<std::string> problems_;
};

}  // namespace hinton
