#include "isee/view/replay_data.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <set>

#include "common/input_error.hpp"

namespace isee::view {
namespace {

static_assert(std::endian::native == std::endian::little, "replay data is written little-endian");

using json = nlohmann::json;

std::string geom_type(yars::GeomType t) {
  switch (t) {
    case yars::GeomType::Box: return "box";
    case yars::GeomType::Sphere: return "sphere";
    case yars::GeomType::Capsule: return "capsule";
    case yars::GeomType::Cylinder: return "cylinder";
  }
  return "box";
}

json vec(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

json bodies_json(const yars::RobotModel& m) {
  json bodies = json::array();
  for (const auto& b : m.bodies) bodies.push_back({{"name", b.name}, {"geoms", json::array()}});
  for (const auto& g : m.geoms) {
    json size;
    if (g.type == yars::GeomType::Box)
      size = vec(g.size);
    else if (g.type == yars::GeomType::Sphere)
      size = json::array({g.size.x()});
    else
      size = json::array({g.size.x(), g.size.y()});
    const Eigen::Quaterniond q(g.rot);
    json paw = nullptr;
    if (g.contact_sensor >= 0) paw = m.contact_sensors.at(static_cast<std::size_t>(g.contact_sensor)).name;
    bodies.at(static_cast<std::size_t>(g.body))["geoms"].push_back(
        {{"type", geom_type(g.type)},
         {"size", size},
         {"pos", vec(g.pos)},
         {"quat", json::array({q.w(), q.x(), q.y(), q.z()})},
         {"rgba", json::array({g.rgba[0], g.rgba[1], g.rgba[2], g.rgba[3]})},
         {"paw", paw}});
  }
  return bodies;
}

template <typename T>
std::string encode(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

// One value per tick of an observable, as float32.
std::vector<float> column(const Recording& r, std::size_t index) {
  std::vector<float> out;
  out.reserve(r.observables.size());
  for (const auto& row : r.observables) out.push_back(static_cast<float>(row.at(index)));
  return out;
}

json series(const std::string& name, const std::vector<float>& data) {
  return {{"name", name}, {"data", encode(data)}};
}

json charts_json(const Recording& r, const hinton::NetSpec& net, const std::vector<std::uint32_t>& chart_neurons) {
  const auto& obs = r.layout.observables;
  json charts = json::array();
  if (r.model->cart_pole) {  // the cart-pole has no trunk: the cart and the pole angles
    json cart = json::array(), poles = json::array();
    for (const char* n : {"x", "vx"}) cart.push_back(series(n, column(r, hinton::observable_index(obs, n))));
    charts.push_back({{"title", "Cart position and speed"}, {"unit", "m, m/s"}, {"series", cart}});
    for (int i = 1; i <= r.model->cart_pole->poles; ++i) {
      const std::string name = "pole" + std::to_string(i) + ".q";
      poles.push_back(series(name, column(r, hinton::observable_index(obs, name))));
    }
    charts.push_back({{"title", "Pole angles"}, {"unit", "rad"}, {"series", poles}});
  } else {
    json trunk = json::array();
    for (const char* n : {"x", "y", "z"}) trunk.push_back(series(n, column(r, hinton::observable_index(obs, n))));
    {
      const auto ivx = hinton::observable_index(obs, "vx"), ivy = hinton::observable_index(obs, "vy");
      std::vector<float> speed;
      for (const auto& row : r.observables) speed.push_back(static_cast<float>(std::hypot(row[ivx], row[ivy])));
      trunk.push_back(series("speed", speed));
    }
    charts.push_back({{"title", "Trunk position and speed"}, {"unit", "m, m/s"}, {"series", trunk}});
  }

  json motors = json::array(), angles = json::array();
  for (std::size_t m = 0; m < r.layout.motors.size(); ++m) {
    std::vector<float> cmd;
    for (const auto& row : r.motors) cmd.push_back(static_cast<float>(row.at(m)));
    motors.push_back(series(r.layout.motors[m], cmd));
  }
  for (const auto& dof : r.model->dofs)
    angles.push_back(series(dof.name, column(r, hinton::observable_index(obs, dof.name + ".q"))));
  charts.push_back({{"title", "Motor commands"}, {"unit", "normalised"}, {"series", motors}});
  if (!angles.empty()) charts.push_back({{"title", "Joint angles"}, {"unit", "rad"}, {"series", angles}});

  if (!r.model->contact_sensors.empty()) {
    json forces = json::array();
    for (const auto& c : r.model->contact_sensors)
      forces.push_back(series(c.name, column(r, hinton::observable_index(obs, c.name + ".paw_force"))));
    charts.push_back({{"title", "Paw forces"}, {"unit", "N"}, {"series", forces}});
  }

  std::vector<std::uint32_t> plotted = chart_neurons;
  if (plotted.empty())
    for (const auto& n : net.neurons)
      if (n.role == hinton::Role::Output) plotted.push_back(n.id);
  json neurons = json::array();
  for (auto id : plotted) {
    const auto it = std::find(r.neuron_ids.begin(), r.neuron_ids.end(), id);
    if (it == r.neuron_ids.end()) throw InputError("--neurons: the network has no neuron " + std::to_string(id));
    const auto k = static_cast<std::size_t>(it - r.neuron_ids.begin());
    std::vector<float> out;
    for (const auto& row : r.neuron_outputs) out.push_back(static_cast<float>(row.at(k)));
    std::string label("n");  // appended, not operator+ chains: GCC 12's false -Wrestrict
    label.append(std::to_string(id));
    for (const auto& n : net.neurons)
      if (n.id == id && !n.name.empty()) label.append(" ").append(n.name);
    neurons.push_back(series(label, out));
  }
  if (!neurons.empty()) charts.push_back({{"title", "Neuron outputs"}, {"unit", "output"}, {"series", neurons}});
  return charts;
}

}  // namespace

std::string base64(const void* data, std::size_t size) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < size; i += 3) {
    const unsigned v = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], kAlphabet[v & 63]};
  }
  if (i + 1 == size) {
    const unsigned v = p[i] << 16;
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == size) {
    const unsigned v = (p[i] << 16) | (p[i + 1] << 8);
    out += {kAlphabet[v >> 18], kAlphabet[(v >> 12) & 63], kAlphabet[(v >> 6) & 63], '='};
  }
  return out;
}

