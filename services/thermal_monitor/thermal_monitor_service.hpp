#pragma once
// gnc-thermal-monitor: the streaming SSV metrics (DESIGN §6) over the flown attitude, and the alarm lifecycle.
//
// Topics: in ephemeris/state (sun, sunlit), attitude/state (q_B_I, command id), plan/maneuver (predicted
// verdicts), ground/command (alarm acknowledgement); out thermal/status (every tick), thermal/alarm (on change),
// ground/ack, system/health.
#include <map>
#include <memory>
#include <set>
#include <string>

#include "bus/ack.hpp"
#include "bus/bus.hpp"
#include "bus/event_queue.hpp"
#include "bus/health.hpp"
#include "bus/service_log.hpp"
#include "config/iss_config.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"
#include "thermal/alarm_tracker.hpp"
#include "thermal/ssv_stream.hpp"

namespace gnc::services {

class ThermalMonitorService {
 public:
  ThermalMonitorService(bus::Bus& bus, const config::IssConfig& config);
  int run();

 private:
  void on_ephemeris(const gnc::EphemerisState& e);
  void on_attitude(const gnc::AttitudeState& a);
  void on_plan(const gnc::ManeuverPlan& p);
  void on_ground_command(const gnc::GroundCommand& c);
  void process_ready_ticks();
  void process(const gnc::EphemerisState& e, const gnc::AttitudeState& a);
  void publish(const thermal::Alarm& alarm, double t_s);
  void ack(const std::string& id, gnc::AckState state, const std::string& reason = "");

  bus::Bus& bus_;
  thermal::SsvThresholds thresholds_;
  bus::ServiceLog log_{"gnc-thermal-monitor"};
  bus::EventQueue events_;
  bus::HealthCounters counters_;
  std::unique_ptr<bus::HealthReporter> health_;
  std::unique_ptr<bus::Writer<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>> status_writer_;
  std::unique_ptr<bus::Writer<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>> alarm_writer_;
  std::unique_ptr<bus::AckPublisher> acks_;
  std::unique_ptr<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> ephemeris_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> attitude_reader_;
  std::unique_ptr<bus::Reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>> plan_reader_;
  std::unique_ptr<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>> ground_reader_;

  thermal::SsvMonitor monitor_;
  thermal::AlarmTracker alarms_;
  std::map<std::uint64_t, gnc::EphemerisState> ephemeris_by_tick_;
  std::map<std::uint64_t, gnc::AttitudeState> attitude_by_tick_;
  std::string maneuver_id_;
  bool have_context_ = false;
  double min_window_avg_ = -1.0;
  double t_now_ = 0.0;
  std::set<std::string> seen_commands_;
  std::uint64_t seq_ = 0, alarm_seq_ = 0;
};

}  // namespace gnc::services
