// The --worker cases: farm-conformance acts as an evolution server against a worker it starts
// (farm.md 3, 4, 5). Every case has a fresh worker process and a fresh endpoint.
#include <sys/wait.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "conformance/farm/worker_context.hpp"

namespace farmconf {
namespace {

using Clock = std::chrono::steady_clock;

// Long tasks (heartbeats while busy, Cancel of a queued task) run this many ordinary tasks' ticks.
constexpr unsigned kLongFactor = 25;
// heartbeat.busy needs an evaluation well above the 300 ms it judges, even on a fast idle machine
// (1250 steps took 240 ms there).
constexpr unsigned kBusyFactor = 100;

Ms result_wait(const WorkerContext& ctx, unsigned factor = 1) { return ctx.options().timeout * factor; }

void expect_ok(const fpb::Result& r, std::uint64_t task_id, std::uint32_t attempt) {
  require(r.status() == fpb::OK || r.status() == fpb::FELL, "task {} ended {} ('{}'), expected OK or FELL", task_id,
          fpb::EvalStatus_Name(r.status()), r.text());
  require(r.attempt() == attempt, "the Result for task {} echoes attempt {}, expected {}", task_id, r.attempt(),
          attempt);
  require(std::isfinite(r.fitness()), "the Result for task {} has fitness {}", task_id, r.fitness());
  require(r.ticks() > 0, "the Result for task {} reports 0 ticks simulated", task_id);
}

// The longest silence of the worker from `since` on, given the messages heard.
Ms longest_gap(const std::vector<Incoming>& heard, Clock::time_point since, Clock::time_point until) {
  Ms gap{0};
  auto last = since;
  for (const auto& m : heard) {
    gap = std::max(gap, std::chrono::duration_cast<Ms>(m.at - last));
    last = m.at;
  }
  return std::max(gap, std::chrono::duration_cast<Ms>(until - last));
}

std::string hello(WorkerContext& ctx) {
  const auto h = ctx.expect_hello();
  require(h.protocol() == kProtocol, "Hello.protocol = '{}', expected 'isee.farm'", h.protocol());
  require(h.major() == kMajor, "Hello.major = {}, expected 1", h.major());
  require(!h.worker_id().empty(), "Hello.worker_id is empty");
  require(h.capacity() >= 1, "Hello.capacity is 0");
  require(!h.robot().empty(), "Hello.robot is empty");
  return fmt::format("Hello isee.farm {}.{} from '{}', capacity {}, robot '{}'", h.major(), h.minor(), h.worker_id(),
                     h.capacity(), h.robot());
}

std::string task_result(WorkerContext& ctx) {
  ctx.greet();
  ctx.send(ctx.task(101, 1, 0, 3));
  const auto r = ctx.await_result(101, result_wait(ctx));
  expect_ok(r, 101, 3);
  return fmt::format("task 101 (attempt 3, {} steps) answered {} with fitness {} over {} ticks", ctx.options().steps,
                     fpb::EvalStatus_Name(r.status()), r.fitness(), r.ticks());
}

std::string result_terms(WorkerContext& ctx) {
  ctx.greet();
  ctx.send(ctx.task(111, 2));
  const auto r = ctx.await_result(111, result_wait(ctx));
  expect_ok(r, 111, 1);
  require(r.terms_size() == 1, "the Result reports {} terms for a spec of one term", r.terms_size());
  require(r.terms(0).name() == "distance", "the term is reported as '{}', expected its given name 'distance'",
          r.terms(0).name());
  require(r.terms(0).value() == r.fitness(), "one term of one trial: fitness {} differs from the term's value {}",
          r.fitness(), r.terms(0).value());
  require(r.wall_time_s() >= 0, "wall_time_s is negative ({})", r.wall_time_s());
  return fmt::format("term 'distance' = fitness {}; wall time {} s", r.fitness(), r.wall_time_s());
}

std::string unbound_channel(WorkerContext& ctx) {
  ctx.greet();
  auto t = ctx.task(121, 1);
  t.mutable_network()->mutable_neurons(0)->set_name("farm-conformance.no_such_channel");
  ctx.send(t);
  const auto r = ctx.await_result(121, result_wait(ctx));
  require(r.status() == fpb::ERROR,
          "a network reading the channel 'farm-conformance.no_such_channel' ended {}, "
          "expected ERROR",
          fpb::EvalStatus_Name(r.status()));
  require(!r.text().empty(), "the ERROR result has no text");
  return fmt::format("unbound input channel answered ERROR: '{}'", r.text());
}

std::string bad_network(WorkerContext& ctx) {
  ctx.greet();
  auto t = ctx.task(131, 1);
  auto* s = t.mutable_network()->add_synapses();  // a synapse into an INPUT neuron is invalid (network.md)
  s->set_source(3);
  s->set_target(0);
  s->set_weight(1.0);
  ctx.send(t);
  const auto r = ctx.await_result(131, result_wait(ctx));
  require(r.status() == fpb::ERROR, "a network with a synapse into an input neuron ended {}, expected ERROR",
          fpb::EvalStatus_Name(r.status()));
  require(!r.text().empty(), "the ERROR result has no text");
  ctx.send(ctx.task(132, 1));
  expect_ok(ctx.await_result(132, result_wait(ctx)), 132, 1);
  return fmt::format("invalid network answered ERROR ('{}'); the next task was evaluated", r.text());
}

std::string idle_heartbeat(WorkerContext& ctx) {
  ctx.greet(200, 3);
  const auto start = Clock::now();
  const auto heard = ctx.collect(Ms(1500));
  const auto gap = longest_gap(heard, start, Clock::now());
  require(gap < Ms(600), "the idle worker was silent for {} ms; heartbeat 200 ms x liveness 3 = 600 ms", gap.count());
  return fmt::format("idle worker sent {} messages in 1500 ms, longest silence {} ms (heartbeat 200 ms)", heard.size(),
                     gap.count());
}

std::string busy_heartbeat(WorkerContext& ctx) {
  ctx.greet(100, 3);
  const unsigned steps = ctx.options().steps * kBusyFactor;
  const auto start = Clock::now();
  ctx.send(ctx.task(141, 1, steps));
  std::vector<Incoming> heard;
  for (;;) {
    auto m = ctx.receive(result_wait(ctx, kBusyFactor));
    require(m.has_value(), "no Result for the {}-step task 141 within {} ms{}", steps,
            result_wait(ctx, kBusyFactor).count(), ctx.worker_state());
    if (m->message.has_result() && m->message.result().task_id() == 141) break;
    heard.push_back(*m);
  }
  const auto took = std::chrono::duration_cast<Ms>(Clock::now() - start);
  const auto gap = longest_gap(heard, start, Clock::now());
  if (took < Ms(300))
    throw CaseSkipped(fmt::format("the {}-step task took only {} ms, too short to tell", steps, took.count()));
  require(gap < Ms(300), "while evaluating for {} ms the worker was silent for {} ms; heartbeat 100 ms x liveness 3",
          took.count(), gap.count());
  return fmt::format("{} heartbeats during a {} ms evaluation, longest silence {} ms", heard.size(), took.count(),
                     gap.count());
}

std::string cancel_queued(WorkerContext& ctx) {
  ctx.greet(100);
  ctx.send(ctx.task(151, 1, ctx.options().steps * kLongFactor));
  // Sent together, 151 and 152 may reach the worker as one batch, and a started task need not
  // stop: 152 goes out once the worker says it is evaluating 151 (Heartbeat.busy).
  const auto until = Clock::now() + result_wait(ctx, kLongFactor);
  bool started = false;
  while (!started && Clock::now() < until) {
    const auto m = ctx.receive(Ms(50));
    started = m && m->message.has_heartbeat() && m->message.heartbeat().busy() >= 1;
    if (std::any_of(ctx.results().begin(), ctx.results().end(),
                    [](const fpb::Result& x) { return x.task_id() == 151; }))
      throw CaseSkipped("task 151 was answered before the worker reported it in progress (Heartbeat.busy)");
  }
  if (!started) throw CaseSkipped("the worker never reported task 151 in progress (Heartbeat.busy)");
  ctx.send(ctx.task(152, 2));
  ctx.send(cancel_message(152));
  const auto r = ctx.await_result(151, result_wait(ctx, kLongFactor));
  expect_ok(r, 151, 1);
  (void)ctx.collect(Ms(500));
  const bool answered = std::any_of(ctx.results().begin(), ctx.results().end(), [](const fpb::Result& x) {
    return x.task_id() == 152 && x.status() != fpb::ABORTED;
  });
  require(!answered, "task 152, cancelled right after it was sent, was still evaluated and answered");
  return "a task cancelled before it started was not evaluated";
}

std::string determinism(WorkerContext& ctx) {
  ctx.greet();
  ctx.send(ctx.task(161, 7));
  const auto a = ctx.await_result(161, result_wait(ctx));
  ctx.send(ctx.task(162, 7));
  const auto b = ctx.await_result(162, result_wait(ctx));
  expect_ok(a, 161, 1);
  expect_ok(b, 162, 1);
  const double fa = a.fitness(), fb = b.fitness();
  require(std::memcmp(&fa, &fb, sizeof(double)) == 0 && a.status() == b.status() && a.ticks() == b.ticks(),
          "the same task (seed 7) evaluated twice gave fitness {:.17g} / {:.17g}, status {} / {}, ticks {} / {}",
          a.fitness(), b.fitness(), fpb::EvalStatus_Name(a.status()), fpb::EvalStatus_Name(b.status()), a.ticks(),
          b.ticks());
  return fmt::format("the same task twice: fitness {:.17g} bit for bit, {} ticks", a.fitness(), a.ticks());
}

std::string malformed_messages(WorkerContext& ctx) {
  ctx.greet();
  ctx.send_frames({std::string("\xff\xff\xff\xff not protobuf", 17)});
  ctx.send_frames({std::string()});
  ctx.send_frames({std::string("\xa0\x06\x01", 3)});  // only the unknown field 100
  ctx.send(error_message(fpb::MALFORMED, "farm-conformance: your last message was unparsable"));
  ctx.send(cancel_message(0xFFFF'FFFF'FFFF'FF00ULL));
  (void)ctx.collect(Ms(200));
  ctx.send(ctx.task(171, 1));
  expect_ok(ctx.await_result(171, result_wait(ctx)), 171, 1);
  require(ctx.child().running(), "the worker stopped{}", ctx.worker_state());
  return "garbage, an empty frame, an unknown field, Error{MALFORMED} and a Cancel of an unknown task survived; "
         "the next task was evaluated";
}

// Answers the Hello with a refusal and watches the worker for `window`: Hellos counted, exit noted.
struct Refusal {
  unsigned hellos = 0;
  std::optional<int> status;
  Ms after{0};
};

Refusal refuse(WorkerContext& ctx, Ms window) {
  (void)ctx.expect_hello();
  ctx.send(error_message(fpb::VERSION_MISMATCH, "farm-conformance: this server speaks isee.farm 9.0 only"));
  ctx.exit_expected = true;
  Refusal r;
  const auto start = Clock::now();
  while (Clock::now() - start < window) {
    if (auto m = ctx.receive(Ms(50)); m && m->message.has_hello()) ++r.hellos;
    if ((r.status = ctx.child().wait_exit(Ms(0)))) break;
  }
  r.after = std::chrono::duration_cast<Ms>(Clock::now() - start);
  return r;
}

std::string refusal_backoff(WorkerContext& ctx) {
  const auto r = refuse(ctx, Ms(3000));
  if (r.status) return fmt::format("after VERSION_MISMATCH the worker stopped within {} ms", r.after.count());
  require(r.hellos <= 3, "after VERSION_MISMATCH the worker said Hello {} more times within 3 s (at most one a second)",
          r.hellos);
  return fmt::format("after VERSION_MISMATCH the worker said Hello {} more times within 3 s", r.hellos);
}

std::string refusal_exit(WorkerContext& ctx) {
  const auto r = refuse(ctx, Ms(5000));
  require(r.status.has_value(), "the worker still runs 5 s after its Hello was refused with VERSION_MISMATCH");
  require(!(WIFEXITED(*r.status) && WEXITSTATUS(*r.status) == 0), "the refused worker exited with status 0");
  return fmt::format("the refused worker {} after {} ms", ChildProcess::describe_status(*r.status), r.after.count());
}

std::string server_silent(WorkerContext& ctx) {
  const auto first = ctx.greet(100, 3);
  ctx.heartbeating = false;  // the server goes silent
  const auto start = Clock::now();
  const auto until = start + ctx.options().timeout;
  for (;;) {
    require(Clock::now() < until, "the worker did not say Hello again within {} ms of the server going silent",
            ctx.options().timeout.count());
    auto m = ctx.receive(std::chrono::duration_cast<Ms>(until - Clock::now()));
    if (!m || !m->message.has_hello()) continue;
    const auto after = std::chrono::duration_cast<Ms>(m->at - start);
    require(m->message.hello().worker_id() == first.worker_id(), "the worker came back as '{}', was '{}'",
            m->message.hello().worker_id(), first.worker_id());
    require(after >= Ms(300), "the worker gave the server up after {} ms, before heartbeat 100 ms x liveness 3",
            after.count());
    return fmt::format("the worker said Hello again as '{}' {} ms after the server went silent", first.worker_id(),
                       after.count());
  }
}

std::string goodbye_on_stop(WorkerContext& ctx) {
  ctx.greet();
  (void)ctx.collect(Ms(200));
  ctx.exit_expected = true;
  ctx.child().request_stop();
  const auto until = Clock::now() + ctx.options().timeout;
  while (Clock::now() < until) {
    auto m = ctx.receive(Ms(100));
    if (m && m->message.has_goodbye()) return fmt::format("SIGTERM: Goodbye '{}'", m->message.goodbye().reason());
    if (!m && !ctx.child().running()) break;
  }
  throw CaseFailure("the worker stopped on SIGTERM without a Goodbye" + ctx.worker_state());
}

}  // namespace

std::vector<WorkerCase> worker_cases() {
  const auto R = Level::Required;
  const auto S = Level::Recommended;
  return {
      {"hello", R, "the worker's first message is a Hello isee.farm 1.x with worker_id, capacity >= 1 and robot",
       hello},
      {"task.result", R, "a Task is answered with one Result echoing task_id and attempt, OK or FELL, finite fitness",
       task_result},
      {"result.terms", S, "the Result reports the spec's one term by name, equal to the fitness", result_terms},
      {"task.unbound_channel", R, "a network reading a channel the simulator lacks is answered ERROR with a text",
       unbound_channel},
      {"task.bad_network", R, "an invalid network is answered ERROR; the worker evaluates the next task", bad_network},
      {"heartbeat.idle", R, "an idle worker is never silent for heartbeat_ms x liveness (200 ms x 3)", idle_heartbeat},
      {"heartbeat.busy", R, "a worker evaluating a long task is never silent for heartbeat_ms x liveness (100 ms x 3)",
       busy_heartbeat},
      {"cancel.queued", S, "a task cancelled before it started is not answered", cancel_queued},
      {"determinism", R, "the same task (same seed) evaluated twice gives bit-identical fitness", determinism},
      {"malformed.server_messages", R, "garbage, empty, unknown-field and unexpected messages do not stop the worker",
       malformed_messages},
      {"refusal.backoff", R, "after Error{VERSION_MISMATCH} the worker stops or says Hello at most once a second",
       refusal_backoff},
      {"refusal.exit", S, "a worker refused with VERSION_MISMATCH exits with a non-zero status", refusal_exit},
      {"reconnect.server_silent", S, "a worker whose server falls silent says Hello again with the same worker_id",
       server_silent},
      {"goodbye.on_stop", S, "a worker stopped with SIGTERM says Goodbye", goodbye_on_stop},
  };
}

}  // namespace farmconf
