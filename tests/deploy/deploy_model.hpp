#pragma once
// The deployment files as the tools resolve them: `docker-compose config` (variables, paths and
// defaults filled in) and `kubectl kustomize` (generated ConfigMap, every resource of the base),
// reduced to what the consistency checks compare.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace deploytest {

struct Mount {
  std::string source;  // compose: volume name or host path; k8s: the pod volume's name
  std::string target;  // path inside the container
};

struct Container {
  std::string where;  // "compose service evosun", "k8s Deployment/worker container hinton"
  std::string group;  // compose service or k8s Deployment name
  std::string name;   // compose service or k8s container name
  std::string image;
  std::vector<std::string> argv;  // entrypoint command and its arguments
  std::vector<int> ports;         // ports the container declares (compose expose/ports, containerPort)
  std::vector<Mount> mounts;
};

// Output of a tool that must succeed; throws naming the command and its stderr otherwise.
std::string tool_output(const std::string& command);

YAML::Node compose_config();                    // docker-compose -f deploy/docker-compose.yml config
std::vector<YAML::Node> kustomize_resources();  // kubectl kustomize deploy/k8s

std::vector<Container> compose_containers(const YAML::Node& config);
std::vector<Container> k8s_containers(const std::vector<YAML::Node>& resources);

// The resource of that kind and name, or a null node.
YAML::Node find_resource(const std::vector<YAML::Node>& resources, const std::string& kind, const std::string& name);
const Container* find_container(const std::vector<Container>& all, const std::string& name);

// The value after `option` in argv ("--bind X" or "--bind=X").
std::optional<std::string> option_value(const std::vector<std::string>& argv, const std::string& option);

struct Endpoint {
  std::string host;
  int port = 0;
};
// tcp://HOST:PORT; nullopt for anything else (ipc://, a wildcard port).
std::optional<Endpoint> tcp_endpoint(const std::string& text);

}  // namespace deploytest
