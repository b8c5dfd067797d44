// isee.sim semantics, driven through SimService without sockets: every exchange and error case.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "tests/wire/sim_fixture.hpp"
#include "yars/wire/sim_service.hpp"

using namespace simtest;
using yars::wire::SimService;

namespace {

struct Conn {
  SimService& service;
  std::string key;
  pb::Reply call(const pb::Request& r) { return service.handle_parsed({key}, {r}).at(0); }
};

Conn greeted(SimService& s, const std::string& key = "a") {
  Conn c{s, key};
  REQUIRE(c.call(hello_request()).has_welcome());
  return c;
}

std::vector<double> zeros(const SimService& s) { return std::vector<double>(s.robot().motors.size(), 0.0); }

}  // namespace

TEST_CASE("hello is answered with the robot description and versions", "[wire][sim]") {
  SimService s(aibo(), 1);
  Conn c{s, "a"};
  auto reply = c.call(hello_request());
  REQUIRE(reply.has_welcome());
  const auto& w = reply.welcome();
  CHECK(w.protocol() == "isee.sim");
  CHECK(w.major() == 1);
  CHECK(w.robot().robot() == "aibo");
  CHECK(w.robot().control_period_s() == Approx(0.008));
  const auto d = yars::describe(*aibo());
  REQUIRE(w.robot().motors_size() == static_cast<int>(d.motors.size()));
  REQUIRE(w.robot().sensors_size() == static_cast<int>(d.sensors.size()));
  REQUIRE(w.robot().observables_size() == static_cast<int>(d.observables.size()));
  for (std::size_t i = 0; i < d.sensors.size(); ++i)
    CHECK(w.robot().sensors(static_cast<int>(i)).name() == d.sensors[i].name);
  for (std::size_t i = 0; i < d.motors.size(); ++i)
    CHECK(w.robot().motors(static_cast<int>(i)).name() == d.motors[i].name);
  CHECK(w.max_episodes() > 0);
  CHECK(w.max_commands() > 0);
}

TEST_CASE("another major version or protocol is refused, naming both - a corrected hello works", "[wire][sim]") {
  SimService s(aibo(), 1);
  Conn c{s, "a"};
  auto bad = c.call(hello_request(2));
  REQUIRE(bad.has_error());
  CHECK(bad.error().code() == pb::VERSION_MISMATCH);
  CHECK_THAT(bad.error().text(), Catch::Contains("2") && Catch::Contains("1." + std::to_string(yars::wire::kSimMinor)));
  auto other = c.call(hello_request(1, "isee.farm"));
  REQUIRE(other.has_error());
  CHECK(other.error().code() == pb::VERSION_MISMATCH);
  CHECK_THAT(other.error().text(), Catch::Contains("isee.farm"));
  CHECK(c.call(hello_request()).has_welcome());
}

TEST_CASE("commands before hello are refused with NO_HELLO", "[wire][sim]") {
  SimService s(aibo(), 1);
  Conn c{s, "a"};
  pb::Request r;
  add_reset(r, 1, 1);
  auto reply = c.call(r);
  REQUIRE(reply.has_error());
  CHECK(reply.error().code() == pb::NO_HELLO);
  // Hello state is per connection.
  greeted(s, "b");
  CHECK(c.call(r).error().code() == pb::NO_HELLO);
}

TEST_CASE("a hello carrying commands and empty commands are malformed", "[wire][sim]") {
  SimService s(aibo(), 1);
  Conn c{s, "a"};
  auto r = hello_request();
  add_reset(r, 1, 1);
  CHECK(c.call(r).error().code() == pb::MALFORMED);
  greeted(s, "a");
  pb::Request empty;
  empty.add_commands();
  auto reply = c.call(empty);
  REQUIRE(reply.results_size() == 1);
  CHECK(reply.results(0).error().code() == pb::MALFORMED);
}

