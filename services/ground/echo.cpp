#include "echo.hpp"

#include <chrono>
#include <iostream>

#include "bus/bus.hpp"
#include "runtime/event_queue.hpp"
#include "runtime/shutdown.hpp"
#include "format.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_healthPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"

namespace gnc::ground {
namespace {

template <typename T, typename PubSub>
int run(const EchoOptions& o, const bus::TopicSpec& spec) {
  bus::Bus bus({o.domain, o.profiles, "gnc-ground-echo", o.security});
  runtime::EventQueue events;
  long seen = 0;
  bus::Reader<T, PubSub> reader(bus, spec, [&](const T& sample, const auto&) {
    events.post([&, sample] {
      if (o.count > 0 && seen >= o.count) return;
      ++seen;
      std::cout << to_json(sample).dump() << std::endl;
    });
  });
  const auto start = std::chrono::steady_clock::now();
  while (!runtime::shutdown_requested()) {
    events.run_for(std::chrono::milliseconds(50));
    if (o.count > 0 && seen >= o.count) break;
    if (o.duration_s > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.duration_s)) break;
  }
  return 0;
}

// Plans are echoed without their sample rows unless --json asks for everything.
nlohmann::json plan_json(const gnc::ManeuverPlan& p, bool rows) { return to_json(p, rows); }

}  // namespace

int echo_topic(const EchoOptions& o) {
  const std::string& t = o.topic;
  if (t == bus::kEphemerisState.name) return run<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(o, bus::kEphemerisState);
  if (t == bus::kAttitudeCommand.name) return run<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>(o, bus::kAttitudeCommand);
  if (t == bus::kAttitudeState.name) return run<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(o, bus::kAttitudeState);
  if (t == bus::kThermalStatus.name) return run<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>(o, bus::kThermalStatus);
  if (t == bus::kThermalAlarm.name) return run<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>(o, bus::kThermalAlarm);
  if (t == bus::kGroundCommand.name) return run<gnc::GroundCommand, gnc::GroundCommandPubSubType>(o, bus::kGroundCommand);
  if (t == bus::kGroundAck.name) return run<gnc::CommandAck, gnc::CommandAckPubSubType>(o, bus::kGroundAck);
  if (t == bus::kSystemHealth.name) return run<gnc::ServiceHealth, gnc::ServiceHealthPubSubType>(o, bus::kSystemHealth);
  if (t == bus::kPlanManeuver.name) {
    bus::Bus bus({o.domain, o.profiles, "gnc-ground-echo", o.security});
    runtime::EventQueue events;
    long seen = 0;
    bus::Reader<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType> reader(bus, bus::kPlanManeuver, [&](const gnc::ManeuverPlan& p, const auto&) {
      events.post([&, p] {
        ++seen;
        std::cout << plan_json(p, o.json).dump() << std::endl;
      });
    });
    const auto start = std::chrono::steady_clock::now();
    while (!runtime::shutdown_requested() && !(o.count > 0 && seen >= o.count) &&
           !(o.duration_s > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.duration_s)))
      events.run_for(std::chrono::milliseconds(50));
    return 0;
  }
  std::cerr << "gnc-ground: error: unknown topic '" << t
            << "' (known: ephemeris/state, attitude/command, attitude/state, thermal/status, thermal/alarm, ground/command, "
               "ground/ack, plan/maneuver, system/health)\n";
  return 2;
}

}  // namespace gnc::ground
