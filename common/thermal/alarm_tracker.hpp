#pragma once
// SSV alarm lifecycle (docs/design.md §6 item 4): RAISED (with kind, window, value, threshold, direction) → CLEARED
// when the condition ends → ACKNOWLEDGED by the operator. Alarms stay listed until acknowledged (latched),
// like Yamcs and COSMOS; an alarm acknowledged while still raised is done. Predicted alarms (from screening
// a plan before it flies) are kept apart from measured ones.
// Bounded: acknowledged alarms beyond the retention count are forgotten, oldest acknowledgement first (raised
// and cleared ones are always kept: the operator has not seen them yet; so is an acknowledged alarm whose
// condition is still open, outside the count), so a long run's memory stays flat.
#include <cstddef>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "math/rotation.hpp"
#include "thermal/ssv_thresholds.hpp"

namespace gnc::thermal {

enum class AlarmKind { kRate, kDwell };
enum class AlarmState { kRaised, kCleared, kAcknowledged };

struct Alarm {
  std::string id;
  AlarmKind kind = AlarmKind::kRate;
  AlarmState state = AlarmState::kRaised;
  bool predicted = false;
  std::string maneuver_id;
  double raised_t_s = 0.0;
  double cleared_t_s = -1.0;
  double acknowledged_t_s = -1.0;
  double window_start_t_s = 0.0;
  double window_end_t_s = 0.0;
  double value = 0.0;      // deg/min (rate: the lowest window average while raised) or min (dwell)
  double threshold = 0.0;
  math::Vec3 direction_B = math::Vec3::Zero();
  std::string message;
};

class AlarmTracker {
 public:
  static constexpr std::size_t kDefaultAcknowledgedRetention = 256;

  explicit AlarmTracker(const SsvThresholds& thresholds, std::size_t acknowledged_retention = kDefaultAcknowledgedRetention)
      : thresholds_(thresholds), acknowledged_retention_(acknowledged_retention) {}

  // A forward window that ended at t (defined: fully sunlit). Raises on the first violating window, updates
  // the worst value while violating, clears on the first passing or undefined window. Returns changed alarms.
  std::vector<Alarm> on_window(double t_s, double window_start_t_s, std::optional<double> avg_rate_deg_per_min,
                               const std::string& maneuver_id);
  // Cumulative dwell at t; raises once it reaches the limit (it only grows while a maneuver lasts).
  std::vector<Alarm> on_dwell(double t_s, double max_cone_dwell_min, const math::Vec3& direction_B,
                              const std::string& maneuver_id);
  // A new maneuver (or hold) starts: the accumulation restarts, so raised measured alarms of the previous one
  // are cleared.
  std::vector<Alarm> on_maneuver_change(double t_s);
  // Predicted verdict of a screened plan (rate and/or dwell).
  std::vector<Alarm> on_prediction(double t_s, const std::string& plan_id, bool rate_ssv, double min_avg_rate_deg_per_min,
                                   bool dwell_ssv, double max_cone_dwell_min);

  // Operator acknowledgement. Throws std::invalid_argument when the id is unknown or already acknowledged.
  Alarm acknowledge(const std::string& id, double t_s);
  std::vector<Alarm> acknowledge_all(double t_s);

  std::size_t active_count() const;  // raised or cleared, not yet acknowledged
  const std::map<std::string, Alarm>& alarms() const { return alarms_; }

  // What else carries over between calls (checkpoints): acknowledged ids oldest first (the pruning order), and
  // the measured alarms whose condition is still open (raised, possibly acknowledged meanwhile).
  const std::deque<std::string>& acknowledged_order() const { return acknowledged_; }
  const std::optional<std::string>& open_rate_id() const { return open_rate_; }
  const std::optional<std::string>& open_dwell_id() const { return open_dwell_; }
  const SsvThresholds& thresholds() const { return thresholds_; }
  std::size_t acknowledged_retention() const { return acknowledged_retention_; }

  // Replaces the whole state, e.g. from a checkpoint, then prunes to this tracker's retention. Throws
  // std::invalid_argument, with the tracker unchanged, when an alarm's key and id differ, the acknowledged
  // order is not exactly the acknowledged alarms, or an open id names no alarm (or the wrong kind).
  void restore(std::map<std::string, Alarm> alarms, std::deque<std::string> acknowledged_order,
               std::optional<std::string> open_rate_id, std::optional<std::string> open_dwell_id);

 private:
  Alarm& raise(AlarmKind kind, bool predicted, const std::string& id, const std::string& maneuver_id, double t_s);
  void prune_acknowledged();
  SsvThresholds thresholds_;
  std::size_t acknowledged_retention_;
  std::map<std::string, Alarm> alarms_;
  std::deque<std::string> acknowledged_;  // oldest acknowledgement first
  std::optional<std::string> open_rate_, open_dwell_;  // measured alarms currently raised
};

}  // namespace gnc::thermal
