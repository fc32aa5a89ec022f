#pragma once
// gnc-actuator-sim: the DDS shell over spacecraft::ActuatorSimCore.
// On ephemeris/state k it first steps the dynamics t_{k-1} → t_k with the planner's command for tick k-1
// (waiting for it while the planner streams, so lockstep runs are deterministic), checkpoints the vehicle
// truth, then publishes attitude/state for tick k. A re-sent tick it has already answered (a late-joining
// reader's history after a restart of either side) is answered again with the same state.
// A restarted sim resumes from its checkpoint: the state of the last tick it answered.
//
// Topics: in ephemeris/state, attitude/command; out attitude/state, system/health.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bus/convert.hpp"
#include "config/iss_config.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "runtime/service_runtime.hpp"
#include "spacecraft/actuator_sim.hpp"

namespace gnc::services {

struct ActuatorSimServiceOptions {
  std::string initial_attitude = "+XVV";
  double command_wait_s = 2.0;  // wall time to wait for a streaming planner's command before stepping without it
};

class ActuatorSimService {
 public:
  ActuatorSimService(runtime::ServiceRuntime& rt, const config::IssConfig& config, const ActuatorSimServiceOptions& options);
  int run();

 private:
  void on_ephemeris(const gnc::EphemerisState& e);
  void on_command(const gnc::AttitudeCommand& c);
  void remember_command_id(double t_s, const std::string& id);
  void on_planner_liveliness(const bus::LivelinessChange& c);
  void advance();  // processes pending ephemeris ticks whose command dependency is met
  void start_at(const gnc::EphemerisState& e);
  void answer(std::uint64_t tick, const spacecraft::ActuatorTick& tick_result);
  void restore(const nlohmann::json& state);
  nlohmann::json snapshot() const;

  runtime::ServiceRuntime& rt_;
  config::IssConfig config_;
  ActuatorSimServiceOptions options_;
  std::unique_ptr<bus::Writer<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> state_writer_;
  std::unique_ptr<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> ephemeris_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>> command_reader_;

  std::unique_ptr<spacecraft::ActuatorSimCore> core_;
  std::optional<ephem::EphemerisModel> model_;
  std::optional<gnc::EphemerisState> last_ephemeris_;        // tick the state is at
  std::optional<gnc::AttitudeState> last_answer_;            // attitude/state published for that tick
  std::map<std::uint64_t, gnc::EphemerisState> pending_;     // received, not yet processed
  std::optional<std::uint64_t> last_command_tick_;
  // A planner is expected to stream one command per tick until it says otherwise or is LOST; before its first
  // liveliness report, a matched attitude/command writer counts as present. Waiting for it from the very first
  // tick is what keeps a pipelined lockstep run identical to a strict one (docs/architecture.md, lockstep).
  bool planner_streaming_ = true;
  int planner_alive_ = -1;  // alive writers of attitude/command; -1: no liveliness report yet
  bool planner_present() const;
  std::map<double, std::string> command_ids_;                // command time where the ground command id changes → that id (last 64 changes)
  std::string active_command_id_;
  std::chrono::steady_clock::time_point waiting_since_{};
  bool waiting_ = false;
  std::string last_rejection_;
  std::uint64_t seq_ = 0;
};

}  // namespace gnc::services
