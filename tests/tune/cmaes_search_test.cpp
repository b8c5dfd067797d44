// The CMA-ES search of isee tune (pagmo2 underneath): it finds a known optimum, is a pure function
// of its seed, resumes bit-identically from its state, gives a generation's candidates one
// generation number, and refuses malformed specs and states.
#include <catch2/catch.hpp>

#include <cmath>
#include <nlohmann/json.hpp>
#include <regex>

#include "evosun/core/cmaes_search.hpp"

using evosun::CmaesSearch;
using evosun::SearchSpec;

namespace {

// A smooth bowl with its top at (0.3, -1.2), off-centre in the box and away from the start.
double bowl_at(const std::vector<double>& x, unsigned) {
  return -(std::pow(x[0] - 0.3, 2) + 4 * std::pow(x[1] + 1.2, 2));
}
const auto bowl = evosun::one_at_a_time(bowl_at);

SearchSpec box2(std::uint64_t seed = 1) {
  SearchSpec s;
  s.lower = {-2, -2};
  s.upper = {2, 2};
  s.start = {1.5, 1.0};
  s.seed = seed;
  return s;
}

// The state without pagmo's archive, which holds a word pagmo never initialises (it differs
// between two identical searches and never changes a result): what was evaluated, the
// population, the best, the counters.
nlohmann::json outcome(const CmaesSearch& s) {
  auto j = nlohmann::json::parse(s.state());
  j.erase("cmaes");
  return j;
}

void run(CmaesSearch& s, unsigned generations) {
  for (unsigned g = 0; g < generations; ++g) s.step();
}

}  // namespace

TEST_CASE("cmaes search: finds the top of a bowl in the box", "[tune]") {
  CmaesSearch s(box2(), bowl);
  CHECK(s.start().score == Approx(bowl_at({1.5, 1.0}, 0)));
  run(s, 40);
  CHECK(s.spec().population == 6);  // 4 + floor(3 ln 2)
  CHECK(s.evaluations() == 1 + 40 * 6);
  CHECK(s.best().x[0] == Approx(0.3).margin(0.02));
  CHECK(s.best().x[1] == Approx(-1.2).margin(0.02));
  CHECK(s.best().score > -1e-3);
}

TEST_CASE("cmaes search: an optimum on a bound is reached, and no candidate leaves the box", "[tune]") {
  SearchSpec spec;
  spec.lower = {0, 0};
  spec.upper = {1, 1};
  spec.start = {0.5, 0.5};
  bool inside = true;
  CmaesSearch s(spec, evosun::one_at_a_time([&](const std::vector<double>& x, unsigned) {
                  for (double v : x) inside = inside && v >= 0 && v <= 1;
                  return x[0] - std::abs(x[1] - 0.25);  // best at x0 = 1 (the bound), x1 = 0.25
                }));
  run(s, 30);
  CHECK(inside);
  CHECK(s.best().x[0] > 0.98);
  CHECK(s.best().x[1] == Approx(0.25).margin(0.03));
}

TEST_CASE("cmaes search: the same seed gives the same search, another seed another", "[tune]") {
  CmaesSearch a(box2(7), bowl), b(box2(7), bowl), c(box2(8), bowl);
  run(a, 5);
  run(b, 5);
  run(c, 5);
  CHECK(outcome(a) == outcome(b));
  CHECK(a.best().x == b.best().x);
  CHECK(a.best().x != c.best().x);
}

TEST_CASE("cmaes search: a search resumed from its state continues bit-identically", "[tune]") {
  CmaesSearch straight(box2(3), bowl);
  run(straight, 12);
  CmaesSearch first(box2(3), bowl);
  run(first, 5);
  CmaesSearch resumed(first.state(), bowl);
  CHECK(resumed.generations() == 5);
  CHECK(resumed.evaluations() == first.evaluations());
  run(resumed, 7);
  CHECK(outcome(resumed) == outcome(straight));
  CHECK(resumed.best().x == straight.best().x);
  CHECK(resumed.best().score == straight.best().score);
}

