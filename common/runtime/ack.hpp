#pragma once
// ground/ack for one service (DESIGN §11 lifecycle): every service answers commands the same way.
#include <memory>
#include <string>

#include "bus/bus.hpp"
#include "gnc_ground.h"
#include "gnc_groundPubSubTypes.h"

namespace gnc::runtime {

class AckPublisher {
 public:
  AckPublisher(bus::Bus& bus, std::string service);
  // Publishes one lifecycle state of `command_id` at sim time t_s (reason clipped to the IDL bound).
  void publish(const std::string& command_id, gnc::AckState state, double t_s, const std::string& reason = "");

 private:
  bus::Writer<gnc::CommandAck, gnc::CommandAckPubSubType> writer_;
  std::string service_;
  std::uint64_t seq_ = 0;
};

}  // namespace gnc::runtime
