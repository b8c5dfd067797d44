// `isee export --net FILE --out controller.h [--robot aibo] [--prefix controller]`: the controller as
// a dependency-free C header with the robot's pre- and post-processing (see analysis/export_c.hpp).
#include <spdlog/spdlog.h>

#include <fstream>

#include "common/paths.hpp"
#include "hinton/io/net_json.hpp"
#include "isee/analysis/export_c.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "yars/core/robot_description.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {

analysis::ExportTarget export_target(const std::string& robot) {
  const auto d = yars::describe(*yars::load_robot(robot));
  analysis::ExportTarget t;
  t.robot = d.robot;
  for (const auto& s : d.sensors) t.sensors.push_back(s.name);
  for (const auto& m : d.motors) {
    t.motors.push_back(m.name);
    std::string sensor = m.name;
    if (sensor.size() > 4 && sensor.compare(sensor.size() - 4, 4, ".cmd") == 0)
      sensor.replace(sensor.size() - 4, 4, ".angle");
    t.joints.push_back({sensor, m.name, m.min_rad, m.max_rad});
  }
  return t;
}

void add_export_command(Program& program) {
  auto net = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto robot = std::make_shared<std::string>();
  auto prefix = std::make_shared<std::string>("controller");
  auto* cmd = program.add_command("export", "Write the controller as a dependency-free C header", [=] {
    const auto spec = hinton::load_net_file(resolve_data_file(*net));
    const auto gait = gait_settings_of(spec);
    if (gait.net_updates_per_tick.value_or(1) != 1)
      throw InputError("cannot export '" + *net + "': it was evolved with " +
                       std::to_string(*gait.net_updates_per_tick) + " network updates per tick; the header does one");
    const std::string robot_name = hinton::gait_robot(gait, *robot);
    std::string text;
    try {
      text = analysis::export_c_header(spec, export_target(robot_name), *prefix);
    } catch (const std::invalid_argument& e) {
      throw InputError(std::string("cannot export '") + *net + "': " + e.what());
    }
    std::ofstream f(*out);
    if (!(f << text)) throw InputError("cannot write '" + *out + "'");
    spdlog::info("wrote {} ({} bytes) for robot {}", *out, text.size(), robot_name);
    return kExitOk;
  });
  cmd->add_option("--net", *net, "Controller network (JSON)")->required();
  cmd->add_option("--out", *out, "Header file to write")->required();
  cmd->add_option("--robot", *robot,
                  "Robot whose channels and joint ranges the header uses (default: the file's, else aibo)");
  cmd->add_option("--prefix", *prefix, "Prefix of the generated C symbols")->capture_default_str();
}

}  // namespace isee::cli
