#pragma once
// ground/ack for one service (docs/design.md §11 lifecycle): every service answers commands the same way.
#include <memory>
#include <string>

#include "bus/bus.hpp"
#include "runtime/finished_instances.hpp"
#include "gnc_ground.h"
#include "gnc_groundPubSubTypes.h"

namespace gnc::runtime {

// Acks of ended commands (REJECTED, COMPLETED, ABORTED, FAILED) stay on the transient-local writer for the newest
// kFinishedRetention commands; older ones are unregistered, so the writer's instances stay within the profile's
// max_instances however long the run.
class AckPublisher {
 public:
  static constexpr std::size_t kFinishedRetention = 128;
  AckPublisher(bus::Bus& bus, std::string service);
  // Publishes one lifecycle state of `command_id` at sim time t_s (reason clipped to the IDL bound).
  void publish(const std::string& command_id, gnc::AckState state, double t_s, const std::string& reason = "");
  std::size_t retained_finished() const { return finished_.size(); }
  std::size_t instances() const { return writer_.instances(); }

 private:
  bus::Writer<gnc::CommandAck, gnc::CommandAckPubSubType> writer_;
  std::string service_;
  std::uint64_t seq_ = 0;
  FinishedInstances finished_{kFinishedRetention};
};

}  // namespace gnc::runtime
