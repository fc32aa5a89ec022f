#pragma once
// Hands work from DDS listener threads to the service's single logic thread, so that service logic never
// runs concurrently with itself.
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>

namespace gnc::bus {

class EventQueue {
 public:
  void post(std::function<void()> work) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(work));
    }
    ready_.notify_one();
  }
  // Runs every queued item, waiting up to `timeout` for the first one. Returns how many ran.
  std::size_t run_for(std::chrono::milliseconds timeout) {
    std::deque<std::function<void()>> batch;
    {
      std::unique_lock lock(mutex_);
      ready_.wait_for(lock, timeout, [&] { return !queue_.empty(); });
      batch.swap(queue_);
    }
    for (auto& work : batch) work();
    return batch.size();
  }
  // Ends the current run_for() early from another thread (e.g. a solver worker that has a result to hand over,
  // picked up by the main loop after run_for returns).
  void wake() { post([] {}); }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> queue_;
};

}  // namespace gnc::bus
