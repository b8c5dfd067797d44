// The conformance run: select cases, run each against a simulator, report text or JSON.
#pragma once
#include <string>
#include <vector>

#include "conformance/case.hpp"

namespace conformance {

// The named cases in catalogue order; throws isee::InputError naming an unknown name.
std::vector<Case> select_cases(const std::vector<Case>& all, const std::vector<std::string>& names);

// Runs every case on its own connections. After each case a fresh Hello probes the simulator: a
// simulator that stopped answering fails that case, and the cases after it are failed unrun.
std::vector<CaseResult> run_cases(const std::vector<Case>& cases, const RunOptions& options);

// "PASS Required hello: <reason>" per case, then "N passed, M failed[, K skipped]".
std::string format_text(const std::vector<CaseResult>& results);
std::string format_summary(const std::vector<CaseResult>& results);
// {"endpoint": ..., "passed": N, "failed": M, "skipped": K, "required_failed": R, "cases": [...]}
std::string format_json(const std::string& endpoint, const std::vector<CaseResult>& results);
// "<name> <Level>: <description>" per case.
std::string format_list(const std::vector<Case>& cases);

// Non-zero (isee::kExitFailure) iff a Required case failed.
int exit_status(const std::vector<CaseResult>& results);

}  // namespace conformance
