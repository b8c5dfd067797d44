#include "tests/deploy/deploy_model.hpp"

#include <regex>
#include <stdexcept>

#include "tests/deploy/shell.hpp"

namespace deploytest {
namespace {

std::vector<std::string> strings(const YAML::Node& n) {
  std::vector<std::string> v;
  if (!n) return v;
  if (n.IsScalar())
    throw std::runtime_error("command given as one string '" + n.as<std::string>() +
                             "': use a list so no shell splits it");
  for (const auto& item : n) v.push_back(item.as<std::string>());
  return v;
}

// "5601", "127.0.0.1:5601:5601/tcp", "5600/tcp" -> the container side's port.
int container_port(const std::string& spec) {
  static const std::regex kPort(R"((?:.*:)?(\d+)(?:/(?:tcp|udp))?)");
  std::smatch m;
  if (!std::regex_match(spec, m, kPort)) throw std::runtime_error("unreadable port '" + spec + "'");
  return std::stoi(m[1].str());
}

}  // namespace

std::string tool_output(const std::string& command) {
  const auto o = sh(command);
  if (o.code != 0)
    throw std::runtime_error("`" + command + "` exited with " + std::to_string(o.code) + ": " + o.err + o.out);
  return o.out;
}

YAML::Node compose_config() {
  return YAML::Load(
      tool_output("docker-compose -f " + quote((deploy_dir() / "docker-compose.yml").string()) + " config"));
}

std::vector<YAML::Node> kustomize_resources() {
  return YAML::LoadAll(tool_output("kubectl kustomize " + quote((deploy_dir() / "k8s").string())));
}

std::vector<Container> compose_containers(const YAML::Node& config) {
  std::vector<Container> all;
  for (const auto& entry : config["services"]) {
    const auto& svc = entry.second;
    Container c;
    c.group = c.name = entry.first.as<std::string>();
    c.where = "compose service " + c.name;
    c.image = svc["image"].as<std::string>("");
    c.argv = strings(svc["entrypoint"]);
    for (auto& a : strings(svc["command"])) c.argv.push_back(a);
    for (const auto& p : svc["expose"]) c.ports.push_back(container_port(p.as<std::string>()));
    for (const auto& p : svc["ports"]) c.ports.push_back(container_port(p.as<std::string>()));
    for (const auto& v : svc["volumes"]) {
      const auto spec = v.as<std::string>();  // source:target[:mode] after `config`
      const auto first = spec.find(':');
      const auto second = spec.find(':', first + 1);
      c.mounts.push_back({spec.substr(0, first), spec.substr(first + 1, second - first - 1)});
    }
    all.push_back(std::move(c));
  }
  return all;
}

std::vector<Container> k8s_containers(const std::vector<YAML::Node>& resources) {
  std::vector<Container> all;
  for (const auto& r : resources) {
    if (r["kind"].as<std::string>("") != "Deployment") continue;
    const auto deployment = r["metadata"]["name"].as<std::string>();
    for (const auto& k : r["spec"]["template"]["spec"]["containers"]) {
      Container c;
      c.group = deployment;
      c.name = k["name"].as<std::string>();
      c.where = "k8s Deployment/" + deployment + " container " + c.name;
      c.image = k["image"].as<std::string>("");
      c.argv = strings(k["command"]);
      for (auto& a : strings(k["args"])) c.argv.push_back(a);
      for (const auto& p : k["ports"]) c.ports.push_back(p["containerPort"].as<int>());
      for (const auto& m : k["volumeMounts"])
        c.mounts.push_back({m["name"].as<std::string>(), m["mountPath"].as<std::string>()});
      all.push_back(std::move(c));
    }
  }
  return all;
}

YAML::Node find_resource(const std::vector<YAML::Node>& resources, const std::string& kind, const std::string& name) {
  for (const auto& r : resources)
    if (r["kind"].as<std::string>("") == kind && r["metadata"]["name"].as<std::string>("") == name) return r;
  return YAML::Node(YAML::NodeType::Null);
}

const Container* find_container(const std::vector<Container>& all, const std::string& name) {
  for (const auto& c : all)
    if (c.name == name) return &c;
  return nullptr;
}

std::optional<std::string> option_value(const std::vector<std::string>& argv, const std::string& option) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    if (argv[i] == option && i + 1 < argv.size()) return argv[i + 1];
    if (argv[i].rfind(option + "=", 0) == 0) return argv[i].substr(option.size() + 1);
  }
  return std::nullopt;
}

std::optional<Endpoint> tcp_endpoint(const std::string& text) {
  static const std::regex kTcp(R"(tcp://([^:/]+):(\d+))");
  std::smatch m;
  if (!std::regex_match(text, m, kTcp)) return std::nullopt;
  return Endpoint{m[1].str(), std::stoi(m[2].str())};
}

}  // namespace deploytest
