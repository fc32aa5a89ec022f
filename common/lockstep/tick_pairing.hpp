#pragma once
// Pairs two streams by tick number (the thermal monitor: ephemeris/state k with attitude/state k), bounded.
//
// Items wait in per-side maps until the other side's item of the same tick arrives; pairs come out in tick
// order. Each topic is delivered in order, so an item whose tick the other side has already passed will never
// be paired: the oldest unpaired item is dropped once the other side holds more than one later item, or one
// later by more than the horizon (a single later item may still be overtaken by a late one of the same
// side's predecessor tick). At most `capacity` unpaired items per side (the oldest are dropped). Items at or
// before the last paired tick are stale (a tick is processed once) and dropped. Every drop is counted.
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace gnc::lockstep {

struct TickPairingOptions {
  std::size_t capacity = 256;        // unpaired items per side
  std::uint64_t horizon_ticks = 200;  // 20 s at 10 Hz
};

struct TickPairingCounters {
  std::uint64_t paired = 0;
  std::uint64_t dropped_unpaired = 0;  // the other side had moved past them
  std::uint64_t dropped_overflow = 0;  // beyond capacity
  std::uint64_t dropped_stale = 0;     // at or before the last paired tick
  std::uint64_t ticks_skipped = 0;     // gaps in the paired tick sequence (samples missed)
};

template <class A, class B>
class TickPairing {
 public:
  struct Pair {
    std::uint64_t tick;
    std::uint64_t skipped_before;  // ticks missing between the previous pair (or the resume point) and this one
    A a;
    B b;
  };

  explicit TickPairing(const TickPairingOptions& options = {}) : options_(options) {
    if (options.capacity == 0) throw std::invalid_argument("tick pairing: capacity must be >= 1");
  }

  // Adds an item (replacing one of the same tick and side) and returns the pairs it completes, in tick order.
  std::vector<Pair> push_a(std::uint64_t tick, A item) { return push(a_, tick, std::move(item)); }
  std::vector<Pair> push_b(std::uint64_t tick, B item) { return push(b_, tick, std::move(item)); }

  // A restarted consumer continues after the last tick it processed: older items are stale, and the first
  // pair reports the ticks missed since then.
  void resume_after(std::uint64_t tick) {
    last_paired_ = tick;
    drop_stale(a_);
    drop_stale(b_);
  }

  std::optional<std::uint64_t> last_paired_tick() const { return last_paired_; }
  std::size_t pending_a() const { return a_.size(); }
  std::size_t pending_b() const { return b_.size(); }
  const TickPairingCounters& counters() const { return counters_; }

 private:
  template <class T>
  std::vector<Pair> push(std::map<std::uint64_t, T>& side, std::uint64_t tick, T item) {
    if (last_paired_ && tick <= *last_paired_) {
      ++counters_.dropped_stale;
      return {};
    }
    side.insert_or_assign(tick, std::move(item));
    while (side.size() > options_.capacity) {
      side.erase(side.begin());
      ++counters_.dropped_overflow;
    }
    return drain();
  }

  std::vector<Pair> drain() {
    std::vector<Pair> out;
    while (!a_.empty() && !b_.empty()) {
      const auto a = a_.begin();
      const auto b = b_.begin();
      if (a->first == b->first) {
        const std::uint64_t tick = a->first;
        const std::uint64_t skipped = last_paired_ ? tick - *last_paired_ - 1 : 0;
        counters_.ticks_skipped += skipped;
        ++counters_.paired;
        out.push_back({tick, skipped, std::move(a->second), std::move(b->second)});
        a_.erase(a);
        b_.erase(b);
        last_paired_ = tick;
      } else if (a->first < b->first) {
        if (!drop_passed(a_, a->first, b->first, b_.size())) break;
      } else {
        if (!drop_passed(b_, b->first, a->first, a_.size())) break;
      }
    }
    return out;
  }

  template <class T>
  void drop_stale(std::map<std::uint64_t, T>& side) {
    while (!side.empty() && side.begin()->first <= *last_paired_) {
      side.erase(side.begin());
      ++counters_.dropped_stale;
    }
  }

  // Drops the oldest item of `side` (tick `behind`) when the other side (oldest tick `ahead`) is past it for good.
  template <class T>
  bool drop_passed(std::map<std::uint64_t, T>& side, std::uint64_t behind, std::uint64_t ahead, std::size_t other_size) {
    if (!(ahead - behind > options_.horizon_ticks || other_size > 1)) return false;
    side.erase(side.begin());
    ++counters_.dropped_unpaired;
    return true;
  }

  TickPairingOptions options_;
  std::map<std::uint64_t, A> a_;
  std::map<std::uint64_t, B> b_;
  std::optional<std::uint64_t> last_paired_;
  TickPairingCounters counters_;
};

}  // namespace gnc::lockstep
