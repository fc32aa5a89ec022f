#include "ground_client.hpp"

#include <set>

#include <unistd.h>

#include <atomic>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "bus/convert.hpp"
#include "ground_format/format.hpp"
#include "runtime/topology.hpp"

namespace gnc::ground {

std::string GroundClient::new_command_id(const std::string& prefix) {
  static std::atomic<int> counter{0};
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  return prefix + "-" + std::to_string(::getpid()) + "-" + std::to_string(ms % 100000000) + "-" + std::to_string(++counter);
}

GroundClient::GroundClient(bus::Bus& bus, Handlers handlers, bool commands) : bus_(bus), handlers_(std::move(handlers)) {
  if (commands)
    command_writer_ = std::make_unique<bus::Writer<gnc::GroundCommand, gnc::GroundCommandPubSubType>>(bus_, bus::kGroundCommand);
  if (handlers_.ack)
    ack_reader_ = std::make_unique<bus::Reader<gnc::CommandAck, gnc::CommandAckPubSubType>>(
        bus_, bus::kGroundAck, [this](const gnc::CommandAck& a, const auto&) { events_.post([this, a] { handlers_.ack(a); }); });
  if (handlers_.alarm)
    alarm_reader_ = std::make_unique<bus::Reader<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>>(
        bus_, bus::kThermalAlarm, [this](const gnc::SsvAlarm& a, const auto&) { events_.post([this, a] { handlers_.alarm(a); }); });
  if (handlers_.status)
    status_reader_ = std::make_unique<bus::Reader<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>>(
        bus_, bus::kThermalStatus, [this](const gnc::ThermalStatus& s, const auto&) { events_.post([this, s] { handlers_.status(s); }); });
  if (handlers_.plan)
    plan_reader_ = std::make_unique<bus::Reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>>(
        bus_, bus::kPlanManeuver, [this](const gnc::ManeuverPlan& p, const auto&) { events_.post([this, p] { handlers_.plan(p); }); });
  if (handlers_.attitude)
    attitude_reader_ = std::make_unique<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>>(
        bus_, bus::kAttitudeState, [this](const gnc::AttitudeState& s, const auto&) { events_.post([this, s] { handlers_.attitude(s); }); });
  if (handlers_.health || handlers_.liveliness)
    health_reader_ = std::make_unique<bus::Reader<gnc::ServiceHealth, gnc::ServiceHealthPubSubType>>(
        bus_, bus::kSystemHealth,
        [this](const gnc::ServiceHealth& h, const bus::fdds::SampleInfo& info) {
          events_.post([this, h, key = bus::handle_key(info.publication_handle)] {
            const bool first = writer_service_.emplace(key, WriterOf{text(h.service()), h.pid()}).second;
            if (first && handlers_.liveliness) handlers_.liveliness(text(h.service()), true, h.pid());
            if (handlers_.health) handlers_.health(h);
          });
        },
        [this](const bus::LivelinessChange& c) {
          events_.post([this, c] {
            // A writer that lost liveliness: report it by the service name its samples carried.
            if (c.alive_count_change < 0 && handlers_.liveliness) {
              const auto it = writer_service_.find(c.last_writer);
              if (it == writer_service_.end()) handlers_.liveliness("unknown service", false, 0);
              else handlers_.liveliness(it->second.service, false, it->second.pid);
              if (it != writer_service_.end()) writer_service_.erase(it);
            }
          });
        });
}

namespace {

// Who reads ground/command according to the topology: the services that answer commands, and the observers (the
// recorder) that only read them. Empty if the topology cannot be read: then only the stability rule below applies.
struct CommandReaders {
  std::set<std::string> services, observers;
};

CommandReaders command_readers() {
  CommandReaders out;
  try {
    const auto topology = runtime::load_topology(runtime::default_topology_path());
    const std::string topic(bus::kGroundCommand.name);
    out.services = topology.services_reading(topic);
    out.observers = topology.observers_reading(topic);
  } catch (const std::exception&) {
  }
  return out;
}

}  // namespace

bool GroundClient::send(gnc::GroundCommand command, std::chrono::milliseconds match_timeout) {
  if (!command_writer_) throw std::logic_error("GroundClient: created without the ground/command writer");
  if (!command_writer_->wait_for_readers(1, match_timeout)) return false;
  // Several services read ground/command (planner, ephemeris, thermal monitor) and each one matches only once it
  // has authenticated with this new participant, one handshake each, seconds apart on a loaded machine: a
  // volatile command written before its service's reader matched is lost for it -- and for the recorder, when it
  // runs, which then has no record of it. So write once every one of them has matched (secured: by name, so the
  // recorder's reader does not stand in for a service's); failing that (a service is down), once the count has
  // been stable for a while; at the latest after the bound. Without the topology only the stability rule applies
  // (a name no peer has).
  const auto readers = command_readers();
  const bool known = !readers.services.empty();
  const auto services = known ? readers.services : std::set<std::string>{"(topology unreadable)"};
  const bool all = bus::wait_for_named_readers(bus_, *command_writer_, services, readers.observers,
                                               std::chrono::milliseconds(known ? 3000 : 750), std::chrono::seconds(8));
  if (known && !all)
    std::cerr << "gnc-ground: warning: sending with " << command_writer_->matched() << " ground/command readers matched, not "
              << "every service of the topology among them (a service is down or not yet authenticated)" << std::endl;
  return resend(std::move(command));
}

bool GroundClient::resend(gnc::GroundCommand command) {
  if (!command_writer_) throw std::logic_error("GroundClient: created without the ground/command writer");
  command.header(bus::make_header("gnc-ground", ++seq_, 0.0, 0));
  return command_writer_->write(command);
}

}  // namespace gnc::ground
