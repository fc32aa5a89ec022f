#pragma once
// The requests gnc-rendezvous-planner has accepted and not yet answered, in arrival order, with how many times
// a computation of each was started. They are part of the checkpoint, so a planner killed while requests are
// queued or computing answers them after its restart instead of losing them (the request ids are remembered as
// seen, so the ground's durable request would otherwise never be served). A request whose computation was started
// `kMaxStarts` times without an answer is not tried again: the restarts it survived are the likely cause.
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "gnc_rendezvousPubSubTypes.h"

namespace gnc::services {

class HeldRequests {
 public:
  static constexpr int kMaxStarts = 3;

  struct Held {
    gnc::RendezvousRequest request;
    int starts = 0;  // computations started (and not answered, or it would not be held)
  };

  void add(const gnc::RendezvousRequest& r) { held_.push_back({r, 0}); }
  // Counts a computation of `id` started; false if `id` is not held.
  bool started(const std::string& id);
  // Drops `id` once it is answered; false if it was not held.
  bool answered(const std::string& id);
  const std::deque<Held>& all() const { return held_; }
  std::size_t size() const { return held_.size(); }

  // [{"request": {...every field...}, "starts": n}, ...], oldest first. Held requests passed admission, so every
  // text is UTF-8 and every number finite.
  nlohmann::json to_json() const;
  // Throws std::invalid_argument (naming the entry and field) for a malformed list.
  static HeldRequests from_json(const nlohmann::json& j);

 private:
  std::deque<Held> held_;
};

}  // namespace gnc::services
