#include "yars/core/thread_pool.hpp"

#include "yars/core/ode_thread.hpp"

namespace yars {

ThreadPool::ThreadPool(unsigned threads) {
  if (threads <= 1) return;
  workers_.reserve(threads);
  for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::parallel_for(std::size_t n, const std::function<void(std::size_t)>& job) {
  if (n == 0) return;
  if (workers_.empty() || n == 1) {
    ensure_ode_thread();
    for (std::size_t i = 0; i < n; ++i) job(i);
    return;
  }
  std::unique_lock lock(mutex_);
  job_ = &job;
  next_ = 0;
  count_ = n;
  finished_ = 0;
  ++batch_;
  wake_.notify_all();
  done_.wait(lock, [&] { return finished_ == count_; });
  job_ = nullptr;
}

void ThreadPool::work() {
  ensure_ode_thread();
  std::size_t seen = 0;
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || (batch_ != seen && job_ != nullptr && next_ < count_); });
    if (stop_) return;
    seen = batch_;
    while (job_ != nullptr && next_ < count_) {
      const std::size_t i = next_++;
      const auto* job = job_;
      lock.unlock();
      (*job)(i);
      lock.lock();
      if (++finished_ == count_) done_.notify_all();
    }
  }
}

}  // namespace yars
