#pragma once
// A fixed pool of threads that runs the jobs of one batch in parallel (parallel_for) and returns
// when all are done. Each pool thread is prepared for ODE once (yars::ensure_ode_thread).
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace yars {

class ThreadPool {
 public:
  // threads <= 1 runs every job on the calling thread.
  explicit ThreadPool(unsigned threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(workers_.size()); }

  // Runs job(i) for i in [0, n); blocks until all have finished. Jobs must not throw.
  void parallel_for(std::size_t n, const std::function<void(std::size_t)>& job);

 private:
  void work();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t next_ = 0;
  std::size_t count_ = 0;
  std::size_t finished_ = 0;
  std::size_t batch_ = 0;  // generation counter, so sleeping threads see each new batch once
  bool stop_ = false;
};

}  // namespace yars
