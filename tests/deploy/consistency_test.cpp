// The Dockerfile, the compose file and the Kubernetes base describe the same farm: one image, the
// same ports, workers that reach the server and their simulator where those listen, the
// experiment and the run directory mounted where evosun is told to find them, and an image that
// holds every program and data file those command lines need.
#include <catch2/catch.hpp>

#include <regex>
#include <set>

#include "tests/deploy/deploy_model.hpp"
#include "tests/deploy/dockerfile.hpp"
#include "tests/deploy/shell.hpp"

using namespace deploytest;

namespace {

const char* const kImage = "isee:latest";

Dockerfile dockerfile() { return Dockerfile::load(deploy_dir() / "Dockerfile"); }

int bound_port(const Container& c, const std::string& option) {
  const auto value = option_value(c.argv, option);
  INFO(c.where << " " << option);
  REQUIRE(value);
  const auto ep = tcp_endpoint(*value);
  INFO(*value);
  REQUIRE(ep);
  return ep->port;
}

bool declares(const Container& c, int port) {
  for (int p : c.ports)
    if (p == port) return true;
  return false;
}

const Mount* mount_holding(const Container& c, const std::string& path) {
  const Mount* best = nullptr;
  for (const auto& m : c.mounts)
    if ((path == m.target || path.rfind(m.target + "/", 0) == 0) && (!best || m.target.size() > best->target.size()))
      best = &m;
  return best;
}

std::string parent_of(const std::string& path) { return std::filesystem::path(path).parent_path().string(); }

// The ports every server in these containers binds (--bind, --control).
std::set<int> bound_ports(const std::vector<Container>& all) {
  std::set<int> ports;
  for (const auto& c : all)
    for (const char* option : {"--bind", "--control"})
      if (const auto v = option_value(c.argv, option))
        if (const auto ep = tcp_endpoint(*v)) ports.insert(ep->port);
  return ports;
}

}  // namespace

TEST_CASE("compose and Kubernetes run the image the Dockerfile builds", "[deploy]") {
  const auto config = compose_config();
  auto all = compose_containers(config);
  for (auto& c : k8s_containers(kustomize_resources())) all.push_back(c);
  for (const auto& c : all) {
    INFO(c.where);
    CHECK(c.image == kImage);
  }
  const auto build = config["services"]["evosun"]["build"];
  REQUIRE(build);
  CHECK(std::filesystem::equivalent(build["context"].as<std::string>(), source_dir()));
  CHECK(build["dockerfile"].as<std::string>() == "deploy/Dockerfile");
  CHECK(dockerfile().stages().size() >= 2);  // a build stage and a small runtime stage
}

TEST_CASE("ports agree between the Dockerfile, compose and Kubernetes", "[deploy]") {
  const auto exposed = dockerfile().exposed_ports();
  const auto resources = kustomize_resources();
  for (const auto& all : {compose_containers(compose_config()), k8s_containers(resources)}) {
    CHECK(bound_ports(all) == exposed);  // every server port exposed, no stale EXPOSE
    for (const auto& c : all) {
      INFO(c.where);
      for (int p : c.ports) CHECK(exposed.count(p) == 1);
      for (const char* option : {"--bind", "--control"})
        if (option_value(c.argv, option)) CHECK(declares(c, bound_port(c, option)));
    }
  }
  // The Service in front of evosun forwards its farm port to the port evosun binds.
  const auto evosun = *find_container(k8s_containers(resources), "evosun");
  const int farm = bound_port(evosun, "--bind");
  const auto service = find_resource(resources, "Service", "evosun");
  REQUIRE(service);
  const auto deployment = find_resource(resources, "Deployment", "evosun");
  for (const auto& label : service["spec"]["selector"])
    CHECK(deployment["spec"]["template"]["metadata"]["labels"][label.first.as<std::string>()].as<std::string>("") ==
          label.second.as<std::string>());
  bool forwarded = false;
  for (const auto& p : service["spec"]["ports"]) {
    const auto target = p["targetPort"].as<std::string>();
    for (const auto& cp : deployment["spec"]["template"]["spec"]["containers"][0]["ports"])
      if ((cp["name"].as<std::string>("") == target || cp["containerPort"].as<std::string>() == target) &&
          cp["containerPort"].as<int>() == farm && p["port"].as<int>() == farm)
        forwarded = true;
  }
  CHECK(forwarded);
}

