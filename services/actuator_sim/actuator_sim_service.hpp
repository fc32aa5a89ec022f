#pragma once
// gnc-actuator-sim (DESIGN §9): the DDS shell over spacecraft::ActuatorSimCore.
// On ephemeris/state k it first steps the dynamics t_{k-1} → t_k with the planner's command for tick k-1
// (waiting for it while the planner streams, so lockstep runs are deterministic), then publishes
// attitude/state for tick k.
//
// Topics: in ephemeris/state, attitude/command; out attitude/state, system/health.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bus/bus.hpp"
#include "bus/convert.hpp"
#include "bus/event_queue.hpp"
#include "bus/health.hpp"
#include "bus/service_log.hpp"
#include "config/iss_config.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "spacecraft/actuator_sim.hpp"

namespace gnc::services {

struct ActuatorSimServiceOptions {
  std::string initial_attitude = "+XVV";
  double command_wait_s = 2.0;  // wall time to wait for a streaming planner's command before stepping without it
};

class ActuatorSimService {
 public:
  ActuatorSimService(bus::Bus& bus, const config::IssConfig& config, const ActuatorSimServiceOptions& options);
  int run();

 private:
  void on_ephemeris(const gnc::EphemerisState& e);
  void on_command(const gnc::AttitudeCommand& c);
  void advance();  // processes pending ephemeris ticks whose command dependency is met
  void publish_state(std::uint64_t tick, const spacecraft::ActuatorTick& tick_result);

  bus::Bus& bus_;
  config::IssConfig config_;
  ActuatorSimServiceOptions options_;
  bus::ServiceLog log_{"gnc-actuator-sim"};
  bus::EventQueue events_;
  bus::HealthCounters counters_;
  std::unique_ptr<bus::HealthReporter> health_;
  std::unique_ptr<bus::Writer<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> state_writer_;
  std::unique_ptr<bus::Reader<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> ephemeris_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>> command_reader_;

  std::unique_ptr<spacecraft::ActuatorSimCore> core_;
  std::optional<ephem::EphemerisModel> model_;
  std::optional<gnc::EphemerisState> last_ephemeris_;        // tick the state is at
  std::map<std::uint64_t, gnc::EphemerisState> pending_;     // received, not yet processed
  std::optional<std::uint64_t> last_command_tick_;
  bool planner_streaming_ = false;
  int planner_alive_ = 0;
  std::map<double, std::string> command_ids_;                // command time → ground command id
  std::string active_command_id_;
  std::chrono::steady_clock::time_point waiting_since_{};
  bool waiting_ = false;
  std::string last_rejection_;
  std::uint64_t seq_ = 0;
};

}  // namespace gnc::services
