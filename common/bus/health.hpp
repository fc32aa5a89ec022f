#pragma once
// system/health at 1 Hz wall time (DESIGN §2). Liveliness on the writer lets readers see a dead service.
#include <chrono>
#include <string>

#include "bus/bus.hpp"
#include "gnc_health.h"
#include "gnc_healthPubSubTypes.h"

namespace gnc::bus {

struct HealthCounters {
  std::uint64_t ticks = 0;
  std::uint64_t samples_in = 0;
  std::uint64_t samples_out = 0;
  std::uint64_t commands_accepted = 0;
  std::uint64_t commands_rejected = 0;
  std::uint64_t errors = 0;
};

class HealthReporter {
 public:
  HealthReporter(Bus& bus, std::string service);
  // Publishes when a second of wall time has passed since the last report (or `force`).
  void update(const std::string& state, double last_tick_t_s, const HealthCounters& counters, const std::string& detail,
              bool force = false);

 private:
  Writer<gnc::ServiceHealth, gnc::ServiceHealthPubSubType> writer_;
  std::string service_;
  std::uint64_t seq_ = 0;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace gnc::bus
