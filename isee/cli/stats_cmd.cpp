// `isee stats DIR [--json]`: per generation and population: size, best and mean fitness.
// The "generations" key holds only deterministic values (equal for equal config and seed);
// wall times live under "timing".
#include <cstdio>

#include "common/json_text.hpp"
#include "evosun/store/run_store.hpp"
#include "isee/cli/commands.hpp"

namespace isee::cli {
void add_stats_command(Program& program) {
  auto dir = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* cmd = program.add_command("stats", "Print the statistics of a run", [dir, json] {
    auto store = evosun::RunStore::open(*dir);
    const auto rows = store.generations();
    if (*json) {
      std::string out = "{\"run_id\": " + isee::json_string(store.record().run_id) +
                        ", \"seed\": " + std::to_string(store.record().seed) + ", \"generations\": [";
      for (std::size_t g = 0; g < rows.size(); ++g) {
        out += g ? ", " : "";
        out += "{\"index\": " + std::to_string(rows[g].index) + ", \"populations\": [";
        for (std::size_t p = 0; p < rows[g].populations.size(); ++p) {
          const auto& r = rows[g].populations[p];
          out += p ? ", " : "";
          out += "{\"name\": " + isee::json_string(r.name) + ", \"size\": " + std::to_string(r.size) +
                 ", \"best\": " + isee::json_number(r.best) + ", \"mean\": " + isee::json_number(r.mean) +
                 ", \"best_system\": " + isee::json_number(r.best_system) +
                 ", \"mean_system\": " + isee::json_number(r.mean_system) +
                 ", \"best_id\": " + std::to_string(r.best_id) + ", \"best_hidden\": " + std::to_string(r.best_hidden) +
                 ", \"best_synapses\": " + std::to_string(r.best_synapses) +
                 ", \"next_size\": " + std::to_string(r.next_size) + "}";
        }
        out += "]}";
      }
      out += "], \"timing\": [";
      for (std::size_t g = 0; g < rows.size(); ++g) {
        out += g ? ", " : "";
        out += "{\"index\": " + std::to_string(rows[g].index) +
               ", \"wall_time_s\": " + isee::json_number(rows[g].wall_time_s) +
               ", \"evaluations\": " + std::to_string(rows[g].evaluations) + "}";
      }
      out += "]}\n";
      std::fputs(out.c_str(), stdout);
      return kExitOk;
    }
    std::printf("%-6s %-14s %6s %14s %14s %8s %8s\n", "gen", "population", "size", "best", "mean", "hidden",
                "synapses");
    for (const auto& g : rows)
      for (const auto& r : g.populations)
        std::printf("%-6llu %-14s %6llu %14.6g %14.6g %8llu %8llu\n", static_cast<unsigned long long>(g.index),
                    r.name.c_str(), static_cast<unsigned long long>(r.size), r.best, r.mean,
                    static_cast<unsigned long long>(r.best_hidden), static_cast<unsigned long long>(r.best_synapses));
    return kExitOk;
  });
  cmd->add_option("dir", *dir, "Run directory")->required();
  cmd->add_flag("--json", *json, "Print JSON");
}

}  // namespace isee::cli
