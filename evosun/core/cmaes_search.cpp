#include "evosun/core/cmaes_search.hpp"

#include <algorithm>
#include <boost/archive/text_iarchive.hpp>
#include <boost/archive/text_oarchive.hpp>
#include <boost/math/special_functions/nonfinite_num_facets.hpp>
#include <cmath>
#include <locale>
#include <nlohmann/json.hpp>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/s11n.hpp>
#include <sstream>
#include <stdexcept>

#include "common/rng.hpp"

namespace evosun {
namespace {

// What the pagmo problem and the search share: pagmo copies its problem, so the problem holds a
// pointer to this.
struct Shared {
  SearchSpec spec;
  Objective objective;
  std::uint64_t evaluations = 0;
  // A step's two passes: the dry one records what pagmo asks for, the real one answers it.
  bool recording = false;
  std::vector<pagmo::vector_double> asked;
  std::vector<double> scores;

  std::vector<double> to_box(const std::vector<double>& u) const {
    std::vector<double> x(u.size());
    for (std::size_t i = 0; i < u.size(); ++i)
      x[i] = spec.lower[i] + std::clamp(u[i], 0.0, 1.0) * (spec.upper[i] - spec.lower[i]);
    return x;
  }
  std::vector<double> to_unit(const std::vector<double>& x) const {
    std::vector<double> u(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) u[i] = (x[i] - spec.lower[i]) / (spec.upper[i] - spec.lower[i]);
    return u;
  }
  double answer(const pagmo::vector_double& u) {
    if (recording) {
      asked.push_back(u);
      return 0.0;
    }
    for (std::size_t i = 0; i < asked.size(); ++i)
      if (asked[i] == u) return -scores[i];
    throw std::logic_error("pagmo's cmaes asked for a candidate its dry pass did not draw");
  }
};

// pagmo's view: minimise -score over the unit cube.
struct UnitCubeProblem {
  Shared* shared = nullptr;
  std::size_t dim = 0;
  pagmo::vector_double fitness(const pagmo::vector_double& u) const { return {shared->answer(u)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(dim, 0.0), pagmo::vector_double(dim, 1.0)};
  }
};

// pagmo's cmaes leaves a vector of its memory (`variation`) uninitialised: whatever the heap held
// there is archived, sometimes a NaN, which a plain text archive writes but cannot read back. The
// value never changes a result; these facets let the archive read and write it as "nan" or "inf".
std::locale archive_locale() {
  const std::locale classic_nonfinite(std::locale::classic(), new boost::math::nonfinite_num_put<char>);
  return std::locale(classic_nonfinite, new boost::math::nonfinite_num_get<char>);
}

// Scores for `n` candidates: one each, finite.
void check_scores(const std::vector<double>& scores, std::size_t n) {
  if (scores.size() != n)
    throw std::invalid_argument(std::to_string(scores.size()) + " scores for " + std::to_string(n) + " candidates");
  for (double v : scores)
    if (!std::isfinite(v)) throw std::invalid_argument("a score that is not finite");
}

void check(const SearchSpec& s) {
  const auto n = s.start.size();
  if (n == 0) throw std::invalid_argument("nothing to tune: no parameter");
  if (s.lower.size() != n || s.upper.size() != n)
    throw std::invalid_argument("one lower and upper bound per parameter");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.lower[i] < s.upper[i]) || !std::isfinite(s.lower[i]) || !std::isfinite(s.upper[i]))
      throw std::invalid_argument("parameter " + std::to_string(i + 1) + ": its lower bound must be below its upper");
    if (!(s.start[i] >= s.lower[i] && s.start[i] <= s.upper[i]))
      throw std::invalid_argument("parameter " + std::to_string(i + 1) + ": the start value is outside its bounds");
  }
  if (!(s.sigma0 > 0 && s.sigma0 <= 1)) throw std::invalid_argument("sigma0 must be in (0, 1]");
  if (s.population != 0 && s.population < 5)
    throw std::invalid_argument("CMA-ES needs at least 5 candidates per generation");
}

// CMA-ES's 4 + floor(3 ln n), at least the 5 that pagmo's cmaes needs.
constexpr double kNoScore = -1e300;  // best() before anything was scored

