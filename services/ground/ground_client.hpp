#pragma once
// The ground side of the bus: sends ground/command, follows ground/ack, and listens to alarms, status, plans,
// attitude and health. All callbacks are marshalled to the caller's thread through an EventQueue.
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "bus/bus.hpp"
#include "runtime/event_queue.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_healthPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"

namespace gnc::ground {

struct Handlers {
  std::function<void(const gnc::CommandAck&)> ack;
  std::function<void(const gnc::SsvAlarm&)> alarm;
  std::function<void(const gnc::ThermalStatus&)> status;
  std::function<void(const gnc::ManeuverPlan&)> plan;
  std::function<void(const gnc::ServiceHealth&)> health;
  std::function<void(const gnc::AttitudeState&)> attitude;
  // A service's system/health writer became alive (its first sample) or lost liveliness; pid from its samples.
  std::function<void(const std::string& service, bool alive, std::uint32_t pid)> liveliness;
};

class GroundClient {
 public:
  // `commands`: create the ground/command writer (only the ground-operator identity may; a viewer may not).
  GroundClient(bus::Bus& bus, Handlers handlers, bool commands = false);
  // Publishes once a reader is matched (waits up to `match_timeout`); false when nobody listens.
  bool send(gnc::GroundCommand command, std::chrono::milliseconds match_timeout);
  // Writes the command at once (again: same id, so a service that already has it ignores the copy).
  bool resend(gnc::GroundCommand command);
  // Runs queued callbacks for up to `timeout`.
  void pump(std::chrono::milliseconds timeout) { events_.run_for(timeout); }
  static std::string new_command_id(const std::string& prefix);

 private:
  bus::Bus& bus_;
  Handlers handlers_;
  runtime::EventQueue events_;  // the ground reads its results on the main thread
  struct WriterOf {
    std::string service;
    std::uint32_t pid = 0;
  };
  std::map<std::string, WriterOf> writer_service_;  // publication handle → service and process (health)
  std::unique_ptr<bus::Writer<gnc::GroundCommand, gnc::GroundCommandPubSubType>> command_writer_;
  std::unique_ptr<bus::Reader<gnc::CommandAck, gnc::CommandAckPubSubType>> ack_reader_;
  std::unique_ptr<bus::Reader<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>> alarm_reader_;
  std::unique_ptr<bus::Reader<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>> status_reader_;
  std::unique_ptr<bus::Reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>> plan_reader_;
  std::unique_ptr<bus::Reader<gnc::ServiceHealth, gnc::ServiceHealthPubSubType>> health_reader_;
  std::unique_ptr<bus::Reader<gnc::AttitudeState, gnc::AttitudeStatePubSubType>> attitude_reader_;
  std::uint64_t seq_ = 0;
};

}  // namespace gnc::ground
