#include "conformance/farm/messages.hpp"

#include <fmt/format.h>

namespace farmconf {

fpb::WorkerMessage hello_message(const std::string& protocol, unsigned major, unsigned minor,
                                 const std::string& worker_id, unsigned capacity, const std::string& robot) {
  fpb::WorkerMessage m;
  auto* h = m.mutable_hello();
  h->set_protocol(protocol);
  h->set_major(major);
  h->set_minor(minor);
  h->set_worker_id(worker_id);
  h->set_capacity(capacity);
  h->set_robot(robot);
  return m;
}

fpb::WorkerMessage heartbeat_message(unsigned busy) {
  fpb::WorkerMessage m;
  m.mutable_heartbeat()->set_busy(busy);
  return m;
}

fpb::WorkerMessage goodbye_message(const std::string& reason) {
  fpb::WorkerMessage m;
  m.mutable_goodbye()->set_reason(reason);
  return m;
}

fpb::WorkerMessage result_message(std::uint64_t task_id, std::uint32_t attempt, double fitness) {
  fpb::WorkerMessage m;
  auto* r = m.mutable_result();
  r->set_task_id(task_id);
  r->set_attempt(attempt);
  r->set_fitness(fitness);
  r->set_status(fpb::OK);
  r->set_ticks(1);
  return m;
}

fpb::ServerMessage welcome_message(const std::string& run_id, unsigned heartbeat_ms, unsigned liveness) {
  fpb::ServerMessage m;
  auto* w = m.mutable_welcome();
  w->set_protocol(kProtocol);
  w->set_major(kMajor);
  w->set_minor(0);
  w->set_run_id(run_id);
  w->set_heartbeat_ms(heartbeat_ms);
  w->set_liveness(liveness);
  return m;
}

fpb::ServerMessage error_message(fpb::ErrorCode code, const std::string& text) {
  fpb::ServerMessage m;
  m.mutable_error()->set_code(code);
  m.mutable_error()->set_text(text);
  return m;
}

fpb::ServerMessage cancel_message(std::uint64_t task_id) {
  fpb::ServerMessage m;
  m.mutable_cancel()->add_task_ids(task_id);
  return m;
}

std::string code_name(fpb::ErrorCode code) {
  const std::string& name = fpb::ErrorCode_Name(code);
  return name.empty() ? fmt::format("error code {}", static_cast<int>(code)) : name;
}

std::string describe(const fpb::ServerMessage& m) {
  switch (m.body_case()) {
    case fpb::ServerMessage::kWelcome:
      return fmt::format("a Welcome ({} {}.{})", m.welcome().protocol(), m.welcome().major(), m.welcome().minor());
    case fpb::ServerMessage::kHeartbeat: return "a Heartbeat";
    case fpb::ServerMessage::kTask:
      return fmt::format("a Task {} (attempt {})", m.task().task_id(), m.task().attempt());
    case fpb::ServerMessage::kError:
      return fmt::format("Error{{{} '{}'}}", code_name(m.error().code()), m.error().text());
    case fpb::ServerMessage::kCancel: return fmt::format("a Cancel of {} task(s)", m.cancel().task_ids_size());
    default: return "a ServerMessage without a body";
  }
}

std::string describe(const fpb::WorkerMessage& m) {
  switch (m.body_case()) {
    case fpb::WorkerMessage::kHello:
      return fmt::format("a Hello ({} {}.{}, worker '{}')", m.hello().protocol(), m.hello().major(), m.hello().minor(),
                         m.hello().worker_id());
    case fpb::WorkerMessage::kHeartbeat: return "a Heartbeat";
    case fpb::WorkerMessage::kResult:
      return fmt::format("a Result for task {} (attempt {}, status {})", m.result().task_id(), m.result().attempt(),
                         fpb::EvalStatus_Name(m.result().status()));
    case fpb::WorkerMessage::kGoodbye: return fmt::format("a Goodbye ('{}')", m.goodbye().reason());
    default: return "a WorkerMessage without a body";
  }
}

}  // namespace farmconf
