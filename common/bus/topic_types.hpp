#pragma once
// Every topic of the bus with its IDL type: for tools that handle any topic by name (the recorder, echo, replay)
// without a type switch of their own. visit_topic(name, f) calls f.template operator()<T, PubSubType>(spec).
#include <array>
#include <string_view>

#include "bus/topics.hpp"
#include "gnc_attitudePubSubTypes.h"
#include "gnc_ephemerisPubSubTypes.h"
#include "gnc_groundPubSubTypes.h"
#include "gnc_healthPubSubTypes.h"
#include "gnc_planPubSubTypes.h"
#include "gnc_rendezvousPubSubTypes.h"
#include "gnc_thermalPubSubTypes.h"

namespace gnc::bus {

inline constexpr std::array<TopicSpec, 11> kAllTopics{kEphemerisState, kAttitudeCommand, kAttitudeState, kThermalStatus,
                                                      kThermalAlarm,   kGroundCommand,   kGroundAck,     kPlanManeuver,
                                                      kSystemHealth,   kRendezvousRequest, kRendezvousStrategy};

// Calls `f.template operator()<T, PubSubType>(spec)` for the topic called `name`; returns false for an unknown name.
template <typename F>
bool visit_topic(std::string_view name, F&& f) {
  if (name == kEphemerisState.name) return (void)f.template operator()<gnc::EphemerisState, gnc::EphemerisStatePubSubType>(kEphemerisState), true;
  if (name == kAttitudeCommand.name) return (void)f.template operator()<gnc::AttitudeCommand, gnc::AttitudeCommandPubSubType>(kAttitudeCommand), true;
  if (name == kAttitudeState.name) return (void)f.template operator()<gnc::AttitudeState, gnc::AttitudeStatePubSubType>(kAttitudeState), true;
  if (name == kThermalStatus.name) return (void)f.template operator()<gnc::ThermalStatus, gnc::ThermalStatusPubSubType>(kThermalStatus), true;
  if (name == kThermalAlarm.name) return (void)f.template operator()<gnc::SsvAlarm, gnc::SsvAlarmPubSubType>(kThermalAlarm), true;
  if (name == kGroundCommand.name) return (void)f.template operator()<gnc::GroundCommand, gnc::GroundCommandPubSubType>(kGroundCommand), true;
  if (name == kGroundAck.name) return (void)f.template operator()<gnc::CommandAck, gnc::CommandAckPubSubType>(kGroundAck), true;
  if (name == kPlanManeuver.name) return (void)f.template operator()<gnc::ManeuverPlan, gnc::ManeuverPlanPubSubType>(kPlanManeuver), true;
  if (name == kSystemHealth.name) return (void)f.template operator()<gnc::ServiceHealth, gnc::ServiceHealthPubSubType>(kSystemHealth), true;
  if (name == kRendezvousRequest.name)
    return (void)f.template operator()<gnc::RendezvousRequest, gnc::RendezvousRequestPubSubType>(kRendezvousRequest), true;
  if (name == kRendezvousStrategy.name)
    return (void)f.template operator()<gnc::RendezvousStrategy, gnc::RendezvousStrategyPubSubType>(kRendezvousStrategy), true;
  return false;
}

}  // namespace gnc::bus
