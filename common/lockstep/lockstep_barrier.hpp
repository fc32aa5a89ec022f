#pragma once
// The clock master's lockstep rule (docs/design.md §3): tick k+1 is published only after the answers to tick k are in.
//
// Peers:
//   * required (the actuator sim: its attitude/state k carries the vehicle truth). Always waited for, alive or
//     not: a tick the vehicle never flew cannot be taken back, so only the caller's timeout moves the clock on
//     without it;
//   * optional (thermal monitor, planner): waited for only while alive and synced. A peer whose liveliness is
//     LOST is dropped at once (no timeout stall per tick), and so is one that is alive but let the clock time
//     out (silent: it costs one timeout, not one per tick); a peer that comes back is waited for again only
//     after it has answered one tick (it may still be restoring its state).
// A peer with a lag of L ticks must have answered tick k − L (none needed while k < L): it only observes, so the
// run stays deterministic while its hop leaves the critical path.
// A restarted clock master resumes after the last tick it published (never backwards); the answers to that
// tick went to its predecessor, so the first tick after resume_after() is not held back.
// A required peer that restarts while the clock waits for it resumes from the last tick it answered and needs
// the awaited tick again (the first delivery went to its predecessor): resend_due() says when to republish it.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gnc::lockstep {

enum class PeerRole { kRequired, kOptional };

struct LockstepCounters {
  std::uint64_t ticks_published = 0;
  std::uint64_t timeouts = 0;       // ticks published while a peer was still awaited (the clock moved on)
  std::uint64_t peers_dropped = 0;  // optional peers whose liveliness was LOST or that let the clock time out
  std::uint64_t resends = 0;        // ticks republished for a restarted required peer
};

class LockstepBarrier {
 public:
  using Clock = std::chrono::steady_clock;

  // Throws std::invalid_argument for an empty or duplicate name.
  void add_peer(const std::string& name, PeerRole role, std::uint64_t lag_ticks = 0);

  // A peer's sample for `tick`: its latest answered tick is the largest seen; it is synced from now on.
  // Throws std::invalid_argument for an unknown peer (as do the other per-peer calls).
  void on_answer(std::string_view name, std::uint64_t tick);
  // Liveliness of a peer's writer: alive_count 0 is LOST; alive_count_change > 0 is a (re)appearance.
  void on_liveliness(std::string_view name, int alive_count, int alive_count_change);

  // The clock published `tick` at `now`. A tick published while ready() is false counts as a timeout.
  // Throws std::invalid_argument when `tick` is not after the last published one.
  void published(std::uint64_t tick, Clock::time_point now);
  // A restarted clock master continues after `tick`, the last one its predecessor published. Throws
  // std::invalid_argument when that would go backwards.
  void resume_after(std::uint64_t tick);

  // May the next tick be published?
  bool ready() const;
  // Not ready, and the last tick went out more than `timeout` before `now`.
  bool timed_out(Clock::time_point now, Clock::duration timeout) const;
  bool timed_out(Clock::time_point now, double timeout_s) const;
  // A required peer (re)appeared after the last tick was published and has not answered it: republish that
  // tick (same number, same content), then call resent().
  bool resend_due() const;
  // The last tick went out again at `now`: the timeout restarts from here.
  void resent(Clock::time_point now);
  std::uint64_t next_tick() const { return last_published_ ? *last_published_ + 1 : 0; }
  std::optional<std::uint64_t> last_published() const { return last_published_; }
  // Waiting for a required peer whose liveliness is LOST: its supervisor is restarting it, and moving the clock on
  // would advance time the vehicle never flew, so the caller holds the clock instead of timing out.
  bool awaiting_lost_required_peer() const;
  // Names of the peers the barrier is waiting for, in the order they were added.
  std::vector<std::string> awaited_peers() const;
  // For the log, e.g. "tick 41: actuator silent (last answered 40, liveliness LOST); thermal ok; planner not
  // waited for (re-syncing)".
  std::string describe_wait() const;
  const LockstepCounters& counters() const { return counters_; }

 private:
  struct Peer {
    std::string name;
    PeerRole role;
    std::uint64_t lag_ticks;
    int alive = 0;
    bool synced = false;  // has answered a tick since it (re)appeared
    bool reappeared = false;  // liveliness came back since the last tick was (re)published
    std::optional<std::uint64_t> last_tick;
  };
  enum class Wait { kAnswered, kAwaited, kNotWaited };
  Peer& peer(std::string_view name);
  Wait wait_state(const Peer& p) const;

  std::vector<Peer> peers_;
  std::optional<std::uint64_t> last_published_;
  bool awaiting_answers_ = false;  // false before the first tick of this incarnation
  Clock::time_point published_at_{};
  LockstepCounters counters_;
};

}  // namespace gnc::lockstep
