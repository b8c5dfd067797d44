// `isee replay --net FILE [--seconds 10] [--seed 1] [--env flat|barriers] [--mass R --strength R]
// [--neurons 4,15] [--out replay.html]`: runs the controller in process (with the file's recorded
// settings, like isee speed; --seed N is the episode of `hinton eval --seed N`) and writes one
// self-contained HTML page: the robot walking in 3-D, charts under it, the network beside them.
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "common/paths.hpp"
#include "hinton/io/net_dot.hpp"
#include "hinton/io/net_json.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "isee/cli/replay_file.hpp"
#include "isee/view/page.hpp"
#include "isee/view/recording.hpp"
#include "isee/view/replay_data.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {

nlohmann::json make_replay(const hinton::NetSpec& net, const std::string& label, const ReplaySettings& settings) {
  const auto gait = gait_settings_of(net);
  const auto model = yars::load_robot(hinton::gait_robot(gait, settings.episode.robot));
  const auto steps = static_cast<std::uint32_t>(std::llround(settings.seconds / model->control_period_s));
  CourseOptions episode = settings.episode;
  episode.seed = settings.seed;
  const auto task = course_task(net, gait, episode, 0, 0, steps);
  const auto recording = view::record_episode(model, task, terrain_name(episode.sim));
  view::ReplayOptions options;
  options.title = label + " on " + model->name + ", seed " + std::to_string(settings.seed) +
                  (terrain_name(episode.sim) == "barriers" ? ", barriers" : "");
  options.chart_neurons = settings.neurons;
  options.network_svg = hinton::dot_to_svg(hinton::net_to_dot(net));
  return view::replay_data(recording, net, options);
}

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!(out << text) || !out.flush()) throw InputError("cannot write '" + path + "'");
}

void add_replay_command(Program& program) {
  auto s = std::make_shared<ReplaySettings>();
  auto net = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>("replay.html");
  auto* cmd = program.add_command(
      "replay", "Write a 3-D replay of a controller as one self-contained HTML page", [s, net, out] {
        const auto spec = hinton::load_net_file(resolve_data_file(*net));
        const auto data = make_replay(spec, *net, *s);
        const auto page = view::replay_page(data);
        write_text_file(*out, page);
        spdlog::info(
            "{} ticks, {} ({:.1f} MB) -> {}; open it in a browser (add ?t=SECONDS&view=side|top|follow to start at a "
            "moment)",
            data["ticks"].get<std::size_t>(), data["status"].get<std::string>(), page.size() / 1e6, *out);
        std::printf("%s\n", out->c_str());
        return kExitOk;
      });
  cmd->add_option("--net", *net, "Controller network (JSON)")->required();
  cmd->add_option("--seconds", s->seconds, "Seconds to simulate")->check(CLI::Range(0.1, 600.0))->capture_default_str();
  cmd->add_option("--seed", s->seed, "Episode seed (as hinton eval --seed)")->capture_default_str();
  add_episode_options(cmd, s->episode);
  cmd->add_option("--neurons", s->neurons, "Neuron ids whose outputs are plotted (default: the outputs)")
      ->delimiter(',');
  cmd->add_option("--out", *out, "HTML file to write")->capture_default_str();
}

}  // namespace isee::cli
