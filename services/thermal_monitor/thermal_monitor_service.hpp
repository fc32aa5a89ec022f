#pragma once
// gnc-thermal-monitor: the streaming SSV metrics over the flown attitude, and the alarm lifecycle.
// ephemeris/state k and attitude/state k are paired by lockstep::TickPairing. Alarms, the 20-min window and
// the dwell accumulators are checkpointed (on every alarm change and once a wall second), so a restarted
// monitor republishes its alarms, keeps them ackable by their old ids, and says "rebuilt" (with the number of
// ticks it never saw) when it continued across a gap.
//
// Topics: in ephemeris/state (sun, sunlit), attitude/state (q_B_I, command id), plan/maneuver (predicted
// verdicts), ground/command (alarm acknowledgement); out thermal/status (every tick), thermal/alarm (on change),
// ground/ack, system/health.
#include <chrono>
#include <memory>
#include <set>
#include <string>

#include "config/iss_config.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"
#include "lockstep/tick_pairing.hpp"
#include "runtime/service_runtime.hpp"
#include "thermal/alarm_tracker.hpp"
#include "thermal/ssv_stream.hpp"

namespace gnc::services {

class ThermalMonitorService {
 public:
  ThermalMonitorService(runtime::ServiceRuntime& rt, const config::IssConfig& config);
  int run();

 private:
  using Pairing = lockstep::TickPairing<gnc::EphemerisState, gnc::AttitudeState>;
  void on_pairs(const std::vector<Pairing::Pair>& pairs);
  void on_plan(const gnc::ManeuverPlan& p);
  void on_ground_command(const gnc::GroundCommand& c);
  void process(const gnc::EphemerisState& e, const gnc::AttitudeState& a);
  void publish(const thermal::Alarm& alarm, double t_s);
  void unregister_pruned_alarms();
  void save();
  void restore(const nlohmann::json& state);

  runtime::ServiceRuntime& rt_;
  config::IssConfig config_;
  thermal::SsvThresholds thresholds_;
  std::unique_ptr<bus::Writer<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>> status_writer_;
  std::unique_ptr<bus::Writer<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>> alarm_writer_;
  std::unique_ptr<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> ephemeris_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> attitude_reader_;
  std::unique_ptr<bus::Reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>> plan_reader_;

  Pairing pairing_;
  thermal::SsvMonitor monitor_;
  thermal::AlarmTracker alarms_;
  std::string maneuver_id_;
  bool have_context_ = false;
  bool rebuilt_ = false;
  std::uint64_t missed_ticks_ = 0;     // since the accumulation of the current maneuver started
  std::uint64_t last_tick_ = 0;
  double min_window_avg_ = -1.0;
  std::uint64_t seq_ = 0, alarm_seq_ = 0;
  std::set<std::string> alarms_on_bus_;  // alarm ids this writer has published and not unregistered
  bool dirty_ = false;
  std::chrono::steady_clock::time_point last_save_{};
};

}  // namespace gnc::services
