#pragma once
// gnc-attitude-planner: the DDS shell over maneuver::Executive (DESIGN §8, §11). Answers every
// ephemeris/state tick with one attitude/command (hold or maneuver reference), takes maneuver/hold/abort
// ground commands through the full ground/ack lifecycle, and publishes each screened plan on plan/maneuver
// before it flies.
//
// Topics: in ephemeris/state, ground/command; out attitude/command, plan/maneuver, ground/ack, system/health.
#include <atomic>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bus/ack.hpp"
#include "bus/bus.hpp"
#include "bus/convert.hpp"
#include "bus/event_queue.hpp"
#include "bus/health.hpp"
#include "bus/service_log.hpp"
#include "config/iss_config.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "maneuver/executive.hpp"
#include "maneuver/optimal_planner.hpp"

namespace gnc::services {

struct AttitudePlannerOptions {
  std::string initial_hold = "+XVV";
  maneuver::OptimalOptions optimal;  // OPM/TCOPM: solver, screening and start-time rules
};

class AttitudePlannerService {
 public:
  AttitudePlannerService(bus::Bus& bus, const config::IssConfig& config, const AttitudePlannerOptions& options);
  int run();

 private:
  void on_ephemeris(const gnc::EphemerisState& e);
  void on_ground_command(const gnc::GroundCommand& c);
  void handle(const gnc::GroundCommand& c);
  void handle_maneuver(const gnc::GroundCommand& c);
  void start_optimal(const maneuver::ResolvedRequest& r, bool start_is_now);
  void finish_optimal();  // main loop: the worker's outcome, if any
  void ack(const std::string& id, gnc::AckState state, const std::string& reason = "");
  void publish_plan(const maneuver::Plan& plan);

  bus::Bus& bus_;
  config::IssConfig config_;
  AttitudePlannerOptions options_;
  bus::ServiceLog log_{"gnc-attitude-planner"};
  bus::EventQueue events_;
  bus::HealthCounters counters_;
  std::unique_ptr<bus::HealthReporter> health_;
  std::unique_ptr<bus::Writer<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>> command_writer_;
  std::unique_ptr<bus::Writer<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>> plan_writer_;
  std::unique_ptr<bus::AckPublisher> acks_;
  std::unique_ptr<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> ephemeris_reader_;
  std::unique_ptr<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>> ground_reader_;

  std::unique_ptr<maneuver::Executive> executive_;
  double t_now_ = 0.0;
  double dt_s_ = 0.1;
  bus::ScenarioGeometry scenario_;
  std::vector<gnc::GroundCommand> before_first_tick_;
  std::set<std::string> seen_commands_;
  std::uint64_t seq_ = 0, plan_seq_ = 0;

  // OPM/TCOPM: solved off the logic lock in worker_ (declared last: destroyed, i.e. cancelled and joined, first).
  std::unique_ptr<maneuver::OptimalPlanner> optimal_;
  std::atomic<double> sim_now_{0.0};  // t_now_ for the worker
  maneuver::PlanningWorker worker_{[this] { events_.wake(); }};
};

}  // namespace gnc::services
