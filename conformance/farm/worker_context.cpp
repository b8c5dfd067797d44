#include "conformance/farm/worker_context.hpp"
#include "common/transport.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace farmconf {

using Clock = std::chrono::steady_clock;
namespace npb = isee::net::v1;

npb::Network aibo_reflex_network() {
  npb::Network n;
  n.set_name("farm-conformance aibo reflex");
  auto neuron = [&](unsigned id, npb::Neuron::Role role, const char* name, double bias) {
    auto* x = n.add_neurons();
    x->set_id(id);
    x->set_role(role);
    x->set_name(name);
    x->set_bias(bias);
  };
  auto synapse = [&](unsigned from, unsigned to, double w) {
    auto* s = n.add_synapses();
    s->set_source(from);
    s->set_target(to);
    s->set_weight(w);
  };
  neuron(0, npb::Neuron::INPUT, "rf1.angle", 0.0);
  neuron(1, npb::Neuron::INPUT, "rf2.angle", 0.0);
  neuron(2, npb::Neuron::HIDDEN, "", 0.1);
  neuron(3, npb::Neuron::OUTPUT, "rf1.cmd", 0.3);
  neuron(4, npb::Neuron::OUTPUT, "rf2.cmd", -0.2);
  synapse(0, 2, 1.5);
  synapse(2, 3, -2.0);
  synapse(3, 3, 0.8);
  synapse(1, 4, -1.0);
  synapse(3, 4, 0.5);
  return n;
}

WorkerContext::WorkerContext(const WorkerOptions& options, zmq::context_t& zmq)
    : options_(options), router_(zmq, zmq::socket_type::router), last_sent_(Clock::now()) {
  router_.set(zmq::sockopt::linger, 0);
  router_.set(zmq::sockopt::router_mandatory, 1);
  try {
    router_.bind(options.bind);
  } catch (const zmq::error_t& e) {
    throw CaseFailure(fmt::format("cannot bind '{}': {}", options.bind, e.what()));
  }
  endpoint_ = router_.get(zmq::sockopt::last_endpoint);
  child_ = std::make_unique<ChildProcess>(substitute_endpoint(options.command, endpoint_));
}

WorkerContext::~WorkerContext() { child_.reset(); }

std::string WorkerContext::worker_state() {
  if (child_->running()) return "";
  auto line = child_->last_stderr_line();
  return fmt::format("; the worker {}{}", ChildProcess::describe_status(*child_->wait_exit(Ms(0))),
                     line.empty() ? "" : ", its last stderr line: " + line);
}

std::optional<Incoming> WorkerContext::receive(Ms wait) {
  const auto deadline = Clock::now() + wait;
  for (;;) {
    if (heartbeating && welcomed_ && Clock::now() - last_sent_ >= heartbeat_) {
      fpb::ServerMessage hb;
      hb.mutable_heartbeat();
      send(hb);
    }
    const auto now = Clock::now();
    if (now >= deadline) return std::nullopt;
    auto slice = std::min(std::chrono::duration_cast<Ms>(deadline - now), Ms(50));
    if (heartbeating && welcomed_) slice = std::min(slice, std::max(Ms(1), heartbeat_ / 4));
    if (!isee::transport::wait_readable(router_, slice)) {
      // A worker that died says nothing more: fail now rather than at the timeout.
      if (!child_->running()) {
        if (exit_expected) return std::nullopt;
        throw CaseFailure("the worker stopped" + worker_state());
      }
      continue;
    }
    const auto frames = isee::transport::receive_frames(router_);
    const auto at = Clock::now();
    require(frames.size() == 2,
            "the worker sent a message of {} payload frames; isee.farm messages carry one (farm.md 2)",
            frames.size() - 1);
    Incoming in{{}, at};
    require(in.message.ParseFromString(frames[1]), "the worker sent {} bytes that are not a parsable WorkerMessage",
            frames[1].size());
    if (routing_.empty() || in.message.has_hello()) routing_ = frames[0];
    if (in.message.has_result()) results_.push_back(in.message.result());
    return in;
  }
}

std::vector<Incoming> WorkerContext::collect(Ms duration) {
  std::vector<Incoming> out;
  const auto until = Clock::now() + duration;
  while (Clock::now() < until)
    if (auto m = receive(std::chrono::duration_cast<Ms>(until - Clock::now()))) out.push_back(std::move(*m));
  return out;
}

fpb::Hello WorkerContext::expect_hello() {
  const auto m = receive(options_.timeout);
  require(m.has_value(), "the worker sent nothing within {} ms of starting{}", options_.timeout.count(),
          worker_state());
  require(m->message.has_hello(), "the worker's first message was {}, expected a Hello", describe(m->message));
  return m->message.hello();
}

void WorkerContext::welcome(unsigned heartbeat_ms, unsigned liveness) {
  send(welcome_message("farm-conformance", heartbeat_ms, liveness));
  heartbeat_ = Ms(heartbeat_ms);
  welcomed_ = true;
}

fpb::Hello WorkerContext::greet(unsigned heartbeat_ms, unsigned liveness) {
  auto h = expect_hello();
  welcome(heartbeat_ms, liveness);
  return h;
}

void WorkerContext::send(const fpb::ServerMessage& m) { send_frames({m.SerializeAsString()}); }

void WorkerContext::send(const fpb::Task& t) {
  fpb::ServerMessage m;
  *m.mutable_task() = t;
  send(m);
}

void WorkerContext::send_frames(const std::vector<std::string>& frames) {
  require(!routing_.empty(), "nothing to send to: the worker has not said Hello");
  try {
    router_.send(zmq::buffer(routing_), zmq::send_flags::sndmore);
    for (std::size_t i = 0; i < frames.size(); ++i)
      router_.send(zmq::buffer(frames[i]), i + 1 < frames.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
  } catch (const zmq::error_t& e) {
    throw CaseFailure(fmt::format("cannot send to the worker: {}{}", e.what(), worker_state()));
  }
  last_sent_ = Clock::now();
}

fpb::Task WorkerContext::task(std::uint64_t id, std::uint64_t seed, unsigned steps, std::uint32_t attempt) const {
  fpb::Task t;
  t.set_task_id(id);
  t.set_attempt(attempt);
  t.set_lease_ms(600000);
  t.set_generation(1);
  *t.mutable_network() = options_.network;
  auto* s = t.mutable_spec();
  s->set_steps(steps == 0 ? options_.steps : steps);
  s->set_trials(1);
  s->add_trial_seeds(seed);
  s->set_combine(fpb::EvalSpec::MEAN);
  auto* term = s->add_terms();
  term->set_kind(fpb::FitnessTerm::SIGNED_SQUARE_SUM);
  term->set_channel(options_.fitness_channel);
  term->set_weight(1.0);
  term->set_name("distance");
  return t;
}

fpb::Result WorkerContext::await_result(std::uint64_t task_id, Ms wait) {
  auto found = [&]() -> std::optional<fpb::Result> {
    auto it =
        std::find_if(results_.begin(), results_.end(), [&](const fpb::Result& r) { return r.task_id() == task_id; });
    if (it == results_.end()) return std::nullopt;
    auto r = *it;
    results_.erase(it);
    return r;
  };
  const auto until = Clock::now() + wait;
  for (;;) {
    if (auto r = found()) return *r;
    const auto now = Clock::now();
    require(now < until, "no Result for task {} within {} ms{}", task_id, wait.count(), worker_state());
    (void)receive(std::chrono::duration_cast<Ms>(until - now));
  }
}

}  // namespace farmconf
