// Ticks per second of the Aibo, measured side by side in one run: stepping yars::Episode in process
// against the same episodes driven over isee.sim (ZeroMQ tcp and ipc), with 1 episode per message
// and with a batch of many. Prints ratios to the in-process rate of as many episodes on one thread
// (the physics limit of the simulator's one thread); the goals (issue 16): >= 0.9 for 32 per
// message, >= 0.6 for 1 per message over TCP. The headline lines use the levers hinton uses
// (hinton::kDefaultInFlight messages in flight, each answered as soon as it is stepped); the lines
// below them switch one lever off or on:
//   lockstep          one message in flight: the client waits for each reply
//   2 in flight       two messages in flight (what hinton kept before it kept four)
//   server 2 threads  yars serve --threads 2 steps a message's episodes in parallel (its ratio is
//                     to one thread in process, so above 1 on two cores)
// Usage: bench_sim_transport [ticks] [batch]
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <thread>
#include <vector>

#include "common/host_steal.hpp"
#include "hinton/eval/evaluate.hpp"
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

// `episodes` episodes in messages of `per_message`, `in_flight` messages outstanding at a time
// (the next tick of a message goes out as soon as its reply is in).
double over_wire(const std::shared_ptr<const yars::RobotModel>& model, const std::string& bind, std::size_t per_message,
                 std::size_t in_flight, std::uint64_t ticks, unsigned server_threads = 1) {
  yars::wire::ServerOptions options;
  options.bind = bind;
  options.threads = server_threads;
  yars::wire::SimServer server(model, options);
  std::thread thread([&] { server.run(); });
  double rate = 0;
  {
    yars::wire::SimClient client(server.endpoint());
    const auto n = static_cast<std::size_t>(client.welcome().robot().motors_size());
    const std::size_t episodes = per_message * in_flight;
    pb::Request resets;
    for (std::size_t e = 0; e < episodes; ++e) {
      auto* r = resets.add_commands()->mutable_reset();
      r->set_episode_id(e);
      r->set_seed(e + 1);
    }
    client.call(resets);
    auto tick = [&](std::size_t group, std::uint64_t k) {
      pb::Request req;
      for (std::size_t e = group * per_message; e < (group + 1) * per_message; ++e) {
        auto* s = req.add_commands()->mutable_step();
        s->set_episode_id(e);
        s->set_step(k);
        const auto& m = gait(n, k, e);
        s->mutable_motors()->Assign(m.begin(), m.end());
      }
      return client.send(req);
    };
    std::vector<std::uint64_t> sent(in_flight);
    const auto t0 = Clock::now();
    for (std::size_t g = 0; g < in_flight; ++g) sent[g] = tick(g, 0);
    for (std::uint64_t k = 0; k < ticks; ++k)
      for (std::size_t g = 0; g < in_flight; ++g) {
        client.receive(sent[g]);
        if (k + 1 < ticks) sent[g] = tick(g, k + 1);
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
  const auto cpu_at_start = isee::read_cpu_times();
  auto model = yars::load_robot("aibo");
  for (std::uint64_t k = 0; k < ticks * 4; ++k)
    g_gait.push_back(yars::sine_gait_commands(*model, 0.008 * static_cast<double>(k)));
  const std::string ipc =
      "ipc://" + (std::filesystem::temp_directory_path() / ("bench-yars-" + std::to_string(::getpid()))).string();
  std::printf("%-44s %12s %8s\n", "mode", "ticks/s", "ratio");
  // Each ratio is the median of `rounds` pairs measured back to back (in process, then over the
  // wire), so a machine whose speed drifts during the run affects both sides of a pair alike.
  constexpr int rounds = 3;
  auto paired = [&](std::size_t episodes, std::uint64_t t, const std::function<double()>& wire) {
    std::vector<double> ratios, rates;
    for (int r = 0; r < rounds; ++r) {
      const double base = in_process(model, episodes, t);
      const double rate = wire();
      ratios.push_back(rate / base);
      rates.push_back(rate);
    }
    std::sort(ratios.begin(), ratios.end());
    std::sort(rates.begin(), rates.end());
    return std::pair{rates[rounds / 2], ratios[rounds / 2]};
  };
  auto line = [](const std::string& mode, std::pair<double, double> m) {
    std::printf("%-44s %12.0f %8.3f\n", mode.c_str(), m.first, m.second);
  };
  const std::string tcp = "tcp://127.0.0.1:*";
  for (std::size_t per : {std::size_t{1}, batch}) {
    const std::uint64_t t = per == 1 ? ticks * 4 : ticks;
    const std::string p = std::to_string(per) + " per message";
    const std::size_t k = hinton::kDefaultInFlight;
    line("tcp, " + p, paired(k * per, t, [&] { return over_wire(model, tcp, per, k, t); }));
    line("ipc, " + p, paired(k * per, t, [&] { return over_wire(model, ipc, per, k, t); }));
    line("  lever off: tcp, " + p + ", lockstep", paired(per, t, [&] { return over_wire(model, tcp, per, 1, t); }));
    line("  2 in flight: tcp, " + p, paired(2 * per, t, [&] { return over_wire(model, tcp, per, 2, t); }));
    line("  lever on: tcp, " + p + ", server 2 threads",
         paired(k * per, t, [&] { return over_wire(model, tcp, per, k, t, 2); }));
  }
  std::printf("real-time factor per core in process: %.0f x\n", in_process(model, 1, ticks) * 0.008);
  std::printf("%s\n", isee::steal_verdict(isee::steal_share(cpu_at_start, isee::read_cpu_times())).c_str());
  return 0;
}
