#pragma once
// Topic names (docs/design.md §2, contract) and the QoS profile pair each one uses in deploy/dds/profiles.xml
// ("w.<profile>" for writers, "r.<profile>" for readers).
#include <string_view>

namespace gnc::bus {

struct TopicSpec {
  std::string_view name;
  std::string_view profile;
};

inline constexpr TopicSpec kEphemerisState{"ephemeris/state", "ephemeris_state"};
inline constexpr TopicSpec kAttitudeCommand{"attitude/command", "attitude_command"};
inline constexpr TopicSpec kAttitudeState{"attitude/state", "attitude_state"};
inline constexpr TopicSpec kThermalStatus{"thermal/status", "thermal_status"};
inline constexpr TopicSpec kThermalAlarm{"thermal/alarm", "thermal_alarm"};
inline constexpr TopicSpec kGroundCommand{"ground/command", "ground_command"};
inline constexpr TopicSpec kGroundAck{"ground/ack", "ground_ack"};
inline constexpr TopicSpec kPlanManeuver{"plan/maneuver", "plan_maneuver"};
inline constexpr TopicSpec kSystemHealth{"system/health", "system_health"};
inline constexpr TopicSpec kRendezvousRequest{"rendezvous/request", "rendezvous_request"};
inline constexpr TopicSpec kRendezvousStrategy{"rendezvous/strategy", "rendezvous_strategy"};

}  // namespace gnc::bus
