#pragma once
// Builders for the isee.farm messages the cases send, and short descriptions of received ones
// for failure texts ("Error{VERSION_MISMATCH 'text'}", "a Task 17 (attempt 2)").
#include <cstdint>
#include <string>

#include "proto/farm.pb.h"

namespace farmconf {

namespace fpb = isee::farm::v1;

inline constexpr const char* kProtocol = "isee.farm";
inline constexpr unsigned kMajor = 1;

fpb::WorkerMessage hello_message(const std::string& protocol, unsigned major, unsigned minor,
                                 const std::string& worker_id, unsigned capacity, const std::string& robot);
fpb::WorkerMessage heartbeat_message(unsigned busy = 0);
fpb::WorkerMessage goodbye_message(const std::string& reason);
// An OK Result for the task (echoing task_id and attempt) with the given fitness.
fpb::WorkerMessage result_message(std::uint64_t task_id, std::uint32_t attempt, double fitness);

fpb::ServerMessage welcome_message(const std::string& run_id, unsigned heartbeat_ms, unsigned liveness);
fpb::ServerMessage error_message(fpb::ErrorCode code, const std::string& text);
fpb::ServerMessage cancel_message(std::uint64_t task_id);

std::string code_name(fpb::ErrorCode code);
std::string describe(const fpb::ServerMessage& m);
std::string describe(const fpb::WorkerMessage& m);

}  // namespace farmconf
