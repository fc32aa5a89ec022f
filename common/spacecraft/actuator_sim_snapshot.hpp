#pragma once
// The actuator simulator's whole state as JSON (the vehicle truth a restarted gnc-actuator-sim resumes from):
// time, attitude, rate, propellant used, mode and safe-hold reason, latched hold attitude, active and queued
// commands, latest accepted command time. Exact: a core restored from it steps bit-identically to the
// original. Model and options are not part of it: the restored core is built from the same configuration.
#include <nlohmann/json.hpp>

#include "spacecraft/actuator_sim.hpp"

namespace gnc::spacecraft {

inline constexpr const char* kActuatorSimSnapshotSchema = "gnc.actuator_sim";
inline constexpr int kActuatorSimSnapshotVersion = 1;

nlohmann::json snapshot(const ActuatorSimCore& core);

// Throws std::invalid_argument (the core unchanged) for another schema or version, a missing or mistyped key,
// or a state the core refuses (ActuatorSimCore::restore).
void restore(ActuatorSimCore& core, const nlohmann::json& snapshot);

}  // namespace gnc::spacecraft
