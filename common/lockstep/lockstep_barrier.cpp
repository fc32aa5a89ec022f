#include "lockstep/lockstep_barrier.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace gnc::lockstep {

void LockstepBarrier::add_peer(const std::string& name, PeerRole role, std::uint64_t lag_ticks) {
  if (name.empty()) throw std::invalid_argument("lockstep: peer name is empty");
  if (std::any_of(peers_.begin(), peers_.end(), [&](const Peer& p) { return p.name == name; }))
    throw std::invalid_argument("lockstep: peer '" + name + "' added twice");
  peers_.push_back({name, role, lag_ticks, 0, false, false, std::nullopt});
}

LockstepBarrier::Peer& LockstepBarrier::peer(std::string_view name) {
  const auto it = std::find_if(peers_.begin(), peers_.end(), [&](const Peer& p) { return p.name == name; });
  if (it == peers_.end()) throw std::invalid_argument("lockstep: unknown peer '" + std::string(name) + "'");
  return *it;
}

void LockstepBarrier::on_answer(std::string_view name, std::uint64_t tick) {
  Peer& p = peer(name);
  p.last_tick = p.last_tick ? std::max(*p.last_tick, tick) : tick;
  p.synced = true;
}

void LockstepBarrier::on_liveliness(std::string_view name, int alive_count, int alive_count_change) {
  Peer& p = peer(name);
  if (alive_count <= 0 && p.alive > 0 && p.role == PeerRole::kOptional) ++counters_.peers_dropped;
  p.alive = std::max(0, alive_count);
  if (alive_count_change > 0) {
    p.synced = false;  // a (re)started peer must answer once first
    p.reappeared = true;
  }
}

void LockstepBarrier::published(std::uint64_t tick, Clock::time_point now) {
  if (last_published_ && tick <= *last_published_)
    throw std::invalid_argument("lockstep: tick " + std::to_string(tick) + " is not after the last published tick " +
                                std::to_string(*last_published_));
  if (!ready()) {
    ++counters_.timeouts;
    // An optional peer that let the clock time out is dropped like a lost one until it answers again: alive but
    // silent (a stalled input, a reader that stopped receiving), it must cost one timeout, not one per tick.
    for (Peer& p : peers_)
      if (p.role == PeerRole::kOptional && wait_state(p) == Wait::kAwaited) {
        p.synced = false;
        ++counters_.peers_dropped;
      }
  }
  last_published_ = tick;
  awaiting_answers_ = true;
  published_at_ = now;
  for (Peer& p : peers_) p.reappeared = false;
  ++counters_.ticks_published;
}

bool LockstepBarrier::resend_due() const {
  return awaiting_answers_ && std::any_of(peers_.begin(), peers_.end(), [&](const Peer& p) {
           return p.role == PeerRole::kRequired && p.reappeared && wait_state(p) == Wait::kAwaited;
         });
}

void LockstepBarrier::resent(Clock::time_point now) {
  if (!last_published_) throw std::invalid_argument("lockstep: nothing published to resend");
  published_at_ = now;
  for (Peer& p : peers_) p.reappeared = false;
  ++counters_.resends;
}

void LockstepBarrier::resume_after(std::uint64_t tick) {
  if (last_published_ && tick < *last_published_)
    throw std::invalid_argument("lockstep: cannot resume after tick " + std::to_string(tick) + ", tick " +
                                std::to_string(*last_published_) + " was already published");
  last_published_ = tick;
  awaiting_answers_ = false;
}

LockstepBarrier::Wait LockstepBarrier::wait_state(const Peer& p) const {
  const std::uint64_t k = *last_published_;
  if (p.role == PeerRole::kOptional && (p.alive == 0 || !p.synced)) return Wait::kNotWaited;
  if (k < p.lag_ticks) return Wait::kAnswered;
  const std::uint64_t needed = k - p.lag_ticks;
  return p.last_tick && *p.last_tick >= needed ? Wait::kAnswered : Wait::kAwaited;
}

bool LockstepBarrier::ready() const {
  if (!awaiting_answers_) return true;
  return std::none_of(peers_.begin(), peers_.end(), [&](const Peer& p) { return wait_state(p) == Wait::kAwaited; });
}

bool LockstepBarrier::timed_out(Clock::time_point now, Clock::duration timeout) const {
  return !ready() && now - published_at_ > timeout;
}

bool LockstepBarrier::timed_out(Clock::time_point now, double timeout_s) const {
  return timed_out(now, std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s)));
}

bool LockstepBarrier::awaiting_lost_required_peer() const {
  if (!awaiting_answers_) return false;
  return std::any_of(peers_.begin(), peers_.end(),
                     [&](const Peer& p) { return p.role == PeerRole::kRequired && p.alive == 0 && wait_state(p) == Wait::kAwaited; });
}

std::vector<std::string> LockstepBarrier::awaited_peers() const {
  std::vector<std::string> out;
  if (!awaiting_answers_) return out;
  for (const Peer& p : peers_)
    if (wait_state(p) == Wait::kAwaited) out.push_back(p.name);
  return out;
}

std::string LockstepBarrier::describe_wait() const {
  std::ostringstream s;
  if (!last_published_) return "no tick published yet";
  s << "tick " << *last_published_ << ":";
  if (!awaiting_answers_) {
    s << " resumed, not waiting";
    return s.str();
  }
  const char* sep = " ";
  for (const Peer& p : peers_) {
    s << sep << p.name;
    sep = "; ";
    switch (wait_state(p)) {
      case Wait::kAnswered:
        s << " ok";
        break;
      case Wait::kNotWaited:
        s << " not waited for (" << (p.alive == 0 ? "liveliness LOST" : "re-syncing") << ")";
        break;
      case Wait::kAwaited:
        s << " silent (";
        if (p.last_tick) s << "last answered " << *p.last_tick; else s << "never answered";
        if (p.lag_ticks > 0) s << ", lag " << p.lag_ticks;
        if (p.alive == 0) s << ", liveliness LOST";
        s << ")";
        break;
    }
  }
  return s.str();
}

}  // namespace gnc::lockstep
