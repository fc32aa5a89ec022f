#pragma once
// Hands work from DDS listener threads to the service's single logic thread, so that service logic never
// runs concurrently with itself. Bounded: a logic loop that falls behind must not turn a reader's QoS depth
// into unbounded memory, so work beyond the capacity is refused and counted (the service reports the count
// on system/health and logs the first refusal).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>

namespace gnc::runtime {

class EventQueue {
 public:
  explicit EventQueue(std::size_t capacity = 8192) : capacity_(capacity) {}

  // Queues `work`; false (and counted as dropped) when the queue is full.
  bool post(std::function<void()> work) {
    {
      std::lock_guard lock(mutex_);
      if (queue_.size() >= capacity_) {
        dropped_.fetch_add(1);
        return false;
      }
      queue_.push_back(std::move(work));
    }
    ready_.notify_one();
    return true;
  }
  // Runs every queued item (at most `max_items`, the oldest first), waiting up to `timeout` for the first one.
  // Returns how many ran.
  std::size_t run_for(std::chrono::milliseconds timeout, std::size_t max_items = SIZE_MAX) {
    std::deque<std::function<void()>> batch;
    {
      std::unique_lock lock(mutex_);
      ready_.wait_for(lock, timeout, [&] { return !queue_.empty() || woken_; });
      if (queue_.size() <= max_items) {
        batch.swap(queue_);
      } else {
        for (std::size_t i = 0; i < max_items; ++i) {
          batch.push_back(std::move(queue_.front()));
          queue_.pop_front();
        }
      }
      woken_ = false;
    }
    for (auto& work : batch) work();
    return batch.size();
  }
  // Ends the current run_for() early from another thread (e.g. a solver worker that has a result to hand over,
  // picked up by the main loop after run_for returns). Never refused, never queued.
  void wake() {
    {
      std::lock_guard lock(mutex_);
      woken_ = true;
    }
    ready_.notify_one();
  }
  std::uint64_t dropped() const { return dropped_.load(); }
  std::size_t capacity() const { return capacity_; }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> queue_;
  bool woken_ = false;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace gnc::runtime