TEST_CASE("unparsable bytes get a MALFORMED reply and other clients are still served", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto replies = s.handle({{"x", std::string("\xff\xff\xff\xff", 4)}, {"y", hello_request().SerializeAsString()}});
  REQUIRE(replies.size() == 2);
  pb::Reply bad, good;
  REQUIRE(bad.ParseFromString(replies[0]));
  REQUIRE(good.ParseFromString(replies[1]));
  CHECK(bad.error().code() == pb::MALFORMED);
  CHECK(good.has_welcome());
}

TEST_CASE("reset answers step 0, steps count up, observations match the in-process episode bit for bit",
          "[wire][sim]") {
  SimService s(aibo(), 1);
  auto c = greeted(s);
  pb::Request r;
  add_reset(r, 42, 7);
  auto reply = c.call(r);
  REQUIRE(reply.results(0).has_observation());
  const auto& first = reply.results(0).observation();
  CHECK(first.episode_id() == 42);
  CHECK(first.step() == 0);
  CHECK_FALSE(first.done());
  CHECK(first.status() == pb::RUNNING);

  yars::EpisodeSpec spec;
  spec.seed = 7;
  yars::Episode local(aibo(), spec);
  const auto n_motors = s.robot().motors.size();
  for (std::uint64_t k = 0; k < 50; ++k) {
    pb::Request step;
    const auto m = pattern(n_motors, k);
    add_step(step, 42, k, m);
    auto rep = c.call(step);
    REQUIRE(rep.results(0).has_observation());
    const auto& o = rep.results(0).observation();
    const auto& expect = local.step(m);
    REQUIRE(o.step() == k + 1);
    CHECK(o.t() == expect.t);
    REQUIRE(o.sensors_size() == static_cast<int>(expect.sensors.size()));
    for (int i = 0; i < o.sensors_size(); ++i) REQUIRE(o.sensors(i) == expect.sensors[static_cast<std::size_t>(i)]);
    for (int i = 0; i < o.observables_size(); ++i)
      REQUIRE(o.observables(i) == expect.observables[static_cast<std::size_t>(i)]);
  }
}

TEST_CASE("a batched step of many episodes equals the episodes run one by one, on 1 or 2 threads", "[wire][sim]") {
  const int n = 16;
  auto run = [&](unsigned threads, bool batched) {
    SimService s(aibo(), threads);
    auto c = greeted(s);
    const auto n_motors = s.robot().motors.size();
    std::vector<double> final_x;
    pb::Request resets;
    for (int e = 0; e < n; ++e) add_reset(resets, static_cast<std::uint64_t>(e), static_cast<std::uint64_t>(100 + e));
    c.call(resets);
    std::vector<std::vector<double>> last(n);
    for (std::uint64_t k = 0; k < 30; ++k) {
      if (batched) {
        pb::Request r;
        for (int e = 0; e < n; ++e) add_step(r, static_cast<std::uint64_t>(e), k, pattern(n_motors, k, e));
        auto rep = c.call(r);
        for (int e = 0; e < n; ++e) {
          const auto& o = rep.results(e).observation();
          last[static_cast<std::size_t>(e)].assign(o.observables().begin(), o.observables().end());
        }
      } else {
        for (int e = 0; e < n; ++e) {
          pb::Request r;
          add_step(r, static_cast<std::uint64_t>(e), k, pattern(n_motors, k, e));
          const auto rep = c.call(r);
          const auto& o = rep.results(0).observation();
          last[static_cast<std::size_t>(e)].assign(o.observables().begin(), o.observables().end());
        }
      }
    }
    return last;
  };
  const auto reference = run(1, false);
  CHECK(run(1, true) == reference);
  CHECK(run(2, true) == reference);
  // Different seeds really give different episodes (the comparison above is not vacuous).
  CHECK(reference[0] != reference[1]);
}

