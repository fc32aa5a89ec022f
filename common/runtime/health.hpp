#pragma once
// system/health at 1 Hz wall time. Its writer's liveliness (MANUAL_BY_TOPIC, asserted by the logic loop) lets
// readers see a dead or hung service within the 1-s lease.
#include <chrono>
#include <string>
#include <vector>

#include "bus/bus.hpp"
#include "gnc_health.h"
#include "gnc_healthPubSubTypes.h"
#include "runtime/refusals.hpp"

namespace gnc::runtime {

struct HealthCounters {
  std::uint64_t ticks = 0;
  std::uint64_t samples_in = 0;
  std::uint64_t samples_out = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t errors = 0;
  std::uint64_t deadline_misses = 0;     // requested-deadline misses of the service's readers
  std::uint64_t events_dropped = 0;      // work refused by the full event queue
  std::uint64_t duplicates_ignored = 0;  // ground commands whose id was seen before
  bool restored = false;                 // started from a checkpoint
  std::uint64_t writer_instances = 0;    // keyed instances registered on its writers (a gauge, not a count)
  std::uint64_t samples_refused = 0;     // input samples refused before a model saw them
  std::uint64_t peers_refused = 0;       // participants whose DDS-Security authentication failed
  std::vector<RefusalCount> refusals;    // by topic and reason, most frequent first
};

class HealthReporter {
 public:
  HealthReporter(bus::Bus& bus, std::string service);
  // Publishes when `period` (1 s unless set) of wall time has passed since the last report (or `force`).
  void update(const std::string& state, double last_tick_t_s, const HealthCounters& counters, const std::string& detail,
              bool force = false);
  void assert_liveliness() { writer_.assert_liveliness(); }
  void set_period(std::chrono::milliseconds period) { period_ = period; }
  std::size_t instances() const { return writer_.instances(); }

 private:
  bus::Writer<gnc::ServiceHealth, gnc::ServiceHealthPubSubType> writer_;
  std::string service_;
  bool insecure_;
  std::uint64_t seq_ = 0;
  std::chrono::steady_clock::time_point last_{};
  std::chrono::milliseconds period_{1000};
};

}  // namespace gnc::runtime
