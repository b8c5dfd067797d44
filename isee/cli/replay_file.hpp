#pragma once
// Replays shared by isee replay, isee report and isee dashboard: one episode of a controller as
// the data of a replay page (isee/view/replay_data.hpp).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"
#include "isee/cli/course.hpp"

namespace isee::cli {

struct ReplaySettings {
  double seconds = 10.0;
  std::uint64_t seed = 1;
  CourseOptions episode;               // robot, env, noise, contact, mass, strength, substeps
  std::vector<std::uint32_t> neurons;  // plotted; empty = the outputs
};

// `label` names the controller in the page title (e.g. its file). Throws isee::InputError.
nlohmann::json make_replay(const hinton::NetSpec& net, const std::string& label, const ReplaySettings& settings);

// Writes the whole text or throws isee::InputError naming the file.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace isee::cli