TEST_CASE("step errors: unknown episode, motor count, non-finite, mismatch, and the episode survives", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto c = greeted(s);
  const auto z = zeros(s);
  pb::Request reset;
  add_reset(reset, 1, 1);
  c.call(reset);

  auto one = [&](pb::Request r) { return c.call(r).results(0); };
  pb::Request unknown;
  add_step(unknown, 99, 0, z);
  auto u = one(unknown);
  CHECK(u.error().code() == pb::UNKNOWN_EPISODE);
  CHECK(u.error().episode_id() == 99);

  pb::Request short_step;
  add_step(short_step, 1, 0, std::vector<double>(z.size() - 1, 0.0));
  auto sc = one(short_step);
  CHECK(sc.error().code() == pb::BAD_MOTOR_COUNT);
  CHECK_THAT(sc.error().text(), Catch::Contains(std::to_string(z.size())));

  auto nan_motors = z;
  nan_motors[3] = std::numeric_limits<double>::quiet_NaN();
  pb::Request nan_step;
  add_step(nan_step, 1, 0, nan_motors);
  auto nf = one(nan_step);
  CHECK(nf.error().code() == pb::NON_FINITE);
  CHECK_THAT(nf.error().text(), Catch::Contains(s.robot().motors[3].name));

  pb::Request ahead;
  add_step(ahead, 1, 5, z);
  CHECK(one(ahead).error().code() == pb::STEP_MISMATCH);

  // After all that, the episode is still at step 0 and steps normally.
  pb::Request ok;
  add_step(ok, 1, 0, z);
  auto o = one(ok);
  REQUIRE(o.has_observation());
  CHECK(o.observation().step() == 1);
}

TEST_CASE("a retransmitted step is answered again without stepping", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto c = greeted(s);
  const auto n_motors = s.robot().motors.size();
  pb::Request reset;
  add_reset(reset, 1, 3);
  c.call(reset);
  pb::Request step0;
  add_step(step0, 1, 0, pattern(n_motors, 0));
  const auto first = c.call(step0).results(0).observation();
  const auto again = c.call(step0).results(0).observation();
  CHECK(again.SerializeAsString() == first.SerializeAsString());
  CHECK(s.stats().steps == 1);
}

TEST_CASE("an episode ends at max_steps with STEP_LIMIT - further steps are EPISODE_DONE", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto c = greeted(s);
  const auto z = zeros(s);
  pb::Request reset;
  add_reset(reset, 5, 1, 3);
  c.call(reset);
  for (std::uint64_t k = 0; k < 3; ++k) {
    pb::Request r;
    add_step(r, 5, k, z);
    const auto o = c.call(r).results(0).observation();
    CHECK(o.done() == (k == 2));
    CHECK(o.status() == (k == 2 ? pb::STEP_LIMIT : pb::RUNNING));
  }
  pb::Request more;
  add_step(more, 5, 3, z);
  CHECK(c.call(more).results(0).error().code() == pb::EPISODE_DONE);
}

TEST_CASE("close releases an episode - closing or stepping it again is UNKNOWN_EPISODE", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto c = greeted(s);
  pb::Request reset;
  add_reset(reset, 8, 1);
  c.call(reset);
  CHECK(s.episode_count() == 1);
  pb::Request close;
  close.add_commands()->mutable_close()->set_episode_id(8);
  const auto closed = c.call(close).results(0);
  REQUIRE(closed.has_observation());
  CHECK(closed.observation().status() == pb::CLOSED);
  CHECK(s.episode_count() == 0);
  CHECK(c.call(close).results(0).error().code() == pb::UNKNOWN_EPISODE);
}

TEST_CASE("episodes belong to their connection", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto a = greeted(s, "a");
  auto b = greeted(s, "b");
  pb::Request reset;
  add_reset(reset, 1, 1);
  a.call(reset);
  pb::Request step;
  add_step(step, 1, 0, zeros(s));
  CHECK(b.call(step).results(0).error().code() == pb::UNKNOWN_EPISODE);
  CHECK(a.call(step).results(0).has_observation());
}