nlohmann::json replay_data(const Recording& r, const hinton::NetSpec& net, const ReplayOptions& options) {
  const yars::RobotModel& m = *r.model;
  json data = {{"format", "isee.replay"}, {"version", 1},
               {"title", options.title},  {"robot", m.name},
               {"seed", r.seed},          {"env", r.env},
               {"status", r.status},      {"control_period_s", r.layout.control_period_s},
               {"ticks", r.t.size()},     {"bodies", bodies_json(m)}};
  json barriers = json::array();
  for (const auto& b : r.barriers)
    barriers.push_back({{"pos", {b.center[0], b.center[1], b.center[2]}}, {"size", {b.size[0], b.size[1], b.size[2]}}});
  data["barriers"] = barriers;

  std::vector<double> pos;
  std::vector<float> quat;
  pos.reserve(r.poses.size() * m.bodies.size() * 3);
  quat.reserve(r.poses.size() * m.bodies.size() * 4);
  for (const auto& tick : r.poses)
    for (const auto& b : tick) {
      pos.insert(pos.end(), {b.pos.x(), b.pos.y(), b.pos.z()});
      quat.insert(quat.end(), {static_cast<float>(b.quat.w()), static_cast<float>(b.quat.x()),
                               static_cast<float>(b.quat.y()), static_cast<float>(b.quat.z())});
    }
  data["poses"] = {{"pos", encode(pos)}, {"quat", encode(quat)}};

  json contacts = json::array();
  const auto& obs = r.layout.observables;
  for (const auto& c : m.contact_sensors) {
    const auto k = hinton::observable_index(obs, c.name + ".paw_force");
    std::vector<std::uint8_t> on;
    for (const auto& row : r.observables) on.push_back(row.at(k) > m.contact.threshold_n ? 1 : 0);
    contacts.push_back({{"paw", c.name}, {"on", encode(on)}});
  }
  data["contacts"] = contacts;
  data["charts"] = charts_json(r, net, options.chart_neurons);

  if (options.network_svg.empty()) {
    data["network"] = nullptr;
  } else {
    json neurons = json::array();
    for (std::size_t k = 0; k < r.neuron_ids.size(); ++k) {
      const auto id = r.neuron_ids[k];
      const auto it = std::find_if(net.neurons.begin(), net.neurons.end(), [&](const auto& n) { return n.id == id; });
      std::vector<float> out;
      for (const auto& row : r.neuron_outputs) out.push_back(static_cast<float>(row.at(k)));
      neurons.push_back({{"id", id},
                         {"name", it == net.neurons.end() ? "" : it->name},
                         {"role", it == net.neurons.end() ? "" : std::string(hinton::role_name(it->role))},
                         {"data", encode(out)}});
    }
    data["network"] = {{"svg", options.network_svg}, {"neurons", neurons}};
  }
  return data;
}

}  // namespace isee::view
