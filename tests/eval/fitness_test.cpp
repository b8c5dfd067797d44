// Fitness terms: every kind on hand-computed sequences, channel binding and globs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "hinton/eval/fitness.hpp"

using namespace hinton;

namespace {

// Runs one term over a sequence of observable values (single observable "x").
double run_term(TermKind kind, const std::vector<double>& xs, double weight = 1.0, double deadband = 0.0) {
  const std::vector<FitnessTerm> terms{{kind, "x", weight, "", deadband}};
  const auto bound = bind_terms(terms, ChannelSet{{"x"}, {}, {}});
  TrialFitness f(bound);
  for (double x : xs) f.add_tick(std::vector<double>{x}, {}, {});
  return f.total();
}

}  // namespace

TEST_CASE("glob patterns match with '*'", "[eval][fitness]") {
  CHECK(glob_match("x", "x"));
  CHECK_FALSE(glob_match("x", "xx"));
  CHECK(glob_match("*.cmd", "rf1.cmd"));
  CHECK_FALSE(glob_match("*.cmd", "rf1.angle"));
  CHECK(glob_match("rf*.cmd", "rf3.cmd"));
  CHECK_FALSE(glob_match("rf*.cmd", "lf3.cmd"));
  CHECK(glob_match("*", ""));
  CHECK(glob_match("a*b*c", "aXXbYYc"));
  CHECK_FALSE(glob_match("a*b*c", "aXXbYY"));
}

TEST_CASE("each term kind on a hand-computed sequence", "[eval][fitness]") {
  const std::vector<double> xs{1, -2, 3};
  CHECK(run_term(TermKind::Sum, xs) == 2.0);
  CHECK(run_term(TermKind::SumOfSquares, xs) == 14.0);
  CHECK(run_term(TermKind::SignedSquareSum, xs) == 6.0);  // 1 - 4 + 9: backwards does not pay
  CHECK(run_term(TermKind::Final, xs) == 3.0);
  CHECK(run_term(TermKind::Mean, xs) == Approx(2.0 / 3.0));
  CHECK(run_term(TermKind::Sum, xs, -0.5) == -1.0);  // weights scale the value
  CHECK(run_term(TermKind::Mean, {}) == 0.0);
  CHECK(run_term(TermKind::Final, {}) == 0.0);
}

TEST_CASE("direction changes count sign flips of the first difference, with hysteresis", "[eval][fitness]") {
  CHECK(run_term(TermKind::DirectionChanges, {0, 1, 2, 1, 0, 1}) == 2.0);
  CHECK(run_term(TermKind::DirectionChanges, {0, 1, 1, 1, 2}) == 0.0);  // pauses are no reversal
  CHECK(run_term(TermKind::DirectionChanges, {0, 1, 0, 1, 0}) == 3.0);
  // Jitter inside the deadband is not movement; the slow sine-like swing still counts once.
  const std::vector<double> jittery{0, 0.004, -0.003, 0.002, 0.05, 0.1, 0.15, 0.148, 0.152, 0.1, 0.05, 0};
  CHECK(run_term(TermKind::DirectionChanges, jittery, 1.0, 0.01) == 1.0);
  CHECK(run_term(TermKind::DirectionChanges, jittery, 1.0, 0.0) > 1.0);
  // Slow movement in steps below the deadband still counts as movement once it accumulates.
  CHECK(run_term(TermKind::DirectionChanges, {0, 0.006, 0.012, 0.018, 0.012, 0.006, 0}, 1.0, 0.01) == 1.0);
  // eq. 3.2 uses a negative weight: -alpha * c.
  CHECK(run_term(TermKind::DirectionChanges, {0, 1, 0}, -0.5) == -0.5);
}

