#include "bus/ack.hpp"

#include "bus/convert.hpp"

namespace gnc::bus {

AckPublisher::AckPublisher(Bus& bus, std::string service) : writer_(bus, kGroundAck), service_(std::move(service)) {}

void AckPublisher::publish(const std::string& command_id, gnc::AckState state, double t_s, const std::string& reason) {
  gnc::CommandAck a;
  a.command_id(command_id.substr(0, 48));
  a.header(make_header(service_, ++seq_, t_s, 0));
  a.state(state);
  a.reason(reason.substr(0, 200));
  writer_.write(a);
}

}  // namespace gnc::bus
