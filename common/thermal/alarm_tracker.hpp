#pragma once
// SSV alarm lifecycle (DESIGN §6 item 4): RAISED (with kind, window, value, threshold, direction) → CLEARED
// when the condition ends → ACKNOWLEDGED by the operator. Alarms stay listed until acknowledged (latched),
// like Yamcs and COSMOS; an alarm acknowledged while still raised is done. Predicted alarms (from screening
// a plan before it flies) are kept apart from measured ones.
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
  explicit AlarmTracker(const SsvThresholds& thresholds) : thresholds_(thresholds) {}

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

 private:
  Alarm& raise(AlarmKind kind, bool predicted, const std::string& id, const std::string& maneuver_id, double t_s);
  SsvThresholds thresholds_;
  std::map<std::string, Alarm> alarms_;
  std::optional<std::string> open_rate_, open_dwell_;  // measured alarms currently raised
};

}  // namespace gnc::thermal
