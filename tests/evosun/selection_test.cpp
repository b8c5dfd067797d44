#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "evosun/core/selection.hpp"
#include "test_support.hpp"

using namespace evosun;
using namespace evosun::test;

TEST_CASE("system fitness subtracts neuron and synapse costs", "[evosun][selection]") {
  Ens3Params p = default_ens3_params();
  const Genome g = make_dense_genome(2, 3, 1, 0.1);  // 3 hidden, 6 * 4 synapses
  REQUIRE(g.synapses.size() == 24);
  CHECK(system_fitness(100.0, g, p) == Approx(100.0 - 2.5 * 3 - 4.5 * 24));
  p.cost_neuron = p.cost_synapse = 0.0;
  CHECK(system_fitness(100.0, g, p) == 100.0);
  CHECK(system_fitness(7.0, make_genome(3, 2), default_ens3_params()) == 7.0);  // inputs/outputs are free
}

TEST_CASE("birth rates follow the soft-max of the distance to the best", "[evosun][selection]") {
  Ens3Params p = default_ens3_params();
  const std::vector<Candidate> c = {{1, 10.0}, {2, 8.0}, {3, 5.0}, {4, 5.0}, {5, 0.0}, {6, -3.0}};
  const auto b = birth_rates(c, p);
  // Reference computed here independently.
  double mean = 0.0;
  for (const auto& x : c) mean += x.system_fitness / 6.0;
  double var = 0.0;
  for (const auto& x : c) var += (x.system_fitness - mean) * (x.system_fitness - mean) / 5.0;
  const double sigma = std::sqrt(var);
  double sum = 0.0;
  for (const auto& x : c) sum += std::exp(-0.55 * (10.0 - x.system_fitness) / sigma);
  for (std::size_t i = 0; i < c.size(); ++i)
    CHECK(b[i] == Approx(50.0 * std::exp(-0.55 * (10.0 - c[i].system_fitness) / sigma) / sum));
  CHECK(std::accumulate(b.begin(), b.end(), 0.0) == Approx(50.0));
  CHECK(b[2] == b[3]);
  CHECK(b[0] > b[1]);

  // sigma = 0 and n = 1: N / n each.
  const std::vector<Candidate> equal = {{1, 3.0}, {2, 3.0}, {3, 3.0}, {4, 3.0}};
  for (double r : birth_rates(equal, p)) CHECK(r == 12.5);
  const std::vector<Candidate> one = {{9, -4.0}};
  CHECK(birth_rates(one, p) == std::vector<double>{50.0});
  // gamma = 0: no selection pressure.
  p.gamma = 0.0;
  for (double r : birth_rates(c, p)) CHECK(r == Approx(50.0 / 6.0));
}

TEST_CASE("offspring counts are Poisson(b_i): means match within the Poisson error", "[evosun][selection]") {
  Ens3Params p = default_ens3_params();
  p.keep_best = 0;  // pure Poisson draws: no floor, bounds never binding
  p.min_size = 1;
  p.max_size = 100000;
  const std::vector<Candidate> c = {{1, 10.0}, {2, 8.0}, {3, 5.0}, {4, 5.0}, {5, 0.0}, {6, -3.0}};
  const auto b = birth_rates(c, p);
  const int draws = 4000;
  std::vector<double> sum(c.size(), 0.0), sum2(c.size(), 0.0);
  for (int g = 0; g < draws; ++g) {
    const auto counts = select_offspring_counts(c, p, 42, std::uint64_t(g), 0);
    for (std::size_t i = 0; i < c.size(); ++i) sum[i] += counts[i], sum2[i] += double(counts[i]) * counts[i];
  }
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double mean = sum[i] / draws;
    const double variance = sum2[i] / draws - mean * mean;
    INFO("individual " << i << " b = " << b[i] << " mean = " << mean << " variance = " << variance);
    CHECK(std::abs(mean - b[i]) < 5.0 * std::sqrt(b[i] / draws) + 1e-9);  // Poisson: var = mean
    CHECK(variance == Approx(b[i]).epsilon(0.15).margin(0.01));
  }
}