TEST_CASE("limits: episodes per connection and commands per request", "[wire][sim]") {
  yars::wire::ServiceLimits limits;
  limits.max_episodes = 2;
  limits.max_commands = 3;
  SimService s(aibo(), 1, limits);
  auto c = greeted(s);
  pb::Request resets;
  for (int e = 0; e < 3; ++e) add_reset(resets, static_cast<std::uint64_t>(e), 1);
  auto rep = c.call(resets);
  CHECK(rep.results(0).has_observation());
  CHECK(rep.results(1).has_observation());
  CHECK(rep.results(2).error().code() == pb::TOO_MANY_EPISODES);
  pb::Request many;
  for (int e = 0; e < 4; ++e) add_step(many, 0, 0, zeros(s));
  CHECK(c.call(many).error().code() == pb::TOO_MANY_COMMANDS);
}

TEST_CASE("reset parameters out of range are refused naming the field", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto c = greeted(s);
  auto check = [&](auto mutate, pb::ErrorCode code, const char* field) {
    pb::Request r;
    add_reset(r, 1, 1);
    mutate(*r.mutable_commands(0)->mutable_reset());
    const auto res = c.call(r).results(0);
    REQUIRE(res.has_error());
    CHECK(res.error().code() == code);
    CHECK_THAT(res.error().text(), Catch::Contains(field));
  };
  check([](pb::Reset& r) { r.mutable_randomization()->set_body_mass(-0.1); }, pb::BAD_PARAMETER, "body_mass");
  check([](pb::Reset& r) { r.mutable_randomization()->set_motor_strength(5); }, pb::BAD_PARAMETER, "motor_strength");
  check([](pb::Reset& r) { r.set_sensor_noise(std::nan("")); }, pb::NON_FINITE, "sensor_noise");
  check([](pb::Reset& r) { r.set_substeps(0); }, pb::BAD_PARAMETER, "substeps");
  check([](pb::Reset& r) { r.set_fall_min_height_m(-0.1); }, pb::BAD_PARAMETER, "fall_min_height_m");
  check([](pb::Reset& r) { r.set_fall_max_tilt_rad(0); }, pb::BAD_PARAMETER, "fall_max_tilt_rad");
  check([](pb::Reset& r) { r.mutable_environment()->set_barrier_height_m(-1); }, pb::BAD_PARAMETER, "barrier_height_m");
  check([](pb::Reset& r) { r.mutable_environment()->set_terrain(static_cast<pb::Environment::Terrain>(9)); },
        pb::BAD_PARAMETER, "terrain");
  CHECK(s.episode_count() == 0);
}

TEST_CASE("reset with barriers, randomisation and options builds a running episode", "[wire][sim]") {
  SimService s(aibo(), 1);
  auto c = greeted(s);
  pb::Request r;
  add_reset(r, 1, 11);
  auto* reset = r.mutable_commands(0)->mutable_reset();
  reset->mutable_environment()->set_terrain(pb::Environment::BARRIERS);
  reset->mutable_environment()->set_barrier_count(3);
  reset->mutable_randomization()->set_body_mass(0.1);
  reset->mutable_randomization()->set_motor_strength(0.2);
  reset->set_sensor_noise(0.0);
  reset->set_contact_sensors(false);
  reset->set_substeps(4);
  const auto res = c.call(r).results(0);
  REQUIRE(res.has_observation());
  CHECK(res.observation().status() == pb::RUNNING);
}

TEST_CASE("idle connections are reaped", "[wire][sim]") {
  yars::wire::ServiceLimits limits;
  limits.idle_timeout = std::chrono::seconds(5);
  SimService s(aibo(), 1, limits);
  auto c = greeted(s);
  pb::Request reset;
  add_reset(reset, 1, 1);
  c.call(reset);
  CHECK(s.reap_idle(std::chrono::steady_clock::now()) == 0);
  CHECK(s.reap_idle(std::chrono::steady_clock::now() + std::chrono::seconds(6)) == 1);
  CHECK(s.session_count() == 0);
}
