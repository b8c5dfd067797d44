#include "hinton/wire/farm_worker.hpp"

#include <spdlog/spdlog.h>

#include <deque>
#include <map>
#include <thread>
#include <zmq.hpp>

#include "hinton/wire/eval_codec.hpp"

namespace hinton::wire {
namespace {

using Clock = std::chrono::steady_clock;

struct Leased {
  fpb::Task task;
};

}  // namespace

struct FarmWorker::Impl {
  WorkerOptions options;
  SimPort& port;
  zmq::context_t context{1};
  std::unique_ptr<zmq::socket_t> socket;
  Clock::time_point last_heard;
  Clock::time_point last_sent;
  std::deque<fpb::Task> queue;
  std::chrono::milliseconds heartbeat;
  unsigned liveness;
  bool welcomed = false;
  std::size_t busy = 0;

  Impl(WorkerOptions o, SimPort& p) : options(std::move(o)), port(p), heartbeat(options.heartbeat), liveness(options.liveness) {}

  void connect() {
    socket = std::make_unique<zmq::socket_t>(context, zmq::socket_type::dealer);
    socket->set(zmq::sockopt::linger, 0);
    socket->set(zmq::sockopt::maxmsgsize, std::int64_t{256} << 20);
    socket->connect(options.server);
    fpb::WorkerMessage m;
    *m.mutable_hello() = make_farm_hello(options.worker_id, options.capacity, port.layout().robot);
    send(m);
    welcomed = false;
    last_heard = Clock::now();
  }

  void send(const fpb::WorkerMessage& m) {
    socket->send(zmq::buffer(m.SerializeAsString()), zmq::send_flags::dontwait);
    last_sent = Clock::now();
  }

  // Handles every waiting message; returns false when none was waiting.
  bool receive_one(std::chrono::milliseconds wait) {
    zmq::pollitem_t item{socket->handle(), 0, ZMQ_POLLIN, 0};
    try {
      if (zmq::poll(&item, 1, wait) == 0) return false;
    } catch (const zmq::error_t& e) {
      if (e.num() == EINTR) return false;  // a signal: the caller checks its stop flag
      throw;
    }
    zmq::message_t msg;
    if (!socket->recv(msg, zmq::recv_flags::dontwait)) return false;
    last_heard = Clock::now();
    fpb::ServerMessage m;
    if (!m.ParseFromArray(msg.data(), static_cast<int>(msg.size()))) {
      spdlog::warn("unparsable message from the server ({} bytes) ignored", msg.size());
      return true;
    }
    switch (m.body_case()) {
      case fpb::ServerMessage::kWelcome:
        welcomed = true;
        if (m.welcome().heartbeat_ms() > 0) heartbeat = std::chrono::milliseconds(m.welcome().heartbeat_ms());
        if (m.welcome().liveness() > 0) liveness = m.welcome().liveness();
        spdlog::info("joined run {} at {} (heartbeat {} ms)", m.welcome().run_id(), options.server, heartbeat.count());
        break;
      case fpb::ServerMessage::kTask: queue.push_back(m.task()); break;
      case fpb::ServerMessage::kCancel:
        for (auto id : m.cancel().task_ids())
          std::erase_if(queue, [&](const fpb::Task& t) { return t.task_id() == id; });
        break;
      case fpb::ServerMessage::kError:
        if (m.error().code() == fpb::VERSION_MISMATCH || m.error().code() == fpb::BAD_REQUEST)
          throw std::runtime_error("the server refused this worker: " + m.error().text());
        spdlog::warn("server error: {}", m.error().text());
        break;
      default: break;  // heartbeat
    }
    return true;
  }

  void heartbeat_if_due() {
    if (Clock::now() - last_sent < heartbeat) return;
    fpb::WorkerMessage m;
    m.mutable_heartbeat()->set_busy(static_cast<std::uint32_t>(busy));
    send(m);
  }

  bool server_silent() const { return Clock::now() - last_heard > heartbeat * liveness; }
};

FarmWorker::FarmWorker(WorkerOptions options, SimPort& port) : impl_(std::make_unique<Impl>(std::move(options), port)) {}
FarmWorker::~FarmWorker() = default;

void FarmWorker::run(const std::function<bool()>& stop) {
  Impl& w = *impl_;
  auto backoff = w.options.heartbeat;
  w.connect();
  while (!stop()) {
    w.receive_one(std::min(w.heartbeat, std::chrono::milliseconds(100)));
    while (w.receive_one(std::chrono::milliseconds(0))) {
    }
    if (w.server_silent()) {
      spdlog::warn("server {} silent for {} ms; reconnecting in {} ms", w.options.server,
                   (w.heartbeat * w.liveness).count(), backoff.count());
      w.queue.clear();  // the server reissues them
      const auto until = Clock::now() + backoff;
      while (Clock::now() < until && !stop()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      backoff = std::min(backoff * 2, w.options.max_backoff);
      ++stats_.reconnects;
      w.connect();
      continue;
    }
    if (w.welcomed) backoff = w.options.heartbeat;
    w.heartbeat_if_due();
    if (w.queue.empty()) continue;

    // Evaluate everything leased so far as one batch.
    std::vector<fpb::Task> batch;
    while (!w.queue.empty() && batch.size() < w.options.capacity) {
      batch.push_back(std::move(w.queue.front()));
      w.queue.pop_front();
    }
    std::vector<EvalTask> tasks;
    std::vector<std::size_t> index;  // tasks[k] is batch[index[k]]
    std::vector<EvalResult> results(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      try {
        tasks.push_back(decode(batch[i]));
        index.push_back(i);
      } catch (const std::exception& e) {
        results[i].task_id = batch[i].task_id();
        results[i].status = EvalStatus::Error;
        results[i].error = std::string("bad task: ") + e.what();
        ++stats_.errors;
      }
    }
    w.busy = batch.size();
    EvaluateOptions opt;
    opt.max_concurrent_episodes = w.options.max_concurrent_episodes;
    opt.clock = [] { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); };
    // Polled every tick: keeps the heartbeat going and queues tasks that arrive meanwhile.
    opt.cancelled = [&] {
      w.heartbeat_if_due();
      while (w.receive_one(std::chrono::milliseconds(0))) {
      }
      return stop();
    };
    std::vector<EvalResult> evaluated;
    // One Result per leased task, echoing its attempt (bad tasks were answered ERROR above).
    auto send_results = [&] {
      for (std::size_t k = 0; k < tasks.size(); ++k) results[index[k]] = evaluated[k];
      for (std::size_t i = 0; i < batch.size(); ++i) {
        fpb::WorkerMessage m;
        encode(results[i], *m.mutable_result());
        m.mutable_result()->set_attempt(batch[i].attempt());
        w.send(m);
      }
    };
    try {
      evaluated = evaluate(tasks, w.port, opt);
    } catch (const std::exception& e) {  // the simulator connection failed: report, let the server reissue
      spdlog::error("evaluation failed: {}", e.what());
      evaluated.assign(tasks.size(), EvalResult{});
      for (std::size_t k = 0; k < tasks.size(); ++k) {
        evaluated[k].task_id = tasks[k].task_id;
        evaluated[k].status = EvalStatus::Aborted;
        evaluated[k].error = e.what();
      }
      ++stats_.errors;
      send_results();
      throw;  // the caller (hinton worker) restarts with a fresh simulator connection
    }
    send_results();
    stats_.tasks += batch.size();
    w.busy = 0;
  }
  fpb::WorkerMessage bye;
  bye.mutable_goodbye()->set_reason("stopped");
  w.send(bye);
}

}  // namespace hinton::wire
