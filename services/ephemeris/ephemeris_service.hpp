#pragma once
// gnc-ephemeris: the clock master (DESIGN §3, §7). Publishes ephemeris/state once per control tick.
// Lockstep (time scale 0): tick k+1 goes out only after attitude/state for tick k has arrived, and the
// thermal monitor's status and the planner's command for tick k when those services are alive.
//
// Topics: out ephemeris/state, ground/ack, system/health; in attitude/state, thermal/status,
// attitude/command (lockstep bookkeeping), ground/command (time-scale).
#include <chrono>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "bus/ack.hpp"
#include "bus/bus.hpp"
#include "bus/convert.hpp"
#include "bus/event_queue.hpp"
#include "bus/health.hpp"
#include "bus/service_log.hpp"
#include "config/iss_config.hpp"
#include "ephemeris/ephemeris_model.hpp"
#include "gnc_attitude.h"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemeris.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_ground.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_thermal.h"
#include "gnc_thermalPubSubTypes.h"

namespace gnc::services {

struct EphemerisOptions {
  double time_scale = 0.0;         // 0 lockstep, 1 real time, S accelerated
  double rate_hz = 10.0;
  std::optional<double> beta_deg;  // synthetic geometry (orbit noon at t = 0) instead of the dated one
  int wait_for_readers = 3;        // ephemeris/state subscribers to wait for before tick 0
  double start_timeout_s = 60.0;
  double lockstep_timeout_s = 3.0; // a silent peer is waited for this long, then the clock moves on
  double duration_s = 0.0;         // stop ticking after this sim time (0: never)
  // Lockstep: tick k+1 needs thermal/status k - lag. 0 is DESIGN §3. The monitor only observes (nothing it
  // publishes feeds the dynamics), so a lag of 1 keeps every run deterministic and the monitor at most one tick
  // behind, while taking its hop off the clock's critical path (bench/graph_rate).
  int thermal_lag_ticks = 0;
};

// Which peers the lockstep clock waits for, and whether each has caught up with the current tick.
struct LockstepPeer {
  int alive = 0;                    // writers alive (liveliness)
  bool synced = false;              // has answered a tick since it (re)appeared
  std::optional<std::uint64_t> last_tick;
  bool answered(std::uint64_t tick) const { return last_tick && *last_tick >= tick; }
};

class EphemerisService {
 public:
  EphemerisService(bus::Bus& bus, const config::IssConfig& config, const EphemerisOptions& options);
  int run();

 private:
  void on_ground_command(const gnc::GroundCommand& command);
  void ack(const std::string& id, gnc::AckState state, const std::string& reason = "");
  bool lockstep_ready() const;
  bool finished() const;
  void on_answer(LockstepPeer& peer, std::uint64_t tick);  // a peer's sample for `tick`; may publish the next tick
  void publish_tick();

  bus::Bus& bus_;
  EphemerisOptions options_;
  bus::ScenarioGeometry scenario_;
  ephem::EphemerisModel model_;
  bus::ServiceLog log_{"gnc-ephemeris"};
  bus::EventQueue events_;
  bus::HealthCounters counters_;
  std::unique_ptr<bus::HealthReporter> health_;
  std::unique_ptr<bus::Writer<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> state_writer_;
  std::unique_ptr<bus::AckPublisher> acks_;
  std::unique_ptr<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> attitude_reader_;
  std::unique_ptr<bus::Reader<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>> thermal_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>> command_reader_;
  std::unique_ptr<bus::Reader<gnc::GroundCommand, gnc::GroundCommandPubSubType>> ground_reader_;

  LockstepPeer actuator_, thermal_, planner_;
  bool clock_running_ = false;
  std::uint64_t next_tick_ = 0;  // tick to publish next
  std::optional<std::uint64_t> published_tick_;
  std::chrono::steady_clock::time_point published_at_{};
  std::chrono::steady_clock::time_point next_paced_{};
  std::optional<ephem::OrbitEvents> events_cache_;
  std::set<std::string> seen_commands_;
  std::uint64_t seq_ = 0;
};

}  // namespace gnc::services
