#pragma once
// The one place where IDL structs and domain types are converted (docs/design.md §2 layout). Bounded IDL strings and
// sequences are checked here before writing: Fast DDS does not enforce the bounds (docs/design.md §15).
#include <string>
#include <string_view>

#include "ephemeris/ephemeris_model.hpp"
#include "gnc_common.h"
#include "gnc_ephemeris.h"
#include "bus/wire_math.hpp"
#include "math/rotation.hpp"

namespace gnc::bus {

gnc::Header make_header(std::string_view source, std::uint64_t seq, double t_s, std::uint64_t tick);

// Throws std::length_error naming the field when `value` exceeds the IDL bound.
std::string bounded(std::string_view value, std::size_t bound, std::string_view field);

// ephemeris/state from the model's snapshot and the current orbit's events.
gnc::EphemerisState to_wire(const ephem::EphemerisSnapshot& snapshot, const ephem::OrbitEvents& events);
// The snapshot carried by ephemeris/state (what a consumer of the topic knows at that tick).
ephem::EphemerisSnapshot from_wire(const gnc::EphemerisState& state);

// The scenario a service must model identically to gnc-ephemeris: the configuration's orbit with the
// geometry that ephemeris/state announces.
struct ScenarioGeometry {
  bool synthetic = false;
  double beta_deg = 0.0;
  double epoch_jd_utc = 0.0;
};
ScenarioGeometry scenario_of(const gnc::EphemerisState& state);
ephem::EphemerisModel make_ephemeris_model(const ephem::CircularOrbitParams& orbit, const ScenarioGeometry& scenario);

}  // namespace gnc::bus
