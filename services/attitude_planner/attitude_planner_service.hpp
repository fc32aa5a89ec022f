#pragma once
// gnc-attitude-planner: the DDS shell over maneuver::Executive. Answers the newest ephemeris/state tick with one
// attitude/command (hold or maneuver reference), takes maneuver/hold/abort ground commands through the full
// ground/ack lifecycle, and publishes each screened plan on plan/maneuver before it flies.
// A maneuver is COMPLETED only when the measured attitude (attitude/state) at its end is within the tolerance
// of the target; otherwise FAILED with the error. The accepted command, its plan and its phase are checkpointed
// on every change, so a restarted planner resumes streaming the plan at the current tick; if it cannot, it ends
// the maneuver FAILED(reason) and holds the measured attitude (never a slew back to the initial hold).
//
// Topics: in ephemeris/state, attitude/state, ground/command; out attitude/command, plan/maneuver, ground/ack,
// system/health.
#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bus/convert.hpp"
#include "config/iss_config.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "maneuver/executive.hpp"
#include "maneuver/optimal_planner.hpp"
#include "runtime/service_runtime.hpp"

namespace gnc::services {

struct AttitudePlannerOptions {
  std::string initial_hold = "+XVV";
  double completion_tolerance_deg = 0.5;  // measured end attitude vs target for COMPLETED
  maneuver::OptimalOptions optimal;       // OPM/TCOPM: solver, screening and start-time rules
};

class AttitudePlannerService {
 public:
  AttitudePlannerService(runtime::ServiceRuntime& rt, const config::IssConfig& config, const AttitudePlannerOptions& options);
  int run();

 private:
  void on_ephemeris(const gnc::EphemerisState& e);
  void on_attitude(const gnc::AttitudeState& a);
  void on_ground_command(const gnc::GroundCommand& c);
  void start(const gnc::EphemerisState& e);
  void handle(const gnc::GroundCommand& c);
  void handle_hold(const gnc::GroundCommand& c);
  void handle_abort(const gnc::GroundCommand& c);
  void handle_maneuver(const gnc::GroundCommand& c);
  void start_optimal(const maneuver::ResolvedRequest& r, bool start_is_now, bool accept_ssv);
  void finish_optimal();  // main loop: the worker's outcome, if any
  // Publishes and flies a screened plan, or REJECTS it when its screening predicts an SSV the command did not accept.
  void commit(maneuver::Plan plan, bool accept_ssv);
  void publish_plan(const maneuver::Plan& plan);
  void judge_completion();  // the pending end-of-maneuver verdict, once the measured attitude of its tick is in
  void fail_and_hold_measured(const std::string& id, const std::string& reason);
  void save();
  void restore(const nlohmann::json& state);

  runtime::ServiceRuntime& rt_;
  config::IssConfig config_;
  AttitudePlannerOptions options_;
  std::unique_ptr<bus::Writer<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>> command_writer_;
  std::unique_ptr<bus::Writer<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>> plan_writer_;
  std::unique_ptr<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> ephemeris_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> attitude_reader_;

  std::unique_ptr<maneuver::Executive> executive_;
  double dt_s_ = 0.1;
  bus::ScenarioGeometry scenario_;
  std::vector<gnc::GroundCommand> before_first_tick_;
  std::optional<std::uint64_t> last_tick_;
  std::optional<gnc::AttitudeCommand> last_command_;
  std::optional<gnc::AttitudeState> measured_;          // latest attitude/state
  std::optional<gnc::ManeuverPlan> published_plan_;     // republished by a restarted planner
  struct PendingVerdict {
    std::string id;
    std::uint64_t tick;
    math::Quat target_q_B_L;
  };
  std::optional<PendingVerdict> verdict_;
  bool planning_accepts_ssv_ = false;  // the command being solved accepted a predicted SSV (lost with a restart, like the solve)
  std::optional<std::pair<std::string, std::string>> pending_failure_;  // id, reason: acted on at the first measurement
  std::uint64_t seq_ = 0, plan_seq_ = 0;

  // OPM/TCOPM: solved off the logic thread in worker_ (declared last: destroyed, i.e. cancelled and joined, first).
  std::unique_ptr<maneuver::OptimalPlanner> optimal_;
  std::atomic<double> sim_now_{0.0};  // sim time for the worker
  maneuver::PlanningWorker worker_{[this] { rt_.wake(); }};
};

}  // namespace gnc::services