unsigned default_population(std::size_t n) {
  return std::max(5u, 4 + static_cast<unsigned>(std::floor(3 * std::log(static_cast<double>(n)))));
}

nlohmann::json candidate_json(const Candidate& c) {
  return {{"x", c.x}, {"score", c.score}, {"generation", c.generation}};
}
Candidate candidate_of(const nlohmann::json& j) {
  return {j.at("x").get<std::vector<double>>(), j.at("score").get<double>(), j.at("generation").get<unsigned>()};
}

}  // namespace

Objective one_at_a_time(std::function<double(const std::vector<double>& x, unsigned generation)> score) {
  return [score = std::move(score)](const std::vector<std::vector<double>>& xs, unsigned generation) {
    std::vector<double> out;
    for (const auto& x : xs) out.push_back(score(x, generation));
    return out;
  };
}

struct CmaesSearch::Impl {
  std::unique_ptr<Shared> shared = std::make_unique<Shared>();
  pagmo::algorithm algorithm;
  pagmo::population population;
  Candidate start, best;
  unsigned generations = 0;

  pagmo::problem problem() const { return pagmo::problem{UnitCubeProblem{shared.get(), shared->spec.start.size()}}; }
  // `us` in the unit cube, as pagmo holds them (kept exactly, for a bit-identical resume).
  void fill_population(const std::vector<std::vector<double>>& us, const std::vector<double>& scores) {
    if (us.size() != scores.size()) throw std::invalid_argument("one score per member of the population");
    population = pagmo::population(problem(), 0u, static_cast<unsigned>(shared->spec.seed));
    for (std::size_t i = 0; i < us.size(); ++i) population.push_back(us[i], {-scores[i]});
  }
};

CmaesSearch::CmaesSearch(const SearchSpec& spec) : impl_(std::make_unique<Impl>()) {
  check(spec);
  auto& sh = *impl_->shared;
  sh.spec = spec;
  if (sh.spec.population == 0) sh.spec.population = default_population(spec.start.size());
  // ftol and xtol below 0: never stop on flatness (the first population is the start point, alike
  // in every copy); the budget is the caller's. force_bounds keeps candidates in the box.
  const auto seed = static_cast<unsigned>(isee::derive_seed(spec.seed, {0x74756e65}));  // "tune"
  impl_->algorithm = pagmo::algorithm{pagmo::cmaes(1, -1, -1, -1, -1, spec.sigma0, -1.0, -1.0, true, true, seed)};
  impl_->start = {spec.start, 0.0, 0};
  impl_->best = {spec.start, kNoScore, 0};
  // CMA-ES takes its first mean from the population's best: every member is the start point.
  impl_->fill_population(std::vector<std::vector<double>>(sh.spec.population, sh.to_unit(spec.start)),
                         std::vector<double>(sh.spec.population, 0.0));
}

CmaesSearch::CmaesSearch(const SearchSpec& spec, Objective objective) : CmaesSearch(spec) {
  auto& sh = *impl_->shared;
  sh.objective = std::move(objective);
  const auto scores = sh.objective({spec.start}, 0);
  check_scores(scores, 1);
  impl_->start = impl_->best = {spec.start, scores[0], 0};
  sh.evaluations = 1;
}

CmaesSearch::CmaesSearch(const std::string& state, Objective objective) : impl_(std::make_unique<Impl>()) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(state);
    auto& sh = *impl_->shared;
    sh.spec.lower = j.at("lower").get<std::vector<double>>();
    sh.spec.upper = j.at("upper").get<std::vector<double>>();
    sh.spec.start = j.at("start_x").get<std::vector<double>>();
    sh.spec.population = j.at("population").get<unsigned>();
    sh.spec.sigma0 = j.at("sigma0").get<double>();
    sh.spec.seed = j.at("seed").get<std::uint64_t>();
    check(sh.spec);
    sh.objective = std::move(objective);
    sh.evaluations = j.at("evaluations").get<std::uint64_t>();
    impl_->generations = j.at("generations").get<unsigned>();
    impl_->start = candidate_of(j.at("start"));
    impl_->best = candidate_of(j.at("best"));
    std::istringstream in(j.at("cmaes").get<std::string>());
    in.imbue(archive_locale());
    boost::archive::text_iarchive archive(in, boost::archive::no_codecvt);
    archive >> impl_->algorithm;
    impl_->fill_population(j.at("population_unit_x").get<std::vector<std::vector<double>>>(),
                           j.at("population_score").get<std::vector<double>>());
    // Absent in a state saved by a search without ask() and tell(): nothing is waiting.
    sh.asked = j.value("asked", std::vector<std::vector<double>>{});
    for (const auto& u : sh.asked)
      if (u.size() != sh.spec.start.size()) throw std::invalid_argument("a drawn candidate of the wrong size");
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("not a tuning state: ") + e.what());
  }
}

