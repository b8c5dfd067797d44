// The deployment files are accepted by the tools that will run them, without a Docker engine or a
// Kubernetes cluster: docker-compose 1.29 validates the compose file, kubectl renders the base.
#include <catch2/catch.hpp>

#include <iterator>
#include <set>
#include <sstream>

#include "tests/deploy/deploy_model.hpp"
#include "tests/deploy/shell.hpp"

using namespace deploytest;

namespace {

void require_tool(const std::string& tool, const std::string& how) {
  if (sh("command -v " + tool).code != 0) FAIL(tool + " is not installed; " + how);
}

std::set<std::string> kinds_and_names(const std::vector<YAML::Node>& resources) {
  std::set<std::string> all;
  for (const auto& r : resources)
    all.insert(r["kind"].as<std::string>() + "/" + r["metadata"]["name"].as<std::string>());
  return all;
}

}  // namespace

TEST_CASE("docker-compose validates deploy/docker-compose.yml", "[deploy]") {
  require_tool("docker-compose", "scripts/install-deps installs it (Debian package docker-compose)");
  const auto file = quote((deploy_dir() / "docker-compose.yml").string());
  const auto check = sh("docker-compose -f " + file + " config -q");
  INFO(check.err);
  REQUIRE(check.code == 0);
  CHECK(check.err.empty());  // not even a warning (unsupported key, unset variable)
  const auto services = sh("docker-compose -f " + file + " config --services");
  REQUIRE(services.code == 0);
  std::istringstream names(services.out);
  const std::set<std::string> listed{std::istream_iterator<std::string>(names), std::istream_iterator<std::string>()};
  CHECK(listed == std::set<std::string>{"evosun", "worker", "yars"});
}

TEST_CASE("docker-compose refuses a broken compose file, so the validation means something", "[deploy]") {
  require_tool("docker-compose", "scripts/install-deps installs it (Debian package docker-compose)");
  TempDir dir;
  write_text(dir.path() / "docker-compose.yml",
             "version: \"3.8\"\nservices:\n  worker:\n    image: isee:latest\n    replicas: 2\n");
  const auto check = sh("docker-compose -f " + quote((dir.path() / "docker-compose.yml").string()) + " config -q");
  CHECK(check.code != 0);
  CHECK_THAT(check.err, Catch::Contains("replicas"));
}

TEST_CASE("kubectl renders the kustomize base offline with every resource of the farm", "[deploy]") {
  require_tool("kubectl", "scripts/install-deps installs it (Debian package kubernetes-client)");
  const auto resources = kustomize_resources();
  CHECK(kinds_and_names(resources) == std::set<std::string>{"ConfigMap/isee-experiment", "Deployment/evosun",
                                                            "Deployment/worker", "PersistentVolumeClaim/evosun-run",
                                                            "Secret/isee-keys", "Service/evosun"});
  // The workers' pod holds both halves of a worker, talking over localhost.
  const auto worker = find_resource(resources, "Deployment", "worker");
  std::set<std::string> containers;
  for (const auto& c : worker["spec"]["template"]["spec"]["containers"]) containers.insert(c["name"].as<std::string>());
  CHECK(containers == std::set<std::string>{"hinton", "yars"});
  // One server that owns the run database: never two at once, not even during a rollout.
  const auto evosun = find_resource(resources, "Deployment", "evosun");
  CHECK(evosun["spec"]["replicas"].as<int>() == 1);
  CHECK(evosun["spec"]["strategy"]["type"].as<std::string>() == "Recreate");
  // The key placeholder renders without key files and carries no data an apply could overwrite.
  const auto keys = find_resource(resources, "Secret", "isee-keys");
  CHECK_FALSE(keys["data"]);
  CHECK_FALSE(keys["stringData"]);
}

TEST_CASE("the kustomization uses only features old kustomize versions know", "[deploy]") {
  const auto k = YAML::LoadFile((deploy_dir() / "k8s" / "kustomization.yaml").string());
  const std::set<std::string> plain = {"apiVersion", "kind", "resources", "configMapGenerator", "generatorOptions"};
  for (const auto& entry : k) {
    INFO(entry.first.as<std::string>());
    CHECK(plain.count(entry.first.as<std::string>()) == 1);  // no components, replacements, labels, ...
  }
  for (const auto& r : k["resources"]) {
    INFO(r.as<std::string>());
    CHECK(std::filesystem::is_regular_file(deploy_dir() / "k8s" / r.as<std::string>()));  // files, not remote bases
  }
}
