// The operator endpoint of a running farm: status, pause/resume, reload from the edited
// experiment file (recorded, and applied from the next generation), stop.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <thread>
#include <zmq.hpp>

#include "evosun/wire/run_control.hpp"
#include "proto/farm.pb.h"
#include "tests/farm/farm_fixture.hpp"
#include "tests/wait_until.hpp"

using namespace farmtest;
namespace fs = std::filesystem;
namespace fpb = isee::farm::v1;

namespace {

const char* kExperiment = R"(robot: point
seed: 4
evaluation: {steps: 30, trials: 1}
populations:
  - name: point
    empty: {inputs: [x.sense], outputs: [v.cmd]}
    params: {target_size: 8, cost_neuron: 0, cost_synapse: 0}
)";

// The "generation" of a status reply.
std::uint64_t generation_of(const std::string& status_json) {
  const std::string key = "\"generation\": ";
  const auto at = status_json.find(key);
  REQUIRE(at != std::string::npos);
  return std::stoull(status_json.substr(at + key.size()));
}

fpb::ControlReply ask(const std::string& ep, fpb::ControlRequest::Command c,
                      const std::string& protocol = "isee.control") {
  zmq::context_t ctx;
  zmq::socket_t req(ctx, zmq::socket_type::req);
  req.set(zmq::sockopt::linger, 0);
  req.connect(ep);
  fpb::ControlRequest r;
  r.set_protocol(protocol);
  r.set_major(1);
  r.set_command(c);
  req.send(zmq::buffer(r.SerializeAsString()), zmq::send_flags::none);
  zmq::pollitem_t item{req.handle(), 0, ZMQ_POLLIN, 0};
  REQUIRE(zmq::poll(&item, 1, std::chrono::seconds(10)) == 1);
  zmq::message_t m;
  (void)req.recv(m, zmq::recv_flags::none);
  fpb::ControlReply reply;
  REQUIRE(reply.ParseFromArray(m.data(), static_cast<int>(m.size())));
  return reply;
}

}  // namespace

TEST_CASE("status, pause, reload and stop through the control endpoint", "[farm][control]") {
  const auto dir = fs::temp_directory_path() / ("isee-control-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "exp.yaml") << kExperiment; }
  evosun::NewRunArgs args;
  args.config = (dir / "exp.yaml").string();
  args.run_dir = (dir / "run").string();
  auto session = evosun::start_session(args);
  auto options = fast_options();
  options.run_id = session.store.record().run_id;
  evosun::FarmEvaluator farm(options, session.experiment.evaluation);
  std::atomic<int> interrupts{0};
  evosun::RunControl ctl("tcp://127.0.0.1:*", session, farm, interrupts);
  WorkerThread worker(farm.endpoint(), "w", 4);
  evosun::SessionHooks hooks;
  hooks.poll = [&] { ctl.poll(); };
  hooks.at_boundary = [&] { ctl.at_boundary(); };
  hooks.on_generation = [&](const evosun::RunProgress& p) { ctl.on_generation(p); };
  std::thread run([&] { evosun::drive_session(session, farm, interrupts, "test", hooks); });

  const auto endpoint = ctl.endpoint();
  CHECK_FALSE(ask(endpoint, fpb::ControlRequest::STATUS, "isee.sim").ok());  // wrong protocol named
  const auto status = ask(endpoint, fpb::ControlRequest::STATUS);
  REQUIRE(status.ok());
  CHECK_THAT(status.status_json(), Catch::Contains("\"run_id\": \"run-seed4\"") && Catch::Contains("\"workers\": ["));

  // The reply comes once the run's control poll has acted on the request: no waiting needed.
  CHECK(ask(endpoint, fpb::ControlRequest::PAUSE).ok());
  const auto paused = ask(endpoint, fpb::ControlRequest::STATUS).status_json();
  CHECK_THAT(paused, Catch::Contains("\"paused\": true"));
  // Edit the file and reload: the new fitness applies from the next generation and is recorded.
  {
    std::string text = kExperiment;
    text.replace(text.find("trials: 1}"), 10, "trials: 1, fitness: [{kind: final, channel: x}]}");
    std::ofstream(dir / "exp.yaml") << text;
  }
  CHECK(ask(endpoint, fpb::ControlRequest::RELOAD).ok());
  const auto resumed_at = generation_of(ask(endpoint, fpb::ControlRequest::STATUS).status_json());
  CHECK(ask(endpoint, fpb::ControlRequest::RESUME).ok());
  // The reload takes effect at the next generation boundary: wait for one to pass.
  CHECK(testwait::wait_until(
      [&] { return generation_of(ask(endpoint, fpb::ControlRequest::STATUS).status_json()) > resumed_at + 1; },
      std::chrono::seconds(120)));
  CHECK(ask(endpoint, fpb::ControlRequest::STOP).ok());
  run.join();

  CHECK(session.experiment.evaluation.terms.size() == 1);
  CHECK(session.experiment.evaluation.terms[0].kind == hinton::TermKind::Final);
  CHECK(session.evolution->generation() > 0);  // no budget: it ran until the stop
  CHECK_THAT(session.store.record().experiment_yaml, Catch::Contains("kind: final"));  // a resume keeps it
  fs::remove_all(dir);
}
