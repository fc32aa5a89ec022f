#pragma once
// A maneuver request as the ground sends it (docs/design.md §11) and its validation into a resolved plan request.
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
  double max_rate_rel_lvlh_deg_per_s = 0.2;  // docs/design.md §8 operational envelope
  double max_duration_min = 600.0;
  double from_tolerance_deg = 2.0;           // --from must be where the vehicle is told to be
  double max_start_lead_s = 7.0 * 86400.0;   // a plan further ahead rests on an ephemeris nobody has checked
};

struct ResolvedRequest {
  std::string id;
  std::string algorithm;
  frames::AttitudeTarget from;
  frames::AttitudeTarget to;
  double t0_s = 0.0;
  double duration_s = 0.0;
};

bool is_optimal(const std::string& algorithm);  // opm | tcopm (planned by maneuver::OptimalPlanner)

// Resolves the start ("now" = the next tick, or `now_lead_s` after now when that is later — the optimal planners
// need the time of their solve; "orbit-noon" = the first noon at or after the next tick; "t=S" absolute sim seconds,
// not in the past, at most max_start_lead_s ahead) and checks every field; a duration shorter than one control
// period is refused (it could not even be sampled). Returns the reason when the request cannot be flown. The eigenaxis peak
// rate is checked here; the optimal planners' envelope, duration and torque limits by OptimalPlanner::prepare().
std::variant<ResolvedRequest, std::string> resolve(const ManeuverRequest& request, const math::Quat& current_q_B_L,
                                                   double t_now_s, double control_dt_s, const ephem::EphemerisModel& ephemeris,
                                                   const Envelope& envelope, double now_lead_s = 0.0);

}  // namespace gnc::maneuver
