#include "runtime/ack.hpp"

#include "bus/convert.hpp"

#include <iostream>

namespace gnc::runtime {

AckPublisher::AckPublisher(bus::Bus& bus, std::string service) : writer_(bus, bus::kGroundAck), service_(std::move(service)) {}

void AckPublisher::publish(const std::string& command_id, gnc::AckState state, double t_s, const std::string& reason) {
  gnc::CommandAck a;
  a.command_id(command_id.substr(0, 48));
  a.header(bus::make_header(service_, ++seq_, t_s, 0));
  a.state(state);
  a.reason(reason.substr(0, 200));
  // An ack that cannot be written leaves the ground waiting: say so where the operator's logs are.
  if (!writer_.write(a))
    std::cerr << service_ << ": ERROR: could not write ground/ack for " << command_id << " (DDS write failed)" << std::endl;
  const bool ended = state == gnc::ACK_REJECTED || state == gnc::ACK_COMPLETED || state == gnc::ACK_ABORTED || state == gnc::ACK_FAILED;
  if (!ended) return;
  for (const auto& old_id : finished_.finish(a.command_id().to_string())) {
    gnc::CommandAck key;
    key.command_id(old_id);
    if (!writer_.unregister(key))
      std::cerr << service_ << ": WARNING: could not unregister the ground/ack instance of " << old_id << std::endl;
  }
}

}  // namespace gnc::runtime
