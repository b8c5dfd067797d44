#include "conformance/farm/worker_link.hpp"
#include "common/transport.hpp"

#include <fmt/format.h>

namespace farmconf {

using Clock = std::chrono::steady_clock;

WorkerLink::WorkerLink(zmq::context_t& context, const std::string& endpoint, Ms timeout, std::string worker_id,
                       std::string robot)
    : socket_(context, zmq::socket_type::dealer),
      timeout_(timeout),
      worker_id_(std::move(worker_id)),
      robot_(std::move(robot)),
      last_sent_(Clock::now()) {
  // A short linger so the Goodbye of the destructor still leaves.
  socket_.set(zmq::sockopt::linger, 200);
  try {
    socket_.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw CaseFailure(fmt::format("cannot connect to '{}': {}", endpoint, e.what()));
  }
}

WorkerLink::~WorkerLink() {
  try {
    if (greeted_ && !said_goodbye_) goodbye("farm-conformance case finished");
  } catch (...) {  // a destructor never throws; the server releases the tasks on its own
  }
}

Ms WorkerLink::heartbeat() const { return Ms(welcome_.heartbeat_ms() > 0 ? welcome_.heartbeat_ms() : 1000); }
Ms WorkerLink::dead_after() const { return heartbeat() * std::max(1u, welcome_.liveness()); }

void WorkerLink::send(const fpb::WorkerMessage& m) { send_frames({m.SerializeAsString()}); }

void WorkerLink::send_frames(const std::vector<std::string>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i)
    socket_.send(zmq::buffer(frames[i]), i + 1 < frames.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
  last_sent_ = Clock::now();
}

std::optional<fpb::ServerMessage> WorkerLink::receive(Ms wait) {
  const auto deadline = Clock::now() + wait;
  for (;;) {
    if (heartbeating && greeted_ && Clock::now() - last_sent_ >= heartbeat()) send(heartbeat_message());
    const auto now = Clock::now();
    if (now >= deadline) return std::nullopt;
    auto slice = std::chrono::duration_cast<Ms>(deadline - now);
    if (heartbeating && greeted_) slice = std::min(slice, std::max(Ms(1), heartbeat() / 4));
    if (!isee::transport::wait_readable(socket_, slice)) continue;
    const auto frames = isee::transport::receive_frames(socket_);
    heard_.push_back(Clock::now());
    if (frames.size() != 1)
      throw CaseFailure(fmt::format("the server sent a message of {} frames; isee.farm messages carry one (farm.md 2)",
                                    frames.size()));
    fpb::ServerMessage m;
    if (!m.ParseFromString(frames[0]))
      throw CaseFailure(
          fmt::format("the server sent {} bytes that are not a parsable ServerMessage", frames[0].size()));
    if (m.has_task()) tasks_.push_back(m.task());
    return m;
  }
}

std::vector<fpb::ServerMessage> WorkerLink::collect(Ms duration) {
  std::vector<fpb::ServerMessage> out;
  const auto until = Clock::now() + duration;
  while (Clock::now() < until)
    if (auto m = receive(std::chrono::duration_cast<Ms>(until - Clock::now()))) out.push_back(std::move(*m));
  return out;
}

std::optional<fpb::ServerMessage> WorkerLink::reply(Ms wait) {
  const auto until = Clock::now() + wait;
  while (Clock::now() < until) {
    auto m = receive(std::chrono::duration_cast<Ms>(until - Clock::now()));
    if (m && !m->has_heartbeat() && !m->has_task()) return m;
  }
  return std::nullopt;
}

fpb::ServerMessage WorkerLink::hello(const std::string& protocol, unsigned major, unsigned minor, unsigned capacity) {
  send(hello_message(protocol, major, minor, worker_id_, capacity, robot_));
  auto m = reply(timeout_);
  require(m.has_value(), "Hello {} {}.{} got no reply (neither Welcome nor Error) within {} ms", protocol, major, minor,
          timeout_.count());
  if (m->has_welcome()) {
    welcome_ = m->welcome();
    greeted_ = true;
    said_goodbye_ = false;
  }
  return *m;
}

const fpb::Welcome& WorkerLink::greet(unsigned capacity) {
  const auto m = hello(kProtocol, kMajor, 0, capacity);
  require(m.has_welcome(), "a correct Hello (isee.farm 1.0, worker '{}', capacity {}, robot '{}') was answered with {}",
          worker_id_, capacity, robot_, describe(m));
  return welcome_;
}

fpb::Task WorkerLink::next_task(Ms wait) {
  const auto until = Clock::now() + wait;
  while (tasks_.empty()) {
    const auto now = Clock::now();
    require(now < until,
            "no Task within {} ms of asking (is the server started with enough generations, see "
            "farm-conformance.md?)",
            wait.count());
    auto m = receive(std::chrono::duration_cast<Ms>(until - now));
    if (m && m->has_error()) throw CaseFailure("waiting for a Task the server sent " + describe(*m));
  }
  auto t = std::move(tasks_.front());
  tasks_.pop_front();
  return t;
}

void WorkerLink::answer(const fpb::Task& task, double fitness) {
  send(result_message(task.task_id(), task.attempt(), fitness));
}

void WorkerLink::goodbye(const std::string& reason) {
  send(goodbye_message(reason));
  said_goodbye_ = true;
}

}  // namespace farmconf
