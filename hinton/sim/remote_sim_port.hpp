#pragma once
// RemoteSimPort: any simulator speaking isee.sim over ZeroMQ (yars serve, or your own). A batch is
// sent as few requests as the simulator's max_commands allows; start_step and finish_step keep
// batches in flight (SimClient::send and receive).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hinton/eval/sim_port.hpp"
#include "yars/wire/sim_client.hpp"

namespace hinton {

class RemoteSimPort final : public SimPort {
 public:
  explicit RemoteSimPort(const std::string& endpoint, std::chrono::milliseconds timeout = std::chrono::seconds(30),
                         const std::string& peer = "hinton", const isee::curve::ClientSecurity& security = {});

  const SimLayout& layout() const override { return layout_; }
  void reset(std::span<const SimReset> resets, std::span<SimObservation> out) override;
  void step(std::span<const SimStep> steps, std::span<SimObservation> out) override;
  void close(std::span<const std::uint64_t> episode_ids) override;
  std::uint64_t new_episode_id() override { return next_id_++; }
  bool overlaps() const override { return true; }
  std::uint64_t start_step(std::span<const SimStep> steps) override;
  void finish_step(std::uint64_t ticket, std::span<SimObservation> out) override;
  void set_interrupt(std::function<bool()> interrupted) { client_.set_interrupt(std::move(interrupted)); }

 private:
  yars::wire::SimClient client_;
  SimLayout layout_;
  std::size_t max_commands_;
  std::uint64_t next_id_ = 1;
  std::map<std::uint64_t, std::vector<std::pair<std::uint64_t, std::size_t>>> tickets_;  // -> (request id, steps)
  std::uint64_t next_ticket_ = 1;
};

}  // namespace hinton