TEST_CASE("terms bind to observables first, then motors, then sensors - globs add channels", "[eval][fitness]") {
  const ChannelSet ch{{"x", "y"}, {"rf1.cmd", "lf1.cmd", "x"}, {"rf1.angle"}};
  const std::vector<FitnessTerm> terms{
      {TermKind::Sum, "x", 1, "", 0}, {TermKind::Sum, "*.cmd", 1, "cmds", 0}, {TermKind::Sum, "rf1.angle", 1, "", 0}};
  const auto b = bind_terms(terms, ch);
  REQUIRE(b.size() == 3);
  CHECK(b[0].source == ChannelSource::Observable);
  CHECK(b[0].channels == std::vector<std::size_t>{0});
  CHECK(b[1].source == ChannelSource::Motor);
  CHECK(b[1].channels == std::vector<std::size_t>{0, 1});
  CHECK(b[2].source == ChannelSource::Sensor);
  TrialFitness f(b);
  f.add_tick(std::vector<double>{2, 0}, std::vector<double>{0.25, 0.5, 9}, std::vector<double>{-1});
  const auto v = f.term_values();
  CHECK(v == std::vector<double>{2, 0.75, -1});
  CHECK(f.total() == 1.75);
  CHECK(term_label(terms[0]) == "sum(x)");
  CHECK(term_label(terms[1]) == "cmds");
}

TEST_CASE("a term whose channel matches nothing, or with a non-finite weight, is an error naming it",
          "[eval][fitness]") {
  const ChannelSet ch{{"x"}, {}, {}};
  const std::vector<FitnessTerm> missing{{TermKind::Sum, "speed", 1, "", 0}};
  CHECK_THROWS_WITH(bind_terms(missing, ch), Catch::Contains("speed") && Catch::Contains("matches no"));
  const std::vector<FitnessTerm> nan_weight{{TermKind::Sum, "x", std::numeric_limits<double>::quiet_NaN(), "", 0}};
  CHECK_THROWS_WITH(bind_terms(nan_weight, ch), Catch::Contains("weight"));
  CHECK(term_kind_from_name("signed_square_sum") == TermKind::SignedSquareSum);
  CHECK_FALSE(term_kind_from_name("square").has_value());
  for (auto k : {TermKind::Sum, TermKind::SumOfSquares, TermKind::SignedSquareSum, TermKind::Final, TermKind::Mean,
                 TermKind::DirectionChanges})
    CHECK(term_kind_from_name(term_kind_name(k)) == k);
}

TEST_CASE("neurons are the last channels a term binds to, by dense position, unnamed ones never", "[eval][fitness]") {
  const ChannelSet ch{{"x"}, {"rf1.cmd"}, {"rf1.angle"}, {"", "@cpg_rf", "", "@cpg_lh"}};
  const std::vector<FitnessTerm> terms{{TermKind::Sum, "@cpg_*", 1, "", 0}, {TermKind::Sum, "x", 1, "", 0}};
  const auto b = bind_terms(terms, ch);
  CHECK(b[0].source == ChannelSource::Neuron);
  CHECK(b[0].channels == std::vector<std::size_t>{1, 3});
  CHECK(b[1].source == ChannelSource::Observable);
  TrialFitness f(b);
  f.add_tick(std::vector<double>{2}, std::vector<double>{0}, std::vector<double>{0},
             std::vector<double>{9, 0.5, 9, 0.25});
  CHECK(f.term_values() == std::vector<double>{0.75, 2});
  // An unnamed neuron is no channel, not even for '*'.
  CHECK_THROWS_WITH(bind_terms(std::vector<FitnessTerm>{{TermKind::Sum, "*", 1, "", 0}}, ChannelSet{{}, {}, {}, {""}}),
                    Catch::Contains("no neuron of the controller"));
}