CmaesSearch::~CmaesSearch() = default;
CmaesSearch::CmaesSearch(CmaesSearch&&) noexcept = default;
CmaesSearch& CmaesSearch::operator=(CmaesSearch&&) noexcept = default;

std::vector<std::vector<double>> CmaesSearch::ask() {
  auto& sh = *impl_->shared;
  if (sh.asked.empty()) {
    // The dry pass: a copy of the algorithm (its random engine and adapted state included) draws
    // the generation's candidates, as the real one will in tell().
    sh.recording = true;
    try {
      pagmo::algorithm dry = impl_->algorithm;
      dry.evolve(impl_->population);
    } catch (...) {
      sh.recording = false;
      sh.asked.clear();
      throw;
    }
    sh.recording = false;
  }
  std::vector<std::vector<double>> xs;
  for (const auto& u : sh.asked) xs.push_back(sh.to_box(u));
  return xs;
}

std::vector<Candidate> CmaesSearch::tell(const std::vector<double>& scores) {
  auto& sh = *impl_->shared;
  if (sh.asked.empty()) throw std::logic_error("tell() without ask(): no candidates are waiting for scores");
  check_scores(scores, sh.asked.size());
  const unsigned generation = impl_->generations + 1;
  std::vector<Candidate> scored;
  for (std::size_t i = 0; i < scores.size(); ++i) scored.push_back({sh.to_box(sh.asked[i]), scores[i], generation});
  sh.scores = scores;
  impl_->population = impl_->algorithm.evolve(impl_->population);
  sh.asked.clear();
  impl_->generations = generation;
  sh.evaluations += scored.size();
  for (const auto& c : scored)
    if (c.score > impl_->best.score) impl_->best = c;
  return scored;
}

std::vector<Candidate> CmaesSearch::step() {
  auto& sh = *impl_->shared;
  if (!sh.objective) throw std::logic_error("step() needs a search made with an objective");
  return tell(sh.objective(ask(), impl_->generations + 1));
}

unsigned CmaesSearch::generations() const { return impl_->generations; }
std::uint64_t CmaesSearch::evaluations() const { return impl_->shared->evaluations; }
const Candidate& CmaesSearch::start() const { return impl_->start; }
const Candidate& CmaesSearch::best() const { return impl_->best; }
const SearchSpec& CmaesSearch::spec() const { return impl_->shared->spec; }

std::string CmaesSearch::state() const {
  const auto& sh = *impl_->shared;
  std::ostringstream out;
  out.imbue(archive_locale());
  {
    boost::archive::text_oarchive archive(out, boost::archive::no_codecvt);
    archive << impl_->algorithm;
  }
  std::vector<std::vector<double>> xs;
  std::vector<double> scores;
  for (std::size_t i = 0; i < impl_->population.size(); ++i) {
    xs.push_back(impl_->population.get_x()[i]);
    scores.push_back(-impl_->population.get_f()[i][0]);
  }
  const nlohmann::json j = {{"lower", sh.spec.lower},
                            {"upper", sh.spec.upper},
                            {"start_x", sh.spec.start},
                            {"population", sh.spec.population},
                            {"sigma0", sh.spec.sigma0},
                            {"seed", sh.spec.seed},
                            {"evaluations", sh.evaluations},
                            {"generations", impl_->generations},
                            {"start", candidate_json(impl_->start)},
                            {"best", candidate_json(impl_->best)},
                            {"population_unit_x", xs},
                            {"asked", sh.asked},
                            {"population_score", scores},
                            {"cmaes", out.str()}};
  return j.dump();
}

}  // namespace evosun
