#pragma once
// SSV alarm lifecycle (docs/design.md §6 item 4): RAISED (with kind, severity, window, value, threshold, direction)
// → CLEARED with its reason → ACKNOWLEDGED by the operator. Alarms stay listed until acknowledged (latched), like
// Yamcs and COSMOS; an alarm acknowledged while still raised is done. Predicted alarms (from screening a plan
// before it flies) are kept apart from measured ones.
//
// Severity (docs/design.md §6.1): CRITICAL is a measured SSV (a sunlit 20-min window average below the threshold, or
// the cumulative cone dwell at the limit). WARNING is the early band: the window that will complete 10 min from now,
// projected with the current sun rate, averages below the threshold; or the dwell reached 75 % of its limit; or a
// plan's screening predicts an SSV. A WARNING that becomes CRITICAL is CLEARED as ESCALATED.
//
// One value per alarm: the worst of its condition so far (lowest average, longest dwell). The alarm is published
// again, same state, when that worst enters another reporting band (multiples of 0.05 deg/min, of 1 min), and its
// message always states the value it carries.
//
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
enum class AlarmSeverity { kWarning, kCritical };
// Why a raised alarm was cleared: the window stopped being sunlit, the rate (or its projection) recovered, the
// maneuver or hold it belonged to ended (the accumulation restarts), or a WARNING became a CRITICAL alarm.
enum class ClearReason { kNone, kEclipse, kRateRecovered, kManeuverEnded, kEscalated };

const char* severity_name(AlarmSeverity s);
const char* clear_reason_name(ClearReason r);

// The early band's parameters (docs/design.md §6.1).
inline constexpr double kRateWarningLookaheadMin = 10.0;  // the window completing this far ahead is projected
inline constexpr double kRateWarningClearFactor = 1.05;   // a projection this far above the threshold clears it
inline constexpr double kDwellWarningFraction = 0.75;     // of the dwell limit
inline constexpr double kRateReportStep = 0.05;           // deg/min: a worse worst is published again
inline constexpr double kDwellReportStep = 1.0;           // min

struct Alarm {
  std::string id;
  AlarmKind kind = AlarmKind::kRate;
  AlarmState state = AlarmState::kRaised;
  AlarmSeverity severity = AlarmSeverity::kCritical;
  ClearReason clear_reason = ClearReason::kNone;
  bool predicted = false;
  std::string maneuver_id;
  double raised_t_s = 0.0;
  double cleared_t_s = -1.0;
  double acknowledged_t_s = -1.0;
  double window_start_t_s = 0.0;  // rate: the worst window (or the projected one)
  double window_end_t_s = 0.0;
  double value = 0.0;      // the worst so far: deg/min (rate, lowest average) or min (dwell, longest)
  double threshold = 0.0;  // the SSV threshold the value is judged against
  math::Vec3 direction_B = math::Vec3::Zero();
  std::string message;
};

class AlarmTracker {
 public:
  static constexpr std::size_t kDefaultAcknowledgedRetention = 256;

  // The measured alarms whose condition is still open (raised, possibly acknowledged meanwhile), by kind.
  struct OpenAlarms {
    std::optional<std::string> rate, dwell, rate_warning, dwell_warning;
  };

  explicit AlarmTracker(const SsvThresholds& thresholds, std::size_t acknowledged_retention = kDefaultAcknowledgedRetention)
      : thresholds_(thresholds), acknowledged_retention_(acknowledged_retention) {}

  // A forward window that ended at t (defined: fully sunlit). Raises CRITICAL on the first violating window
  // (escalating an open rate WARNING), keeps the worst value while violating, clears on the first passing
  // (RATE_RECOVERED) or undefined (ECLIPSE) window. Returns the alarms to publish.
  std::vector<Alarm> on_window(double t_s, double window_start_t_s, std::optional<double> avg_rate_deg_per_min,
                               const std::string& maneuver_id);
  // The projected average of the window completing kRateWarningLookaheadMin from t (empty: that window is not
  // sunlit so far, or the accumulation is too young). Raises or clears the rate WARNING.
  std::vector<Alarm> on_projection(double t_s, std::optional<double> projected_avg_rate_deg_per_min, const std::string& maneuver_id);
  // Cumulative dwell at t: WARNING from kDwellWarningFraction of the limit, CRITICAL at the limit (it only grows
  // while a maneuver lasts).
  std::vector<Alarm> on_dwell(double t_s, double max_cone_dwell_min, const math::Vec3& direction_B,
                              const std::string& maneuver_id);
  // A new maneuver (or hold) starts: the accumulation restarts, so the open measured alarms of the previous one
  // are cleared (MANEUVER_ENDED).
  std::vector<Alarm> on_maneuver_change(double t_s);
  // Predicted verdict of a screened plan (rate and/or dwell): WARNING severity.
  std::vector<Alarm> on_prediction(double t_s, const std::string& plan_id, bool rate_ssv, double min_avg_rate_deg_per_min,
                                   bool dwell_ssv, double max_cone_dwell_min);

  // Operator acknowledgement. Throws std::invalid_argument when the id is unknown or already acknowledged.
  Alarm acknowledge(const std::string& id, double t_s);
  std::vector<Alarm> acknowledge_all(double t_s);

  std::size_t active_count() const;  // raised or cleared, not yet acknowledged
  const std::map<std::string, Alarm>& alarms() const { return alarms_; }

  // What else carries over between calls (checkpoints): acknowledged ids oldest first (the pruning order), and
  // the open measured alarms.
  const std::deque<std::string>& acknowledged_order() const { return acknowledged_; }
  const OpenAlarms& open() const { return open_; }
  const SsvThresholds& thresholds() const { return thresholds_; }
  std::size_t acknowledged_retention() const { return acknowledged_retention_; }

  // Replaces the whole state, e.g. from a checkpoint, then prunes to this tracker's retention. Throws
  // std::invalid_argument, with the tracker unchanged, when an alarm's key and id differ, the acknowledged
  // order is not exactly the acknowledged alarms, or an open id names no alarm (or one of the wrong kind or
  // severity).
  void restore(std::map<std::string, Alarm> alarms, std::deque<std::string> acknowledged_order, OpenAlarms open);

 private:
  Alarm& raise(AlarmKind kind, AlarmSeverity severity, bool predicted, const std::string& id, const std::string& maneuver_id,
               double t_s);
  std::string new_id(const char* prefix, const std::string& maneuver_id, double t_s) const;
  // Clears the alarm 'open' refers to (if raised) and forgets it as open; appends it to 'out' when it changed.
  void close(std::optional<std::string>& open, double t_s, ClearReason reason, std::vector<Alarm>& out);
  bool is_open(const std::string& id) const;
  void prune_acknowledged();
  SsvThresholds thresholds_;
  std::size_t acknowledged_retention_;
  std::map<std::string, Alarm> alarms_;
  std::deque<std::string> acknowledged_;  // oldest acknowledgement first
  OpenAlarms open_;
};

// The alarm's message, from its kind, severity and current value (kept in Alarm::message).
std::string describe(const Alarm& alarm);

}  // namespace gnc::thermal
