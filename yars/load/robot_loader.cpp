#include "yars/load/robot_loader.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "common/app.hpp"
#include "common/paths.hpp"
#include "yars/load/cart_pole_model.hpp"
#include "yars/load/side_file.hpp"
#include "yars/load/urdf_model.hpp"

namespace yars {
namespace {

namespace fs = std::filesystem;

fs::path robots_dir() { return isee::data_dir() / "yars" / "robots"; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw isee::InputError(path.string() + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::shared_ptr<const RobotModel> load_pair(const fs::path& urdf, const SideFile& side) {
  return std::make_shared<const RobotModel>(build_robot_model(read_text(urdf), urdf, side));
}

std::shared_ptr<const RobotModel> load_side_file(const fs::path& yaml) {
  const SideFile side = read_side_file(yaml);
  if (side.cart_pole) return std::make_shared<const RobotModel>(cart_pole_model(side));
  if (!side.urdf) throw isee::InputError(yaml.string() + ": 'urdf' (the robot's URDF file) is missing");
  const fs::path urdf = side.urdf->is_absolute() ? *side.urdf : yaml.parent_path() / *side.urdf;
  if (!fs::exists(urdf)) throw isee::InputError(yaml.string() + ": 'urdf' file " + urdf.string() + " does not exist");
  return load_pair(urdf, side);
}

bool has_extension(const std::string& s, const char* ext) { return fs::path(s).extension() == ext; }

}  // namespace

std::vector<std::string> known_robots() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(robots_dir(), ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::shared_ptr<const RobotModel> load_robot(const std::string& name_or_path) {
  if (name_or_path.empty()) throw isee::InputError("robot name is empty");
  if (has_extension(name_or_path, ".yaml") || has_extension(name_or_path, ".yml"))
    return load_side_file(isee::resolve_data_file(name_or_path));
  if (has_extension(name_or_path, ".urdf")) {
    const fs::path urdf = isee::resolve_data_file(name_or_path);
    fs::path yaml = urdf;
    yaml.replace_extension(".yaml");
    SideFile side = fs::exists(yaml) ? read_side_file(yaml) : SideFile{};
    return load_pair(urdf, side);
  }
  const fs::path yaml = robots_dir() / (name_or_path + ".yaml");
  if (name_or_path.find('/') != std::string::npos || !fs::exists(yaml)) {
    std::string known;
    for (const auto& n : known_robots()) known += (known.empty() ? "" : ", ") + n;
    throw isee::InputError("unknown robot '" + name_or_path + "' (known: " + known +
                           "; or give a path to a .urdf or .yaml file)");
  }
  return load_side_file(yaml);
}

}  // namespace yars