// pagmo 2.18's cmaes never initialises its `variation` vector, so the archive holds whatever the
// heap held there: a NaN about once in 2000 states (CI saw "input stream error" from one). Put
// one there on purpose (the archive's layout: sigma, then mean as "2 1 m0 m1", then variation).
TEST_CASE("cmaes search: a state whose archive holds a NaN in pagmo's uninitialised memory resumes", "[tune]") {
  CmaesSearch straight(box2(3), bowl);
  run(straight, 12);
  CmaesSearch first(box2(3), bowl);
  run(first, 5);
  auto state = nlohmann::json::parse(first.state());
  const std::string archive = state.at("cmaes");
  const std::regex variation(R"((pagmo::cmaes .*? 2 1 \S+ \S+ 2 1 )(\S+))");
  std::smatch m;
  REQUIRE(std::regex_search(archive, m, variation));
  state["cmaes"] = std::string(m.prefix()) + std::string(m[1]) + "nan" + std::string(m.suffix());
  CmaesSearch holding(state.dump(), bowl);
  // A search holding that NaN writes it too, in a state that reads back.
  REQUIRE_THAT(holding.state(), Catch::Contains(" nan "));
  CmaesSearch resumed(holding.state(), bowl);
  run(resumed, 7);
  CHECK(outcome(resumed) == outcome(straight));
  CHECK(resumed.best().x == straight.best().x);
}

TEST_CASE("cmaes search: a generation's candidates are scored in one batch, told their generation", "[tune]") {
  std::vector<std::pair<std::size_t, unsigned>> batches;  // (size, generation)
  CmaesSearch s(box2(), [&](const std::vector<std::vector<double>>& xs, unsigned g) {
    batches.emplace_back(xs.size(), g);
    return bowl(xs, g);
  });
  REQUIRE(batches == std::vector<std::pair<std::size_t, unsigned>>{{1, 0}});  // the start point
  const auto scored = s.step();
  CHECK(scored.size() == 6);
  for (const auto& c : scored) CHECK(c.generation == 1);
  s.step();
  CHECK(batches.size() == 3);
  CHECK(batches.back() == std::pair<std::size_t, unsigned>{6, 2});
  // Batched or one at a time, the search is the same (the dry pass draws what the real one scores).
  CmaesSearch single(box2(), evosun::one_at_a_time(bowl_at));
  single.step();
  single.step();
  CHECK(outcome(single) == outcome(s));
}

TEST_CASE("cmaes search: a malformed spec or state is refused, naming the problem", "[tune][errors]") {
  auto spec = box2();
  spec.start = {3, 0};
  CHECK_THROWS_WITH(CmaesSearch(spec, bowl), Catch::Contains("outside its bounds"));
  spec = box2();
  spec.upper = {2, -3};
  CHECK_THROWS_WITH(CmaesSearch(spec, bowl), Catch::Contains("lower bound must be below"));
  spec = box2();
  spec.population = 3;
  CHECK_THROWS_WITH(CmaesSearch(spec, bowl), Catch::Contains("at least 5"));
  spec = box2();
  spec.start.clear();
  spec.lower.clear();
  spec.upper.clear();
  CHECK_THROWS_WITH(CmaesSearch(spec, bowl), Catch::Contains("no parameter"));
  CHECK_THROWS_WITH(CmaesSearch("{not json", bowl), Catch::Contains("not a tuning state"));
  CHECK_THROWS_WITH(CmaesSearch("{\"lower\": [0]}", bowl), Catch::Contains("not a tuning state"));
  const auto not_finite = evosun::one_at_a_time([](const std::vector<double>&, unsigned) { return NAN; });
  CHECK_THROWS_WITH(CmaesSearch(box2(), not_finite), Catch::Contains("a score that is not finite"));
  CmaesSearch later(box2(), [](const std::vector<std::vector<double>>& xs, unsigned g) {
    return std::vector<double>(xs.size(), g == 0 ? 0.0 : NAN);  // the start scores, the first generation not
  });
  CHECK_THROWS_WITH(later.step(), Catch::Contains("a score that is not finite"));
}

TEST_CASE("cmaes search: ask and tell, the caller scoring, is the same search as step", "[tune]") {
  CmaesSearch stepped(box2(4), bowl);
  CmaesSearch asked(box2(4));  // unscored start: evosun scores its candidates on the farm
  CHECK(asked.best().score < -1e299);
  for (int g = 0; g < 6; ++g) {
    const auto xs = asked.ask();
    CHECK(asked.ask() == xs);  // the same until told
    // Saved between ask and tell (a checkpoint of a generation being evaluated), it still waits.
    CmaesSearch restored(asked.state(), {});
    CHECK(restored.ask() == xs);
    const auto scored = restored.tell(bowl(xs, 0));
    const auto& done = stepped.step();
    REQUIRE(done.size() == scored.size());
    for (std::size_t i = 0; i < done.size(); ++i) CHECK(done[i].x == scored[i].x);
    asked = std::move(restored);
  }
  CHECK(asked.best().x == stepped.best().x);
  CHECK_THROWS_AS(asked.tell({1.0}), std::logic_error);  // nothing asked
  asked.ask();
  CHECK_THROWS_WITH(asked.tell({1.0}), Catch::Contains("1 scores for 6 candidates"));
  CHECK_THROWS_AS(asked.step(), std::logic_error);  // no objective to step with
}
