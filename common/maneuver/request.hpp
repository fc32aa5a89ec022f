#pragma once
// A maneuver request as the ground sends it (DESIGN §11) and its validation into a resolved plan request.
#include <optional>
#include <string>
#include <variant>

#include "ephemeris/ephemeris_model.hpp"
#include "frames/attitude_arg.hpp"

namespace gnc::maneuver {

struct ManeuverRequest {
  std::string id;
  std::string from_attitude;  // empty: the attitude held now
  std::string to_attitude;
  std::string algorithm;      // eigenaxis | opm | tcopm
  double duration_min = 0.0;
  std::string start;          // now | orbit-noon | t=S
};

struct Envelope {
  double max_rate_rel_lvlh_deg_per_s = 0.2;  // DESIGN §8 operational envelope
  double max_duration_min = 600.0;
  double from_tolerance_deg = 2.0;           // --from must be where the vehicle is told to be
};

struct ResolvedRequest {
  std::string id;
  std::string algorithm;
  frames::AttitudeTarget from;
  frames::AttitudeTarget to;
  double t0_s = 0.0;
  double duration_s = 0.0;
};

// Resolves the start ("now" = the next tick, "orbit-noon" = the first noon at or after it, "t=S" absolute sim
// seconds, not in the past) and checks every field. Returns the reason when the request cannot be flown.
std::variant<ResolvedRequest, std::string> resolve(const ManeuverRequest& request, const math::Quat& current_q_B_L,
                                                   double t_now_s, double control_dt_s, const ephem::EphemerisModel& ephemeris,
                                                   const Envelope& envelope);

}  // namespace gnc::maneuver