TEST_CASE("workers connect to where the server and their simulator listen", "[deploy]") {
  const auto compose = compose_containers(compose_config());
  const auto resources = kustomize_resources();
  const auto k8s = k8s_containers(resources);
  for (const auto* all : {&compose, &k8s}) {
    const bool in_compose = all == &compose;
    const auto* worker = find_container(*all, in_compose ? "worker" : "hinton");
    const auto* evosun = find_container(*all, "evosun");
    const auto* yars = find_container(*all, "yars");
    REQUIRE(worker);
    REQUIRE(evosun);
    REQUIRE(yars);
    INFO(worker->where);
    const auto server = tcp_endpoint(option_value(worker->argv, "--server").value_or(""));
    const auto sim = tcp_endpoint(option_value(worker->argv, "--sim").value_or(""));
    REQUIRE(server);
    REQUIRE(sim);
    CHECK(server->host == "evosun");  // the compose service, the Kubernetes Service
    CHECK(server->port == bound_port(*evosun, "--bind"));
    CHECK(sim->port == bound_port(*yars, "--bind"));
    const auto yars_host = tcp_endpoint(*option_value(yars->argv, "--bind"))->host;
    if (in_compose) {
      CHECK(sim->host == "yars");  // another container: yars must listen on every interface
      CHECK(yars_host == "0.0.0.0");
    } else {
      CHECK(yars->group == worker->group);  // the same pod: loopback
      CHECK((sim->host == "localhost" || sim->host == "127.0.0.1"));
      CHECK((yars_host == "127.0.0.1" || yars_host == "0.0.0.0"));
    }
  }
  CHECK(find_resource(resources, "Service", "evosun"));
}

TEST_CASE("evosun finds its experiment and run directory on the volumes mounted for them", "[deploy]") {
  const auto config = compose_config();
  const auto resources = kustomize_resources();
  const auto experiment = read_text(deploy_dir() / "config" / "experiment.yaml");
  CHECK(read_text(deploy_dir() / "k8s" / "experiment.yaml") == experiment);  // one experiment in both

  const auto compose = *find_container(compose_containers(config), "evosun");
  const auto config_file = option_value(compose.argv, "--config").value_or("");
  const auto* config_mount = mount_holding(compose, config_file);
  REQUIRE(config_mount);
  CHECK(std::filesystem::equivalent(config_mount->source, deploy_dir() / "config"));
  CHECK(
      std::filesystem::is_regular_file(deploy_dir() / "config" / config_file.substr(config_mount->target.size() + 1)));
  const auto* run_mount = mount_holding(compose, option_value(compose.argv, "--run-dir").value_or(""));
  REQUIRE(run_mount);
  CHECK(config["volumes"][run_mount->source]);  // a named volume, kept across `down`

  const auto k8s = *find_container(k8s_containers(resources), "evosun");
  const auto pod = find_resource(resources, "Deployment", "evosun")["spec"]["template"]["spec"];
  const auto volume = [&](const std::string& name) -> YAML::Node {
    for (const auto& v : pod["volumes"])
      if (v["name"].as<std::string>() == name) return v;
    return YAML::Node(YAML::NodeType::Null);
  };
  const auto k8s_config = option_value(k8s.argv, "--config").value_or("");
  const auto* cm_mount = mount_holding(k8s, k8s_config);
  REQUIRE(cm_mount);
  CHECK(cm_mount->target == parent_of(k8s_config));  // the whole directory: edits reach the pod
  const auto cm_name = volume(cm_mount->source)["configMap"]["name"].as<std::string>("");
  const auto cm = find_resource(resources, "ConfigMap", cm_name);
  REQUIRE(cm);
  CHECK(cm["data"][std::filesystem::path(k8s_config).filename().string()].as<std::string>("") == experiment);
  const auto* pvc_mount = mount_holding(k8s, option_value(k8s.argv, "--run-dir").value_or(""));
  REQUIRE(pvc_mount);
  const auto claim = volume(pvc_mount->source)["persistentVolumeClaim"]["claimName"].as<std::string>("");
  CHECK(find_resource(resources, "PersistentVolumeClaim", claim));
  // The key placeholder is mounted in every pod that will need keys.
  for (const auto& c : k8s_containers(resources))
    if (c.name == "evosun" || c.name == "hinton") {
      INFO(c.where);
      bool keys = false;
      for (const auto& m : c.mounts) keys = keys || m.source == "keys";
      CHECK(keys);
    }
}