TEST_CASE("course_speed: the time to cover the distance from the first counted tick, interpolated", "[eval][fitness]") {
  const ChannelSet ch{{"x"}, {}, {}, {}, 0.5};
  const std::vector<FitnessTerm> terms{{TermKind::CourseSpeed, "x", 1, "", 0, 1.0}};
  const auto b = bind_terms(terms, ch);
  // x from the flying start: 3, 3.25, 3.5, 3.75, 4.5, ... : 1 m of progress is passed between the
  // 4th (0.75) and 5th (1.5) tick, a third of the way: at (3 + 1/3) * 0.5 s.
  TrialFitness f(b);
  for (double x : {3.0, 3.25, 3.5, 3.75, 4.5, 9.0, -5.0}) f.add_tick(std::vector<double>{x}, {}, {});
  CHECK(f.term_values()[0] == Approx(100.0 / ((3.0 + 1.0 / 3.0) * 0.5)).epsilon(1e-12));
  // Not covered: the progress over the time walked (3 ticks after the start: 1.5 s).
  TrialFitness g(b);
  for (double x : {1.0, 1.2, 1.1, 1.6}) g.add_tick(std::vector<double>{x}, {}, {});
  CHECK(g.term_values()[0] == Approx(100.0 * 0.6 / 1.5).epsilon(1e-12));
  TrialFitness none(b);
  CHECK(none.term_values()[0] == 0.0);
  // One channel, a distance, a clock: else an error naming the term.
  const std::vector<FitnessTerm> glob{{TermKind::CourseSpeed, "*", 1, "", 0, 1.0}};
  CHECK_THROWS_WITH(bind_terms(glob, ChannelSet{{"x", "y"}, {}, {}, {}, 0.5}), Catch::Contains("one channel"));
  const std::vector<FitnessTerm> no_distance{{TermKind::CourseSpeed, "x", 1, "", 0, 0.0}};
  CHECK_THROWS_WITH(bind_terms(no_distance, ch), Catch::Contains("distance > 0"));
  CHECK_THROWS_WITH(bind_terms(terms, ChannelSet{{"x"}, {}, {}, {}, 0.0}), Catch::Contains("control period"));
  CHECK(term_kind_from_name("course_speed") == TermKind::CourseSpeed);
}

namespace {

// Direction changes of two channels, each a square-ish wave of `hz` sampled at 125 Hz for `s`
// seconds (the second channel at twice the frequency), with `free_hz` of it free.
double two_rhythms(double hz, double free_hz, double s = 6.0) {
  const double tick_s = 1.0 / 125.0;
  FitnessTerm term{TermKind::DirectionChanges, "*.cmd", -1, "", 0.05};
  term.free_hz = free_hz;
  const auto b = bind_terms(std::vector<FitnessTerm>{term}, ChannelSet{{"x"}, {"a.cmd", "b.cmd"}, {}, {}, tick_s});
  TrialFitness f(b);
  const auto ticks = static_cast<int>(s / tick_s + 0.5);
  for (int k = 0; k < ticks; ++k) {
    const double t = k * tick_s;
    f.add_tick(std::vector<double>{0}, std::vector<double>{std::sin(2 * M_PI * hz * t), std::sin(4 * M_PI * hz * t)},
               {});
  }
  return -f.total();
}

}  // namespace

TEST_CASE("direction_changes with free_hz charges only the changes of a rhythm faster than free_hz",
          "[eval][fitness]") {
  // 6 s of a 2 Hz and a 4 Hz sine: one change per extremum, 2 * 2 * 6 + 2 * 4 * 6 = 72 in all.
  CHECK(two_rhythms(2.0, 0.0) == 72.0);
  // 4 Hz free: 48 changes per channel in 6 s; both rhythms are within it.
  CHECK(two_rhythms(2.0, 4.0) == 0.0);
  // 7 Hz and 14 Hz (84 + 168 changes), 3 Hz free (36 per channel): only the excess counts, per channel.
  const double all = two_rhythms(7.0, 0.0);
  CHECK(all == Approx(84 + 168).margin(2));
  CHECK(two_rhythms(7.0, 3.0) == all - 2 * 36.0);
  // The allowance grows with the time counted: a trial that ends early (a fall) gets less. 5 and
  // 10 Hz over 3 s with 4 Hz free: (30 - 24) + (60 - 24).
  CHECK(two_rhythms(5.0, 4.0, 3.0) == Approx(6 + 36).margin(2));
  // Negative or non-finite: an error naming the term; it needs the clock.
  FitnessTerm bad{TermKind::DirectionChanges, "x", -1, "", 0};
  bad.free_hz = -1;
  CHECK_THROWS_WITH(bind_terms(std::vector<FitnessTerm>{bad}, ChannelSet{{"x"}, {}, {}, {}, 0.008}),
                    Catch::Contains("free_hz"));
  bad.free_hz = 2;
  CHECK_THROWS_WITH(bind_terms(std::vector<FitnessTerm>{bad}, ChannelSet{{"x"}, {}, {}, {}, 0.0}),
                    Catch::Contains("free_hz needs the control period"));
}
