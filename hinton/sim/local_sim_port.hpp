#pragma once
// LocalSimPort: yars in process. Episodes of a batch step concurrently on `threads` threads; results
// are identical for any thread count (yars episodes share nothing).
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "hinton/eval/sim_port.hpp"
#include "yars/core/episode.hpp"
#include "yars/core/thread_pool.hpp"

namespace hinton {

class LocalSimPort final : public SimPort {
 public:
  LocalSimPort(std::shared_ptr<const yars::RobotModel> model, unsigned threads = 1);

  const SimLayout& layout() const override { return layout_; }
  void reset(std::span<const SimReset> resets, std::span<SimObservation> out) override;
  void step(std::span<const SimStep> steps, std::span<SimObservation> out) override;
  void close(std::span<const std::uint64_t> episode_ids) override;
  std::uint64_t new_episode_id() override { return next_id_++; }

  // Called after every reset and step for each episode of the batch that has one, in batch order,
  // on the calling thread: lets a viewer record what observations do not carry (body poses).
  using EpisodeObserver = std::function<void(std::uint64_t episode_id, const yars::Episode& episode)>;
  void set_observer(EpisodeObserver observer) { observer_ = std::move(observer); }

 private:
  std::shared_ptr<const yars::RobotModel> model_;
  SimLayout layout_;
  yars::ThreadPool pool_;
  std::map<std::uint64_t, std::unique_ptr<yars::Episode>> episodes_;
  std::uint64_t next_id_ = 1;
  EpisodeObserver observer_;
};

// In-process simulators of one robot, a port each, for the lanes of hinton::evaluate_in_lanes: each
// steps its episodes on the lane's own thread.
class LocalLanes {
 public:
  LocalLanes(const std::shared_ptr<const yars::RobotModel>& model, unsigned lanes);

  std::vector<SimPort*> ports() const;

 private:
  std::vector<std::unique_ptr<LocalSimPort>> ports_;
};

// yars::EpisodeSpec for a reset (shared with the remote port's encoder through the same fields).
yars::EpisodeSpec to_episode_spec(const SimReset& reset);

}  // namespace hinton
