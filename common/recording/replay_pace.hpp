#pragma once
// When a replayed message goes out (docs/recording.md, "Replay"): at its sim time scaled by the speed, measured from
// the first one, so a recording replays at the pace it was flown in sim time whatever wall pace the lockstep clock
// had. Messages without a finite sim time (a forged stamp) and messages behind the newest sim time seen (a
// restarted writer's history) go out at once, in recorded order. No clock here: the caller sleeps.
#include <cmath>
#include <optional>

namespace gnc::recording {

class ReplayPace {
 public:
  // speed: sim seconds per wall second (> 0); as_fast_as_possible: every message at once.
  ReplayPace(double speed, bool as_fast_as_possible) : speed_(speed), asap_(as_fast_as_possible) {}

  // Wall seconds after the replay's start at which the message stamped sim_time_s is due (0 = now).
  double due_wall_s(double sim_time_s) {
    if (asap_ || !std::isfinite(sim_time_s)) return 0.0;
    if (!first_) first_ = sim_time_s;
    if (newest_ && sim_time_s < *newest_) return 0.0;
    newest_ = sim_time_s;
    return (sim_time_s - *first_) / speed_;
  }

 private:
  double speed_;
  bool asap_;
  std::optional<double> first_, newest_;
};

}  // namespace gnc::recording
