// Ticks per second of the Aibo, measured side by side in one run: stepping yars::Episode in process
// against the same episodes driven over isee.sim (ZeroMQ tcp and ipc), with 1 episode per message
// and with a batch of many. Prints ratios to the in-process rate; the goal for a batched TCP
// connection is >= 0.9. Usage: bench_sim_transport [ticks] [batch]
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "yars/core/episode.hpp"
#include "yars/core/sine_gait.hpp"
#include "yars/load/robot_loader.hpp"
#include "yars/wire/sim_client.hpp"
#include "yars/wire/sim_server.hpp"

namespace pb = isee::sim::v1;
using Clock = std::chrono::steady_clock;

namespace {

// The documented trot (yars/core/sine_gait.hpp): it walks without falling, so every episode runs
// all ticks. Precomputed, so both sides pay the same for commands.
std::vector<std::vector<double>> g_gait;
const std::vector<double>& gait(std::size_t, std::uint64_t k, std::size_t) { return g_gait[k]; }

double in_process(const std::shared_ptr<const yars::RobotModel>& model, std::size_t episodes, std::uint64_t ticks) {
  const std::size_t n = yars::describe(*model).motors.size();
  std::vector<yars::Episode> eps;
  for (std::size_t e = 0; e < episodes; ++e) {
    yars::EpisodeSpec spec;
    spec.seed = e + 1;
    eps.emplace_back(model, spec);
  }
  const auto t0 = Clock::now();
  for (std::uint64_t k = 0; k < ticks; ++k)
    for (std::size_t e = 0; e < episodes; ++e) eps[e].step(gait(n, k, e));
  return static_cast<double>(ticks * episodes) / std::chrono::duration<double>(Clock::now() - t0).count();
}

double over_wire(const std::shared_ptr<const yars::RobotModel>& model, const std::string& bind, std::size_t episodes,
                 std::uint64_t ticks) {
  yars::wire::ServerOptions options;
  options.bind = bind;
  yars::wire::SimServer server(model, options);
  std::thread thread([&] { server.run(); });
  double rate = 0;
  {
    yars::wire::SimClient client(server.endpoint());
    const auto n = static_cast<std::size_t>(client.welcome().robot().motors_size());
    pb::Request resets;
    for (std::size_t e = 0; e < episodes; ++e) {
      auto* r = resets.add_commands()->mutable_reset();
      r->set_episode_id(e);
      r->set_seed(e + 1);
    }
    client.call(resets);
    const auto t0 = Clock::now();
    for (std::uint64_t k = 0; k < ticks; ++k) {
      pb::Request req;
      for (std::size_t e = 0; e < episodes; ++e) {
        auto* s = req.add_commands()->mutable_step();
        s->set_episode_id(e);
        s->set_step(k);
        const auto& m = gait(n, k, e);
        s->mutable_motors()->Assign(m.begin(), m.end());
      }
      client.call(req);
    }
    rate = static_cast<double>(ticks * episodes) / std::chrono::duration<double>(Clock::now() - t0).count();
  }
  server.stop();
  thread.join();
  return rate;
}

}  // namespace

int main(int argc, char** argv) {
  const std::uint64_t ticks = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 400;
  const std::size_t batch = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 32;
  auto model = yars::load_robot("aibo");
  for (std::uint64_t k = 0; k < ticks * 4; ++k)
    g_gait.push_back(yars::sine_gait_commands(*model, 0.008 * static_cast<double>(k)));
  const std::string ipc =
      "ipc://" + (std::filesystem::temp_directory_path() / ("bench-yars-" + std::to_string(::getpid()))).string();
  std::printf("%-34s %12s %8s\n", "mode", "ticks/s", "ratio");
  for (std::size_t episodes : {std::size_t{1}, batch}) {
    const std::uint64_t t = episodes == 1 ? ticks * 4 : ticks;
    const double base = in_process(model, episodes, t);
    const double tcp = over_wire(model, "tcp://127.0.0.1:*", episodes, t);
    const double unix_socket = over_wire(model, ipc, episodes, t);
    std::printf("%-34s %12.0f %8.3f\n", ("in process, " + std::to_string(episodes) + " episode(s)").c_str(), base, 1.0);
    std::printf("%-34s %12.0f %8.3f\n", ("tcp, " + std::to_string(episodes) + " per message").c_str(), tcp, tcp / base);
    std::printf("%-34s %12.0f %8.3f\n", ("ipc, " + std::to_string(episodes) + " per message").c_str(), unix_socket,
                unix_socket / base);
  }
  std::printf("real-time factor per core in process: %.0f x\n", in_process(model, 1, ticks) * 0.008);
  return 0;
}