TEST_CASE("selection: the best always survives, ties go to the lowest id", "[evosun][selection]") {
  Ens3Params p = default_ens3_params();
  p.target_size = 1;  // b_best < 1: Poisson often 0, the floor must kick in
  std::vector<Candidate> c;
  for (IndividualId id = 1; id <= 20; ++id) c.push_back({id, double(id % 7)});
  // Best P = 6 for ids 6, 13, 20: id 6 is the best.
  CHECK(best_first(c).front() == 5);
  for (int g = 0; g < 200; ++g) {
    const auto counts = select_offspring_counts(c, p, 5, std::uint64_t(g), 3);
    REQUIRE(counts[5] >= 1);
    REQUIRE(next_generation_size(counts) >= p.min_size);
    REQUIRE(next_generation_size(counts) <= p.max_size);
  }
  p.keep_best = 3;
  for (int g = 0; g < 50; ++g) {
    const auto counts = select_offspring_counts(c, p, 5, std::uint64_t(g), 3);
    REQUIRE((counts[5] >= 1 && counts[12] >= 1 && counts[19] >= 1));
  }
  // Same inputs, same seed: same counts; another population index: another stream.
  CHECK(select_offspring_counts(c, p, 5, 1, 3) == select_offspring_counts(c, p, 5, 1, 3));
  p.target_size = 50;
  CHECK(select_offspring_counts(c, p, 5, 1, 3) != select_offspring_counts(c, p, 5, 1, 4));
}

TEST_CASE("population size bounds are enforced deterministically", "[evosun][selection]") {
  Ens3Params p = default_ens3_params();
  p.target_size = 9;
  p.min_size = 10;
  p.max_size = 20;
  const std::vector<Candidate> c = {{1, 5.0}, {2, 9.0}, {3, 1.0}, {4, 7.0}};  // best: 2, 4, 1, 3
  CHECK(next_generation_size(std::vector<std::size_t>{0, 3, 0, 1}) == 6);

  // Too large: the worst lose offspring first; an individual left with none dies.
  std::vector<std::size_t> counts = {10, 10, 10, 10};  // size 44
  enforce_size_bounds(c, counts, p);
  CHECK(next_generation_size(counts) == 20);
  CHECK(counts[2] == 0);   // the worst (id 3) died
  CHECK(counts[0] == 0);   // then id 1
  CHECK(counts[1] == 10);  // the two best untouched as long as possible
  CHECK(counts[3] == 8);

  // The others die first; the best keeps what fits.
  p.target_size = 1;
  p.max_size = 3;
  p.min_size = 2;
  REQUIRE(validation_errors(p).empty());
  counts = {5, 5, 5, 5};
  enforce_size_bounds(c, counts, p);
  CHECK(counts == std::vector<std::size_t>{0, 2, 0, 0});
  // The kept best keeps its floor of one.
  p.max_size = 2;
  p.min_size = 1;
  REQUIRE(validation_errors(p).empty());
  counts = {5, 5, 5, 5};
  enforce_size_bounds(c, counts, p);
  CHECK(counts == std::vector<std::size_t>{0, 1, 0, 0});

  // Too small: the best gets the extra offspring.
  p.target_size = 9;
  p.min_size = 10;
  p.max_size = 20;
  REQUIRE(validation_errors(p).empty());
  counts = {0, 1, 0, 1};  // size 4
  enforce_size_bounds(c, counts, p);
  CHECK(counts == std::vector<std::size_t>{0, 7, 0, 1});
  CHECK(next_generation_size(counts) == 10);
  p.keep_best = 0;
  counts = {0, 0, 0, 0};
  enforce_size_bounds(c, counts, p);
  CHECK(counts == std::vector<std::size_t>{0, 9, 0, 0});
}
