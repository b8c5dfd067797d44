#pragma once
// A farm conformance case (docs/protocols/farm-conformance.md): named, levelled, run against one
// peer through a context (ServerContext: the tool acts as a worker; WorkerContext: as a server).
// Levels, outcomes, CaseFailure/CaseSkipped, require() and the report formats are shared with
// yars-conformance (conformance/case.hpp, conformance/runner.hpp).
#include <functional>
#include <string>
#include <vector>

#include "conformance/case.hpp"

namespace farmconf {

using conformance::CaseFailure;
using conformance::CaseResult;
using conformance::CaseSkipped;
using conformance::Level;
using conformance::Outcome;
using conformance::require;

template <typename Context>
struct FarmCase {
  std::string name;  // e.g. "hello.wrong_major"
  Level level;
  std::string description;                   // one line: what is sent and expected
  std::function<std::string(Context&)> run;  // returns what was verified
};

}  // namespace farmconf
