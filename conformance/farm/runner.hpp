#pragma once
// The farm conformance runs: select cases, run each against the server or a fresh worker, report
// with the formats of yars-conformance (conformance/runner.hpp).
#include <string>
#include <vector>

#include "conformance/farm/server_context.hpp"
#include "conformance/farm/worker_context.hpp"

namespace farmconf {

// The named cases in catalogue order; throws isee::InputError naming an unknown name.
std::vector<ServerCase> select_cases(const std::vector<ServerCase>& all, const std::vector<std::string>& names);
std::vector<WorkerCase> select_cases(const std::vector<WorkerCase>& all, const std::vector<std::string>& names);

// "<name> <Level>: <description>" per case.
std::string format_list(const std::vector<ServerCase>& cases);
std::string format_list(const std::vector<WorkerCase>& cases);

// After each case a fresh worker's Hello probes the server: a server that stopped welcoming fails
// that case, and the cases after it are failed unrun.
std::vector<CaseResult> run_cases(const std::vector<ServerCase>& cases, const ServerOptions& options);
// Each case starts its own worker; one that crashed (killed by a signal it did not ask for) fails the case.
std::vector<CaseResult> run_cases(const std::vector<WorkerCase>& cases, const WorkerOptions& options);

}  // namespace farmconf
