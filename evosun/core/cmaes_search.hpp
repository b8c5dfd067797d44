#pragma once
// CMA-ES over a box of parameters, one generation at a time, through pagmo2's cmaes (a
// well-kept library, not a hand-written optimiser). The search state - pagmo's adapted mean, step
// size and covariance, its random engine, and what was evaluated - is text, so a search resumes
// bit-identically. No I/O and no simulation: the objective is the caller's.
//
// pagmo 2.18's cmaes calls its problem one candidate at a time. CMA-ES draws a generation's
// candidates before it scores any, so a step first evolves a copy of pagmo's algorithm that only
// records what it is asked to score, then scores all of them at once (the caller's batch: every
// candidate's runs in one simulator batch, or on a farm's workers), then evolves the real
// algorithm from the same state, answering from the scores. The search works in the unit cube,
// each coordinate mapped linearly onto its bounds, so one step size fits parameters of any scale.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace evosun {

struct SearchSpec {
  std::vector<double> lower, upper;  // the box, lower < upper
  std::vector<double> start;         // the search's first mean, inside the box
  unsigned population = 0;           // candidates per generation, >= 5; 0 = max(5, 4 + floor(3 ln n))
  double sigma0 = 0.25;              // the first step size, as a fraction of each bound's width
  std::uint64_t seed = 1;
};

// The scores of a generation's candidates (higher is better), one per x, in order. Every
// candidate of one generation gets the same `generation` (0 = the start point), so an objective
// can give them common random numbers.
using Objective = std::function<std::vector<double>(const std::vector<std::vector<double>>& xs, unsigned generation)>;
// An objective of one candidate at a time, as a batch objective.
Objective one_at_a_time(std::function<double(const std::vector<double>& x, unsigned generation)> score);

struct Candidate {
  std::vector<double> x;
  double score = 0;
  unsigned generation = 0;
};

class CmaesSearch {
 public:
  // Scores the start point (generation 0). Throws std::invalid_argument for a malformed spec.
  CmaesSearch(const SearchSpec& spec, Objective objective);
  // Without an objective: the caller scores the candidates itself, with ask() and tell(); the
  // start point is not scored (best() has the score -1e300 until tell()).
  explicit CmaesSearch(const SearchSpec& spec);
  // A search from state(); throws std::invalid_argument if the text is not one. The objective
  // (for step()) may be empty.
  CmaesSearch(const std::string& state, Objective objective);
  ~CmaesSearch();
  CmaesSearch(CmaesSearch&&) noexcept;
  CmaesSearch& operator=(CmaesSearch&&) noexcept;

  // One generation: ask(), the objective, tell(). Throws std::logic_error without an objective.
  std::vector<Candidate> step();
  // The next generation's candidates (box coordinates); the same until tell(). Kept in state(),
  // so a search saved between ask() and tell() still waits for their scores.
  std::vector<std::vector<double>> ask();
  // Their scores, in ask()'s order (std::invalid_argument for a wrong count or a non-finite
  // score; std::logic_error without ask()); the generation is done.
  std::vector<Candidate> tell(const std::vector<double>& scores);

  unsigned generations() const;       // generations stepped
  std::uint64_t evaluations() const;  // objective calls, the start point included
  const Candidate& start() const;
  const Candidate& best() const;  // the best scored so far (the start point until beaten)
  const SearchSpec& spec() const;
  std::string state() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evosun