TEST_CASE("the image holds every program and data file the command lines need", "[deploy]") {
  const auto d = dockerfile();
  std::set<std::string> installed;
  std::set<std::string> data;
  for (const auto& c : d.copies(d.last_stage())) {
    for (const auto& s : c.sources) {
      if (c.destination.rfind("/usr/local/bin", 0) == 0) installed.insert(std::filesystem::path(s).filename().string());
      if (c.destination.rfind("/usr/share/isee/", 0) == 0) {
        CHECK(c.destination == "/usr/share/isee/" + s);  // the source tree's layout, which ISEE_DATA_DIR expects
        CHECK(std::filesystem::exists(source_dir() / s));
        data.insert(s);
      }
    }
  }
  auto all = compose_containers(compose_config());
  for (auto& c : k8s_containers(kustomize_resources())) all.push_back(c);
  for (const auto& c : all) {
    INFO(c.where);
    CHECK(installed.count(c.argv.at(0)) == 1);
  }
  CHECK(installed.count("isee") == 1);    // isee status / isee ctl from inside a pod
  CHECK(installed.count("evosun") == 1);  // what isee-evosun execs
  CHECK(data == std::set<std::string>{"yars/robots", "experiments", "examples"});
  const auto env = d.env(d.last_stage());
  CHECK(std::find(env.begin(), env.end(), "ISEE_DATA_DIR=/usr/share/isee") != env.end());

  // Every start network of the deployed experiment is in the image's data directory.
  const auto experiment = YAML::LoadFile((deploy_dir() / "config" / "experiment.yaml").string());
  for (const auto& pop : experiment["populations"]) {
    if (!pop["start"]) continue;
    const auto start = pop["start"].as<std::string>();
    INFO("start network " << start);
    CHECK(std::filesystem::is_regular_file(source_dir() / start));
    bool shipped = false;
    for (const auto& dir : data) shipped = shipped || start.rfind(dir + "/", 0) == 0;
    CHECK(shipped);
  }

  // The runtime stage installs libraries only, the list the build stage derived from the binaries.
  for (const auto& ins : d.last_stage().instructions) {
    if (ins.keyword != "RUN") continue;
    for (const auto& a : ins.args) {
      INFO(a);
      CHECK(a.find("-dev") == std::string::npos);
      CHECK(a.find("install-deps") == std::string::npos);
    }
  }
}

TEST_CASE("the build stage gets every source directory the build configures", "[deploy]") {
  const auto d = dockerfile();
  std::set<std::string> copied;
  for (const auto& c : d.copies(d.stages().front()))
    for (const auto& s : c.sources) copied.insert(s);
  const auto cmake = read_text(source_dir() / "CMakeLists.txt");
  static const std::regex kSubdir(R"(add_subdirectory\(([A-Za-z0-9_-]+))");
  int checked = 0;
  for (std::sregex_iterator it(cmake.begin(), cmake.end(), kSubdir), end; it != end; ++it) {
    const auto dir = (*it)[1].str();
    INFO("add_subdirectory(" << dir << ")");
    CHECK(copied.count(dir) == 1);  // the tree is built whole: a missing directory fails the build
    ++checked;
  }
  CHECK(checked >= 5);
  CHECK(copied.count("CMakeLists.txt") == 1);
  // The build stage installs the -dev packages with the project's own script, minus test tools.
  const auto deps = read_text(source_dir() / "scripts" / "install-deps");
  CHECK_THAT(deps, Catch::Contains("ISEE_DEPS_BUILD_ONLY"));
  CHECK_THAT(deps, Catch::Contains("docker-compose"));
}

TEST_CASE("the README's cluster section names files and services that exist", "[deploy]") {
  const auto readme = read_text(source_dir() / "README.md");
  const auto begin = readme.find("\n## Run on a cluster\n");
  REQUIRE(begin != std::string::npos);
  const auto end = readme.find("\n## ", begin + 1);
  CHECK(end == readme.find("\n## Status\n"));  // right before Status
  const auto section = readme.substr(begin, end - begin);
  CHECK_THAT(section, Catch::Contains(std::string("docker build -f deploy/Dockerfile -t ") + kImage + " ."));
  CHECK_THAT(section, Catch::Contains("--scale worker="));
  CHECK_THAT(section, Catch::Contains("deployment/worker"));
  CHECK_THAT(section, Catch::Contains("kubectl apply -k deploy/k8s"));
  static const std::regex kDeployPath(R"(deploy/[A-Za-z0-9_.-]+(/[A-Za-z0-9_.-]+)*)");
  for (std::sregex_iterator it(section.begin(), section.end(), kDeployPath), stop; it != stop; ++it) {
    auto path = it->str();
    while (!path.empty() && path.back() == '.') path.pop_back();  // end of a sentence
    INFO(path);
    CHECK(std::filesystem::exists(source_dir() / path));
  }
}
