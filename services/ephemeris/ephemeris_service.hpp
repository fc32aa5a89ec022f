#pragma once
// gnc-ephemeris: the clock master. Publishes ephemeris/state once per control tick.
// Lockstep (time scale 0): tick k+1 goes out only when lockstep::LockstepBarrier says the answers to tick k
// are in (the peers are the topology file's lockstep entry). A restarted clock resumes after the last tick it
// published (its checkpoint), never backwards.
//
// Topics: out ephemeris/state, ground/ack, system/health; in attitude/state, thermal/status,
// attitude/command (lockstep bookkeeping), ground/command (time-scale), system/health (the progress of the
// observers that pace the clock: the recorder).
#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "bus/convert.hpp"
#include "config/iss_config.hpp"
#include "ephemeris/ephemeris_model.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_healthPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"
#include "lockstep/lockstep_barrier.hpp"
#include "runtime/service_runtime.hpp"

namespace gnc::services {

struct EphemerisOptions {
  double time_scale = 0.0;         // 0 lockstep, 1 real time, S accelerated
  double rate_hz = 10.0;
  std::optional<double> beta_deg;  // synthetic geometry (orbit noon at t = 0) instead of the dated one
  int wait_for_readers = 3;        // ephemeris/state subscribers to wait for before tick 0 (secured: the lockstep peers among them)
  double start_timeout_s = 60.0;
  // Also wait before tick 0 for the topology's observers that read ephemeris/state (the recorder), for a graph
  // that runs them: a recorder whose reader matched after tick 0 would miss the start of the flight.
  bool wait_for_observers = false;
  // A silent (alive) required peer is waited for this long, then the clock moves on; a LOST one is waited for until
  // it is back (its supervisor restarts it). Longer than a supervised restart of a stopped actuator (LOST reported
  // 2.9-3.1 s after the stop, restart at about 4 s, answering about 1 s later; the clock master itself may learn of
  // the LOST only when the process is killed), so that a stopped actuator holds the clock instead of being stepped over.
  double lockstep_timeout_s = 10.0;
  double duration_s = 0.0;         // stop ticking after this sim time (0: never)
  // Sim time of the first tick (rounded to a tick). The geometry is that of the whole run (the dated epoch, or the
  // synthetic orbit with noon at t = 0), so a run may start just before the orbit event it is about.
  double start_t_s = 0.0;
  // Lockstep: tick k+1 needs thermal/status k - lag. The monitor only observes (nothing it publishes feeds the
  // dynamics), so a lag of 1 keeps every run deterministic and the monitor at most one tick behind, while taking
  // its hop off the clock's critical path (bench/graph_rate).
  int thermal_lag_ticks = 0;
  int pipeline_ticks = 0;  // lockstep ticks the clock may run ahead of the last answered one
};

class EphemerisService {
 public:
  EphemerisService(runtime::ServiceRuntime& rt, const config::IssConfig& config, const EphemerisOptions& options);
  int run();

 private:
  // Whether the ephemeris/state readers to wait for before tick 0 have matched (see run()).
  bool start_readers_matched();
  void on_ground_command(const gnc::GroundCommand& command);
  void on_answer(const std::string& peer, std::uint64_t tick);
  void on_liveliness(const std::string& peer, const bus::LivelinessChange& change);
  void on_pacing_health(const gnc::ServiceHealth& health, const bus::fdds::SampleInfo& info);
  void on_pacing_liveliness(const bus::LivelinessChange& change);
  bool finished() const;
  void publish_tick();
  void publish_ready_ticks();
  void tick_loop();
  nlohmann::json snapshot() const;

  runtime::ServiceRuntime& rt_;
  EphemerisOptions options_;
  bus::ScenarioGeometry scenario_;
  ephem::EphemerisModel model_;
  std::unique_ptr<bus::Writer<gnc::EphemerisState, gnc::EphemerisStatePubSubType>> state_writer_;
  std::unique_ptr<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> attitude_reader_;
  std::unique_ptr<bus::Reader<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>> thermal_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>> command_reader_;
  std::unique_ptr<bus::Reader<gnc::ServiceHealth, gnc::ServiceHealthPubSubType>> pacing_reader_;
  std::map<std::string, std::uint64_t> pacing_writer_;  // the health writer of each pacing observer (0: none)

  lockstep::LockstepBarrier barrier_;
  bool clock_running_ = false;
  bool holding_for_lost_ = false;  // a required peer is LOST: the clock waits for its restart, no timeout
  std::chrono::steady_clock::time_point next_paced_{};
  int start_matched_ = -1;                                 // insecure start: readers matched, and since when
  std::chrono::steady_clock::time_point start_matched_since_{};
  std::optional<ephem::OrbitEvents> events_cache_;
  std::uint64_t seq_ = 0;
};

}  // namespace gnc::services
