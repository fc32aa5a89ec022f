#pragma once
// What the operator console shows (docs/console.md), built from bus samples: sim time and lockstep rate, each
// service's health and liveliness, the maneuver's progress and propellant, attitude against its reference, the SSV
// curves (decimated) with the plan's predicted curve ahead of them, alarms with severity, and the command history
// with every ack. The DDS shell (services/console) feeds it on its logic thread; wall times come in as arguments
// (any monotonic clock, seconds), so the model has no clock and no DDS, and a test drives it sample by sample.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "console/decimated_series.hpp"
#include "gnc_attitude.h"
#include "gnc_ephemeris.h"
#include "gnc_ground.h"
#include "gnc_health.h"
#include "gnc_plan.h"
#include "gnc_thermal.h"
#include "thermal/ssv_thresholds.hpp"

namespace gnc::console {

struct ModelLimits {
  double series_bin_s = 5.0;          // sim seconds per chart point at most...
  double series_max_wall_s = 0.25;    // ...and wall seconds per point at most
  std::size_t series_capacity = 20000;
  std::size_t predicted_points = 600; // the plan's predicted curve, resampled
  std::size_t commands = 200;         // newest kept in the history
  std::size_t alarms = 256;
};

// The plan's predicted SSV curve: its attitude samples seen against the sun of the moment the plan arrived (the sun
// moves ~1 deg/day in inertial space, 0.0007 deg/min against the 1.67 deg/min threshold: negligible over a maneuver).
struct PredictedPoint {
  double t_s = 0.0;
  double sun_rate_deg_per_min = 0.0;
  std::optional<double> window_avg_deg_per_min;  // the forward window ending at t_s
  bool sunlit = true;
};

class ConsoleModel {
 public:
  explicit ConsoleModel(thermal::SsvThresholds thresholds, ModelLimits limits = {});

  void on_ephemeris(const gnc::EphemerisState& s, double wall_s);
  void on_attitude(const gnc::AttitudeState& s);
  void on_attitude_command(const gnc::AttitudeCommand& c);
  void on_thermal(const gnc::ThermalStatus& s, double wall_s);
  void on_alarm(const gnc::SsvAlarm& a);
  void on_plan(const gnc::ManeuverPlan& p);
  // `sender`: the authenticated participant (empty on an insecure bus); the wall time as text for the table.
  void on_command(const gnc::GroundCommand& c, const std::string& sender, const std::string& wall_text);
  void on_ack(const gnc::CommandAck& a);
  // A health sample of the writer `writer_key` (a restarted service has a new writer), and that writer's liveliness.
  void on_health(const gnc::ServiceHealth& h, const std::string& writer_key, double wall_s);
  void on_health_writer_lost(const std::string& writer_key);
  void set_commanding(bool commanding, std::string why_not);
  // Closes a chart bin left open by a paused clock.
  void tick(double wall_s) { series_.flush_if_stale(wall_s); }

  // Everything but the series and the predicted curve (those go by reference: see below).
  nlohmann::json state(double wall_s) const;
  const DecimatedSeries& series() const { return series_; }
  // Bumps whenever the predicted curve changed (a new plan, or the first sun after a plan).
  std::uint64_t predicted_version() const { return predicted_version_; }
  nlohmann::json predicted() const;  // null when there is no plan

  static nlohmann::json to_json(const SeriesPoint& p);

 private:
  struct ServiceView {
    gnc::ServiceHealth last;
    std::string writer_key;
    bool alive = false;
    double wall_s = 0.0;
  };
  struct AckView {
    std::string service, state, reason;
    double t_s = 0.0;
  };
  struct CommandView {
    std::string id, kind, sender, summary, wall_text;
    std::optional<double> sent_t_s;
    std::vector<AckView> acks;
  };
  CommandView& command(const std::string& id);
  void compute_predicted();
  nlohmann::json maneuver_json() const;

  thermal::SsvThresholds thresholds_;
  ModelLimits limits_;
  std::optional<gnc::EphemerisState> ephemeris_;
  std::optional<gnc::AttitudeState> attitude_;
  std::optional<gnc::AttitudeCommand> reference_;
  std::optional<gnc::ThermalStatus> thermal_;
  DecimatedSeries series_;
  // Lockstep rate: ticks over at least a wall second.
  std::optional<std::pair<double, std::uint64_t>> rate_anchor_;
  std::optional<double> ticks_per_s_;
  std::map<std::string, ServiceView> services_;
  std::vector<std::string> alarm_order_;
  std::map<std::string, gnc::SsvAlarm> alarms_;
  std::vector<std::string> command_order_;
  std::map<std::string, CommandView> commands_;
  std::optional<gnc::ManeuverPlan> plan_;  // without its samples (kept in predicted_)
  std::vector<PredictedPoint> predicted_;
  std::vector<gnc::PlanSample> plan_samples_;
  std::optional<gnc::Vector3> plan_sun_I_;
  double predicted_min_avg_ = -1.0, predicted_max_dwell_ = 0.0;
  std::uint64_t predicted_version_ = 0;
  // Propellant on the vehicle when the plan's maneuver started (its use is the difference).
  std::optional<double> propellant_at_start_kg_;
  bool commanding_ = false;
  std::string why_not_ = "starting";
};

}  // namespace gnc::console
