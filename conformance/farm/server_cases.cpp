// The --server cases: farm-conformance acts as a worker against an evolution server (farm.md 3, 5).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "conformance/farm/server_context.hpp"

namespace farmconf {
namespace {

using Clock = std::chrono::steady_clock;

// Long enough for a server to have answered or acted on what was just sent.
constexpr Ms kSettle{300};

void expect_error(const fpb::ServerMessage& m, fpb::ErrorCode code, const std::string& sent) {
  require(m.has_error(), "{} was answered with {}, expected Error{{{}}}", sent, describe(m), code_name(code));
  require(m.error().code() == code, "{} was refused with {}, expected {}", sent, code_name(m.error().code()),
          code_name(code));
  require(!m.error().text().empty(), "the {} error for {} has no text", code_name(code), sent);
}

// After a refusal the connection is not a worker: nothing but heartbeats may follow.
void expect_not_served(WorkerLink& l, const std::string& sent) {
  l.heartbeating = false;
  for (const auto& m : l.collect(kSettle))
    require(!m.has_task() && !m.has_welcome(), "after refusing {} the server still sent {}", sent, describe(m));
}

// No Error arrives within `wait` (tolerating `allowed`, e.g. UNKNOWN_TASK for a dropped result).
void expect_no_error(WorkerLink& l, Ms wait, const std::string& after,
                     fpb::ErrorCode allowed = fpb::ERROR_CODE_UNSPECIFIED) {
  for (const auto& m : l.collect(wait))
    require(!m.has_error() || (allowed != fpb::ERROR_CODE_UNSPECIFIED && m.error().code() == allowed),
            "after {} the server sent {}", after, describe(m));
}

std::optional<Ledger> read_ledger(ServerContext& ctx) {
  if (!ctx.ledger().available()) return std::nullopt;
  return ctx.ledger().read();
}

// Waits on `l` for a task with `task_id`, answering every other task it is given meanwhile.
fpb::Task await_task(WorkerLink& l, std::uint64_t task_id, Ms wait, const std::string& what) {
  const auto until = Clock::now() + wait;
  for (;;) {
    const auto left = std::chrono::duration_cast<Ms>(until - Clock::now());
    require(left.count() > 0, "task {} {} did not reach another worker within {} ms", task_id, what, wait.count());
    fpb::Task t;
    try {
      t = l.next_task(left);
    } catch (const CaseFailure&) {
      throw CaseFailure(
          fmt::format("task {} {} did not reach another worker within {} ms", task_id, what, wait.count()));
    }
    if (t.task_id() == task_id) return t;
    l.answer(t);
  }
}

std::string hello(ServerContext& ctx) {
  auto l = ctx.link();
  const auto m = l->hello(kProtocol, kMajor, 0);
  require(m.has_welcome(), "Hello isee.farm 1.0 was answered with {}", describe(m));
  const auto& w = m.welcome();
  require(w.protocol() == kProtocol, "Welcome.protocol = '{}', expected 'isee.farm'", w.protocol());
  require(w.major() == kMajor, "Welcome.major = {}, expected 1", w.major());
  require(!w.run_id().empty(), "Welcome.run_id is empty");
  require(w.heartbeat_ms() > 0, "Welcome.heartbeat_ms is 0");
  require(w.liveness() > 0, "Welcome.liveness is 0");
  return fmt::format("Welcome isee.farm {}.{}, run '{}', heartbeat {} ms x liveness {}", w.major(), w.minor(),
                     w.run_id(), w.heartbeat_ms(), w.liveness());
}

std::string any_minor(ServerContext& ctx) {
  for (unsigned minor : {1u, 999u, 4294967295u}) {
    auto l = ctx.link();
    const auto m = l->hello(kProtocol, kMajor, minor);
    require(m.has_welcome(), "Hello isee.farm 1.{} was answered with {}: every minor must be accepted", minor,
            describe(m));
  }
  return "minors 1, 999 and 4294967295 welcomed";
}

std::string wrong_major(ServerContext& ctx) {
  for (unsigned major : {2u, 0u}) {
    auto l = ctx.link();
    const auto sent = fmt::format("Hello isee.farm {}.0", major);
    expect_error(l->hello(kProtocol, major, 0), fpb::VERSION_MISMATCH, sent);
    expect_not_served(*l, sent);
  }
  return "majors 2 and 0 refused with VERSION_MISMATCH and handed no task";
}

std::string wrong_protocol(ServerContext& ctx) {
  auto l = ctx.link();
  expect_error(l->hello("isee.sim", kMajor, 0), fpb::VERSION_MISMATCH, "Hello isee.sim 1.0");
  expect_not_served(*l, "Hello isee.sim 1.0");
  return "protocol 'isee.sim' refused with VERSION_MISMATCH and handed no task";
}

std::string version_text(ServerContext& ctx) {
  auto l = ctx.link();
  const auto m = l->hello(kProtocol, 7, 0);
  expect_error(m, fpb::VERSION_MISMATCH, "Hello isee.farm 7.0");
  const auto& text = m.error().text();
  require(text.find('7') != std::string::npos && text.find('1') != std::string::npos,
          "VERSION_MISMATCH text '{}' does not name both versions (7 sent, 1 spoken)", text);
  l->greet();
  return fmt::format("refusal names both versions ('{}'); a corrected Hello on the same connection was welcomed", text);
}

std::string bad_capacity(ServerContext& ctx) {
  auto l = ctx.link();
  expect_error(l->hello(kProtocol, kMajor, 0, 0), fpb::BAD_REQUEST, "Hello with capacity 0");
  expect_not_served(*l, "Hello with capacity 0");
  return "capacity 0 refused with BAD_REQUEST";
}

std::string bad_fields(ServerContext& ctx) {
  {
    auto l = ctx.link();
    l->send(hello_message(kProtocol, kMajor, 0, "", 1, ctx.options().robot));
    const auto m = l->reply(ctx.options().timeout);
    require(m.has_value(), "a Hello with an empty worker_id got no reply");
    expect_error(*m, fpb::BAD_REQUEST, "Hello with an empty worker_id");
  }
  auto l = ctx.link();
  l->send(hello_message(kProtocol, kMajor, 0, l->worker_id(), 1, "farm-conformance-no-such-robot"));
  const auto m = l->reply(ctx.options().timeout);
  require(m.has_value(), "a Hello for robot 'farm-conformance-no-such-robot' got no reply");
  expect_error(*m, fpb::BAD_REQUEST, "Hello for robot 'farm-conformance-no-such-robot'");
  expect_not_served(*l, "a Hello for another robot");
  return "empty worker_id and another robot refused with BAD_REQUEST";
}

std::string no_hello(ServerContext& ctx) {
  auto l = ctx.link();
  const std::pair<const char*, fpb::WorkerMessage> sent[] = {{"a Heartbeat", heartbeat_message()},
                                                             {"a Result", result_message(1, 1, 0.0)},
                                                             {"a Goodbye", goodbye_message("never said hello")}};
  for (const auto& [what, msg] : sent) {
    l->send(msg);
    const auto m = l->reply(ctx.options().timeout);
    require(m.has_value(), "{} before any Hello got no reply, expected Error{{NO_HELLO}}", what);
    expect_error(*m, fpb::NO_HELLO, std::string(what) + " before Hello");
  }
  expect_not_served(*l, "messages before Hello");
  l->greet();
  return "Heartbeat, Result and Goodbye before Hello refused with NO_HELLO; a Hello afterwards was welcomed";
}

std::string malformed_bytes(ServerContext& ctx) {
  auto l = ctx.link();
  l->send_frames({std::string("\xff\xff\xff\xff garbage, not protobuf", 26)});
  const auto m = l->reply(ctx.options().timeout);
  require(m.has_value(), "unparsable bytes got no reply, expected Error{{MALFORMED}}");
  expect_error(*m, fpb::MALFORMED, "an unparsable frame");
  l->greet();
  return "unparsable frame refused with MALFORMED; a Hello afterwards on the same connection was welcomed";
}

std::string malformed_frames(ServerContext& ctx) {
  auto l = ctx.link();
  const auto h = hello_message(kProtocol, kMajor, 0, l->worker_id(), 1, ctx.options().robot).SerializeAsString();
  l->send_frames({h, h});
  bool answered = false;
  for (const auto& m : l->collect(kSettle)) {
    require(!m.has_welcome() && !m.has_task(), "a Hello split over two payload frames was acted on: the server sent {}",
            describe(m));
    if (m.has_error()) expect_error(m, fpb::MALFORMED, "a message of two payload frames");
    answered = answered || m.has_error();
  }
  l->greet();
  return fmt::format("a message of two payload frames was {}; a one-frame Hello afterwards was welcomed",
                     answered ? "refused with MALFORMED" : "dropped without a reply");
}

std::string unknown_field(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet();
  // Field 100 (varint 1) is no field of WorkerMessage v1.0: a later minor may add it.
  l->send_frames({std::string("\xa0\x06\x01", 3)});
  expect_no_error(*l, kSettle, "a WorkerMessage carrying only the unknown field 100");
  l->send(heartbeat_message());
  expect_no_error(*l, kSettle, "a Heartbeat following the unknown field (the worker must still be known)");
  return "a WorkerMessage with only an unknown field was ignored; the worker stayed known";
}

std::string task_after_hello(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet();
  const auto t = l->next_task(ctx.task_wait(*l));
  require(t.attempt() >= 1, "Task {} has attempt {}, expected >= 1", t.task_id(), t.attempt());
  require(t.lease_ms() > 0, "Task {} has lease_ms 0", t.task_id());
  require(t.network().neurons_size() > 0, "Task {} carries a network without neurons", t.task_id());
  require(t.spec().steps() > 0, "Task {} has spec.steps 0", t.task_id());
  require(t.spec().trial_seeds_size() >= 1 || t.spec().trials() >= 1, "Task {} has no trial (trials 0, no trial_seeds)",
          t.task_id());
  l->answer(t);
  return fmt::format("Task {} attempt {} (generation {}, lease {} ms, {} neurons, {} steps x {} trial(s)) answered",
                     t.task_id(), t.attempt(), t.generation(), t.lease_ms(), t.network().neurons_size(),
                     t.spec().steps(), std::max<int>(t.spec().trial_seeds_size(), static_cast<int>(t.spec().trials())));
}

std::string within_capacity(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet(2);
  (void)l->next_task(ctx.task_wait(*l));
  (void)l->collect(std::max(Ms(500), 2 * l->heartbeat()));
  const auto held = 1 + l->tasks().size();  // the one taken above and every one sent since
  require(held <= 2, "a worker of capacity 2 that answered nothing was sent {} tasks", held);
  return fmt::format("a worker of capacity 2 was sent {} task(s) and no more while answering none", held);
}

std::string result_accepted(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet();
  const auto t = l->next_task(ctx.task_wait(*l));
  const auto before = read_ledger(ctx);
  l->answer(t, 0.25);
  expect_no_error(*l, kSettle, fmt::format("a Result for task {}", t.task_id()));
  if (!before)
    return fmt::format("Result for task {} drew no error (give --control to check it was counted)", t.task_id());
  const auto after = *read_ledger(ctx);
  require(after.results == before->results + 1, "the ledger counts {} new results after one Result, expected 1",
          after.results - before->results);
  return fmt::format("Result for task {} accepted: ledger results {} -> {}", t.task_id(), before->results,
                     after.results);
}

std::string duplicate(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet();
  const auto t = l->next_task(ctx.task_wait(*l));
  const auto before = read_ledger(ctx);
  l->answer(t, 0.5);
  l->answer(t, 0.5);
  expect_no_error(*l, kSettle, fmt::format("two Results for task {}", t.task_id()), fpb::UNKNOWN_TASK);
  if (!before) return "a second Result for the same task drew no error (give --control to check it was not counted)";
  const auto after = *read_ledger(ctx);
  require(after.results == before->results + 1, "two Results for task {} counted {} results, expected 1", t.task_id(),
          after.results - before->results);
  const auto dropped = (after.duplicates + after.stale) - (before->duplicates + before->stale);
  require(dropped == 1, "the second Result for task {} was counted as {} duplicates/stale, expected 1", t.task_id(),
          dropped);
  return fmt::format("two Results for task {}: 1 accepted, 1 dropped and counted", t.task_id());
}

std::string unknown_task(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet();
  const std::uint64_t id = 0xFFFF'FFFF'FFFF'FF00ULL;
  const auto before = read_ledger(ctx);
  l->send(result_message(id, 1, 1e9));
  expect_no_error(*l, kSettle, fmt::format("a Result for the unknown task {}", id), fpb::UNKNOWN_TASK);
  l->send(heartbeat_message());
  expect_no_error(*l, kSettle, "a Heartbeat after the unknown Result (the worker must still be known)");
  if (!before) return "a Result for an unknown task was dropped; the worker stayed known";
  const auto after = *read_ledger(ctx);
  require(after.results == before->results, "a Result for the unknown task {} was counted as a result", id);
  require(after.duplicates + after.stale == before->duplicates + before->stale + 1,
          "a Result for the unknown task {} was not counted as dropped (duplicates + stale)", id);
  return "a Result for an unknown task was dropped and counted; the worker stayed known";
}

std::string server_heartbeat(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet();
  const auto start = Clock::now();
  const auto window = std::max(Ms(1000), 4 * l->heartbeat());
  (void)l->collect(window);
  auto last = start;
  Ms gap{0};
  for (auto t : l->heard()) {
    if (t < start) continue;
    gap = std::max(gap, std::chrono::duration_cast<Ms>(t - last));
    last = t;
  }
  gap = std::max(gap, std::chrono::duration_cast<Ms>(Clock::now() - last));
  require(gap < l->dead_after(), "the server was silent for {} ms, longer than heartbeat {} ms x liveness {}",
          gap.count(), l->heartbeat().count(), l->welcome().liveness());
  return fmt::format("longest silence of the server over {} ms: {} ms (heartbeat {} ms)", window.count(), gap.count(),
                     l->heartbeat().count());
}

std::string lease_kept(ServerContext& ctx) {
  auto l = ctx.link();
  l->greet();
  const auto t = l->next_task(ctx.task_wait(*l));
  auto wait = 2 * l->dead_after();
  if (t.lease_ms() > 0) wait = std::min(wait, Ms(t.lease_ms() / 2));
  const auto before = read_ledger(ctx);
  for (const auto& m : l->collect(wait)) {
    require(!m.has_error(), "a worker heartbeating while it holds task {} was sent {}", t.task_id(), describe(m));
    require(!(m.has_cancel() && std::count(m.cancel().task_ids().begin(), m.cancel().task_ids().end(), t.task_id())),
            "task {} was cancelled while its worker heartbeated", t.task_id());
  }
  l->answer(t);
  expect_no_error(*l, kSettle,
                  fmt::format("the Result for task {} after {} ms of heartbeats", t.task_id(), wait.count()));
  if (!before)
    return fmt::format("heartbeats for {} ms kept the worker known; its late Result drew no error", wait.count());
  const auto after = *read_ledger(ctx);
  require(after.reissued == before->reissued, "task {} was reissued while its worker heartbeated", t.task_id());
  require(after.results == before->results + 1, "the Result after {} ms of heartbeats was not counted", wait.count());
  return fmt::format("heartbeats for {} ms kept task {} leased (nothing reissued); its Result was accepted",
                     wait.count(), t.task_id());
}

std::string silent_reissued(ServerContext& ctx) {
  auto a = ctx.link();
  a->greet();
  const auto t = a->next_task(ctx.task_wait(*a));
  a->heartbeating = false;  // from now on a says nothing at all
  const auto silent_since = Clock::now();
  auto b = ctx.link();
  b->greet();
  const auto again = await_task(*b, t.task_id(), ctx.task_wait(*b) + b->dead_after(), "of a silent worker");
  const auto after = std::chrono::duration_cast<Ms>(Clock::now() - silent_since);
  require(again.attempt() > t.attempt(), "task {} was reissued with attempt {}, expected more than {}", t.task_id(),
          again.attempt(), t.attempt());
  b->answer(again);
  return fmt::format("task {} of a silent worker reissued after {} ms (liveness {} ms) with attempt {}", t.task_id(),
                     after.count(), b->dead_after().count(), again.attempt());
}

std::string goodbye_reissued(ServerContext& ctx) {
  auto a = ctx.link();
  a->greet();
  const auto t = a->next_task(ctx.task_wait(*a));
  a->goodbye("farm-conformance: leaving with a task");
  const auto left = Clock::now();
  auto b = ctx.link();
  b->greet();
  const auto again = await_task(*b, t.task_id(), ctx.task_wait(*b), "released by Goodbye");
  const auto after = std::chrono::duration_cast<Ms>(Clock::now() - left);
  require(again.attempt() > t.attempt(), "task {} was reissued with attempt {}, expected more than {}", t.task_id(),
          again.attempt(), t.attempt());
  b->answer(again);
  return fmt::format("task {} reissued {} ms after the Goodbye with attempt {}", t.task_id(), after.count(),
                     again.attempt());
}

std::string reconnect(ServerContext& ctx) {
  auto a = ctx.link();
  a->greet();
  const auto t = a->next_task(ctx.task_wait(*a));
  a->heartbeating = false;
  auto b = ctx.link(a->worker_id());
  b->greet();
  const auto again = await_task(*b, t.task_id(), b->timeout(), "of the replaced connection");
  require(again.attempt() > t.attempt(), "task {} was reissued with attempt {}, expected more than {}", t.task_id(),
          again.attempt(), t.attempt());
  b->answer(again);
  a->send(heartbeat_message());
  const auto m = a->reply(ctx.options().timeout);
  require(m.has_value(), "the replaced connection's Heartbeat got no reply, expected Error{{NO_HELLO}}");
  expect_error(*m, fpb::NO_HELLO, "a Heartbeat on the replaced connection");
  return fmt::format(
      "a Hello from the same worker_id replaced the old connection; its task {} was reissued at once "
      "(attempt {}), the old connection got NO_HELLO",
      t.task_id(), again.attempt());
}

}  // namespace

std::vector<ServerCase> server_cases() {
  const auto R = Level::Required;
  const auto S = Level::Recommended;
  return {
      {"hello", R, "Hello isee.farm 1.0 gets a Welcome with protocol, major 1, run_id, heartbeat_ms and liveness",
       hello},
      {"hello.any_minor", R, "Hellos of minors 1, 999 and 4294967295 are welcomed", any_minor},
      {"hello.wrong_major", R, "Hellos of majors 2 and 0 get Error{VERSION_MISMATCH} and no task", wrong_major},
      {"hello.wrong_protocol", R, "a Hello for 'isee.sim' gets Error{VERSION_MISMATCH} and no task", wrong_protocol},
      {"hello.version_text", S, "the VERSION_MISMATCH text names both versions; a corrected Hello is welcomed",
       version_text},
      {"hello.bad_capacity", R, "a Hello with capacity 0 gets Error{BAD_REQUEST} and no task", bad_capacity},
      {"hello.bad_fields", S, "a Hello with an empty worker_id or another robot gets Error{BAD_REQUEST}", bad_fields},
      {"hello.required_first", R, "Heartbeat, Result and Goodbye before Hello get Error{NO_HELLO}", no_hello},
      {"malformed.bytes", R, "an unparsable frame gets Error{MALFORMED}; the connection stays usable", malformed_bytes},
      {"malformed.frames", R, "a message of two payload frames is not acted on (MALFORMED or dropped)",
       malformed_frames},
      {"message.unknown_field", R, "a WorkerMessage with only an unknown field is ignored, without an error",
       unknown_field},
      {"task.after_hello", R, "a welcomed worker is sent a Task with id, attempt, lease, network and spec",
       task_after_hello},
      {"task.within_capacity", R, "a worker of capacity 2 that answers nothing holds at most 2 tasks", within_capacity},
      {"result.accepted", R, "a Result for a leased task is accepted (ledger results +1 with --control)",
       result_accepted},
      {"result.duplicate", R, "a second Result for the same task is dropped and counted, not accepted twice",
       duplicate},
      {"result.unknown_task", R, "a Result for an unknown task id is dropped; the worker stays known", unknown_task},
      {"heartbeat.server", R, "the server is never silent for heartbeat_ms x liveness", server_heartbeat},
      {"lease.heartbeat_keeps", R, "a worker that only heartbeats keeps its task and its late Result is accepted",
       lease_kept},
      {"liveness.silent_reissued", R, "the task of a worker silent for heartbeat_ms x liveness goes to another worker",
       silent_reissued},
      {"goodbye.reissued", R, "the task of a worker that says Goodbye goes to another worker", goodbye_reissued},
      {"reconnect.same_id", S, "a Hello from a known worker_id replaces its connection and reissues its tasks at once",
       reconnect},
  };
}

}  // namespace farmconf
