#pragma once
// Serialises a service's logic: work arriving on DDS listener threads never runs concurrently with itself or with
// the service's main loop.
//
// Two dispatch modes:
// - kQueued: post() queues the work and wakes the main thread, which runs it in run_for(). One thread hand-off
//   (two context switches) per sample: fine for commands and for services whose handlers are slow (a solver).
// - kInline: post() runs the work at once on the posting DDS thread under the logic lock. The lockstep chain
//   (ephemeris -> actuator -> thermal -> ephemeris) uses it: a tick then costs one wake-up per hop instead of two,
//   which is what lets the graph run at thousands of ticks per second (bench/graph_rate). The main loop takes
//   the same lock with hold() around whatever it does between run_for() calls.
// GNC_EVENT_DISPATCH=queued|inline in the environment overrides a service's choice (for the benchmark).
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <functional>
#include <mutex>
#include <string_view>

namespace gnc::bus {

enum class Dispatch { kQueued, kInline };

// `preferred`, unless GNC_EVENT_DISPATCH names the other mode.
inline Dispatch dispatch_from_env(Dispatch preferred) {
  const char* v = std::getenv("GNC_EVENT_DISPATCH");
  if (!v) return preferred;
  const std::string_view mode(v);
  if (mode == "queued") return Dispatch::kQueued;
  if (mode == "inline") return Dispatch::kInline;
  return preferred;
}

class EventQueue {
 public:
  explicit EventQueue(Dispatch dispatch = Dispatch::kQueued) : dispatch_(dispatch) {}

  Dispatch dispatch() const { return dispatch_; }

  void post(std::function<void()> work) {
    if (dispatch_ == Dispatch::kInline) {
      std::lock_guard logic(logic_);
      work();
      return;
    }
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(work));
    }
    ready_.notify_one();
  }
  // Queued: runs every queued item, waiting up to `timeout` for the first one; returns how many ran.
  // Inline: nothing is queued; waits `timeout` (or until wake()) and returns 0.
  std::size_t run_for(std::chrono::milliseconds timeout) {
    std::deque<std::function<void()>> batch;
    {
      std::unique_lock lock(mutex_);
      if (dispatch_ == Dispatch::kInline) {
        ready_.wait_for(lock, timeout, [&] { return woken_; });
        woken_ = false;
        return 0;
      }
      ready_.wait_for(lock, timeout, [&] { return !queue_.empty(); });
      batch.swap(queue_);
    }
    std::lock_guard logic(logic_);
    for (auto& work : batch) work();
    return batch.size();
  }
  // The main loop's share of the logic lock (uncontended in queued mode). Never call post() while holding it
  // in inline mode from the same thread: the lock is not recursive.
  [[nodiscard]] std::unique_lock<std::mutex> hold() { return std::unique_lock(logic_); }
  // Ends the main loop's current run_for() early (inline mode; in queued mode post() does it).
  void wake() {
    {
      std::lock_guard lock(mutex_);
      woken_ = true;
    }
    ready_.notify_one();
  }

 private:
  const Dispatch dispatch_;
  std::mutex mutex_;
  std::mutex logic_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> queue_;
  bool woken_ = false;
};

}  // namespace gnc::bus
