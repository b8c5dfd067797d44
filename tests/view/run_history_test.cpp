// A run's history as its pages show it: quantiles, curves per population, throughput, ledger.
#include <catch2/catch.hpp>

#include <cmath>

#include "isee/view/run_history.hpp"

using namespace isee::view;

TEST_CASE("quantile: linear interpolation between order statistics", "[view]") {
  CHECK(std::isnan(quantile({}, 0.5)));
  CHECK(quantile({3}, 0.9) == 3);
  CHECK(quantile({4, 1, 3, 2}, 0.0) == 1);
  CHECK(quantile({4, 1, 3, 2}, 1.0) == 4);
  CHECK(quantile({4, 1, 3, 2}, 0.5) == Approx(2.5));
  CHECK(quantile({0, 10}, 0.1) == Approx(1.0));
}

TEST_CASE("history_json: one curve per population, bands from the members, throughput over wall time", "[view]") {
  RunHistory h;
  h.record.run_id = "r-seed1";
  h.record.experiment_path = "e.yaml";
  h.record.experiment_yaml = "robot: aibo\n";
  h.record.seed = 1;
  h.record.generations = 3;
  for (std::uint64_t g = 0; g < 3; ++g) {
    evosun::GenerationRow row;
    row.index = g;
    row.evaluations = 10;
    row.wall_time_s = 2.0;
    row.populations.push_back({"legs", 4, 1.0 + g, 0.5 + g, 0.2 + g, 0.1 + g, 7, 3, 9, 4});
    row.populations.push_back({"cpg", 1, 2.0, 2.0, 2.0, 2.0, 1, 0, 4, 1});
    h.generations.push_back(row);
    h.member_fitness[g]["legs"] = {0.0, 1.0, 2.0, 3.0 + g};
    h.member_fitness[g]["cpg"] = {2.0};
    h.workers[g] = g == 0 ? 1 : 2;
  }
  h.event_counts = {{"worker_join", 2}, {"budget_reached", 1}};
  h.events = {{"2026-01-01T00:00:00Z", 0, "session_start", "threads=2"},
              {"2026-01-01T00:00:07Z", 3, "budget_reached", ""}};
  const auto j = history_json(h);
  CHECK(j["run"]["state"] == "finished (budget reached)");
  CHECK(j["run"]["generations_done"] == 3);
  CHECK(j["run"]["evaluations"] == 30);
  CHECK(j["run"]["wall_time_s"] == Approx(6.0));
  REQUIRE(j["populations"].size() == 2);
  const auto& legs = j["populations"][0];
  CHECK(legs["name"] == "legs");
  CHECK(legs["generation"] == nlohmann::json::array({0, 1, 2}));
  CHECK(legs["best"][2] == Approx(3.0));
  CHECK(legs["q90"][2].get<double>() == Approx(quantile({0, 1, 2, 5}, 0.9)));
  CHECK(legs["q10"][0].get<double>() == Approx(0.3));
  CHECK(legs["best_synapses"][1] == 9);
  CHECK(j["throughput"]["wall_s"] == nlohmann::json::array({2.0, 4.0, 6.0}));
  CHECK(j["throughput"]["evaluations_per_s"][0] == Approx(5.0));
  CHECK(j["throughput"]["workers"] == nlohmann::json::array({1, 2, 2}));
  CHECK(j["ledger"]["events"]["worker_join"] == 2);
  CHECK(j["experiment_yaml"] == "robot: aibo\n");
  CHECK(history_json(h).dump() == j.dump());  // deterministic
}
